# Rung `io`: case files, result files, checkpoints and resume. One executable per test_<x>.cpp
# (test_io_<x>), plus the command-line script cli_run.sh; all labelled `io`.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  string(REPLACE "test_" "" stem ${stem})
  ridgedem_rung(NAME test_io_${stem} LABEL io SOURCES ${t} DEPS run io scene LIBS ${HDF5_C_LIBRARIES})
  target_include_directories(test_io_${stem} PRIVATE ${HDF5_C_INCLUDE_DIRS})
endforeach()
add_test(NAME io_cli_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_run.sh $<TARGET_FILE:ridgedem> ${PROJECT_SOURCE_DIR})
set_tests_properties(io_cli_run PROPERTIES LABELS "io;verification" TIMEOUT 120)
