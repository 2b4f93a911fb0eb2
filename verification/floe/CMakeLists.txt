# Floe-level rungs of the beam ladder (issue 4): one executable per test file (test_floe_<x>.cpp ->
# test_floe_<x>), labelled `beam`. Separate from verification/beam/ because these link the scene builder,
# integrator and hydro modules.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_floe_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  ridgedem_rung(NAME ${stem} LABEL beam SOURCES ${t} DEPS scene integrate bonds hydro geometry)
endforeach()
# One thread: on the shared, oversubscribed 2-core build machine the OpenMP loops of BeamSet (no size threshold)
# run ~30x slower with 2 threads than with 1 (measured on test_floe_moduli). Results do not depend on it.
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  set_tests_properties(${stem} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
endforeach()
