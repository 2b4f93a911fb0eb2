# Rung `beam`: one executable per test file (test_<x>.cpp -> test_beam_<x>), all labelled `beam`.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  string(REPLACE "test_" "" stem ${stem})
  ridgedem_rung(NAME test_beam_${stem} LABEL beam SOURCES ${t} DEPS bonds integrate)
endforeach()
