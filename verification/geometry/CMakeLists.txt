ridgedem_rung(NAME test_geometry_mass LABEL geometry SOURCES test_mass_properties.cpp DEPS geometry)
