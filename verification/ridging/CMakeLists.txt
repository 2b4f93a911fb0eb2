# Rung `ridging`: a small end-to-end ridging run (scene/ridging_setup + the whole force pipeline).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  string(REPLACE "test_" "" stem ${stem})
  ridgedem_rung(NAME test_ridging_${stem} LABEL ridging SOURCES ${t} DEPS analysis scene integrate bonds contact hydro geometry
                SLOW TIMEOUT 600)
endforeach()
