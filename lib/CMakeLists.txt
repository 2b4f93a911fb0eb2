# One library per concern; the DEPS lists are the import rule (see cmake/RidgedemHelpers.cmake).
ridgedem_module(core PUBLIC_LIBS Eigen3::Eigen OpenMP::OpenMP_CXX)
configure_file(core/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
target_sources(ridgedem_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)

foreach(m geometry bonds contact hydro integrate scene io analysis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(cli)
