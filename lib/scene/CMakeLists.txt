# scene: the case schema and plain-data CaseSpec, and the scene builder (CaseSpec -> integrate::System).
ridgedem_module(scene DEPS core geometry hydro integrate)
