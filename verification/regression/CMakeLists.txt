# Rung `regression`: stable quantities against committed references with recorded bands. One executable per
# test_<x>.cpp (test_regression_<x>); the tests read committed data and need io (added only if io exists).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(TARGET ridgedem_io)
  foreach(t ${_tests})
    get_filename_component(stem ${t} NAME_WE)
    string(REPLACE "test_" "" stem ${stem})
    ridgedem_rung(NAME test_regression_${stem} LABEL regression SOURCES ${t} DEPS analysis io)
  endforeach()
endif()
