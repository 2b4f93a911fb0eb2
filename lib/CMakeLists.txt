# One library per concern; the DEPS lists are the import rule (see cmake/RidgedemHelpers.cmake).
# core is declared here by hand: ridgedem_module(core) in lib/ would glob lib/*/*.cpp, i.e. every module's sources.
configure_file(core/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
file(GLOB _core_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(ridgedem_core STATIC ${_core_src} ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
target_include_directories(ridgedem_core PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ridgedem_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

foreach(m geometry bonds contact hydro integrate scene io run analysis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(cli)
