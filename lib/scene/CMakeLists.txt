# scene: the case schema and plain-data CaseSpec, the scene builder (CaseSpec -> integrate::System), floes as
# particles + beams, and the ridging set-up with its measurements.
ridgedem_module(scene DEPS core geometry hydro integrate bonds contact)
