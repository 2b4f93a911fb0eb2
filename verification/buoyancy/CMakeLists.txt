# Rung `buoyancy`: one executable per test file (test_<x>.cpp -> test_buoyancy_<x>), all labelled `buoyancy`.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  string(REPLACE "test_" "" stem ${stem})
  ridgedem_rung(NAME test_buoyancy_${stem} LABEL buoyancy SOURCES ${t} DEPS integrate scene)
endforeach()
