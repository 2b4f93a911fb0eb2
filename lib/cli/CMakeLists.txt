# The `ridgedem` executable: one file per subcommand, compiled directly into the executable so that each
# file's static CommandRegistrar is kept by the linker.
file(GLOB _cli_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ridgedem ${_cli_src})
target_include_directories(ridgedem PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ridgedem PRIVATE ridgedem_core)
foreach(m geometry bonds contact hydro integrate scene io run analysis)
  if(TARGET ridgedem_${m})
    target_link_libraries(ridgedem PRIVATE ridgedem_${m})
  endif()
endforeach()
set_target_properties(ridgedem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
