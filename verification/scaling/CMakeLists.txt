# Rung `similarity` (case scaling): `ridgedem scale` and scene/case_scaling (paper Eq. 2, MODEL.md §7.4).
# Each test_<x>.cpp is its own executable; scale_cli.sh runs the real command line. Label `similarity`.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  ridgedem_rung(NAME ${stem} LABEL similarity SOURCES ${t} DEPS io scene integrate TIMEOUT 300)
endforeach()
add_test(NAME scale_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scale_cli.sh $<TARGET_FILE:ridgedem> ${PROJECT_SOURCE_DIR})
set_tests_properties(scale_cli PROPERTIES LABELS "similarity;verification" TIMEOUT 600)
