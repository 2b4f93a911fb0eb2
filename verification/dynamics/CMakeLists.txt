# Rung `dynamics`: one executable per test file (test_<x>.cpp -> test_dynamics_<x>), all labelled `dynamics`.
# GSL is linked for the Jacobi elliptic reference functions (test code only).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  string(REPLACE "test_" "" stem ${stem})
  ridgedem_rung(NAME test_dynamics_${stem} LABEL dynamics SOURCES ${t} DEPS integrate LIBS GSL::gsl)
endforeach()
