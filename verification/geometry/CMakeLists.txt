# Rung `geometry`: one executable per test file (test_<x>.cpp -> test_geometry_<x>), all labelled `geometry`.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  string(REPLACE "test_" "" stem ${stem})
  ridgedem_rung(NAME test_geometry_${stem} LABEL geometry SOURCES ${t} DEPS geometry LIBS CGAL::CGAL)
endforeach()
