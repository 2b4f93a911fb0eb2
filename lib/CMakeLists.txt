# One library per concern; the DEPS lists are the import rule (see cmake/RidgedemHelpers.cmake).
# core is declared here by hand: ridgedem_module(core) in lib/ would glob lib/*/*.cpp, i.e. every module's sources.
configure_file(core/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
file(GLOB _core_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
# The commit is stamped at every build, not at configure time (an incremental build would report an old one);
# build_commit.cpp is rewritten only when the commit changes.
add_custom_target(ridgedem_commit_stamp ALL
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp
                          -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -P ${PROJECT_SOURCE_DIR}/cmake/StampCommit.cmake
                  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp
                  COMMENT "Stamping the git commit" VERBATIM)
add_library(ridgedem_core STATIC ${_core_src} ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
                                 ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
add_dependencies(ridgedem_core ridgedem_commit_stamp)
target_include_directories(ridgedem_core PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ridgedem_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

foreach(m geometry bonds contact hydro integrate scene io run analysis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(cli)
