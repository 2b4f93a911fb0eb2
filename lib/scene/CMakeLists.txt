# scene: the case schema and CaseSpec, resolve() (every default and "auto" once, with its origin), build_scene (one
# assembly path: particles -> beams -> coupling -> contact -> dt), floes, the ridging set-up, scaling, the ridge probe.
ridgedem_module(scene DEPS core geometry hydro integrate bonds contact)
