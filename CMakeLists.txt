# ridgedem — 3D FEM-DEM simulator of sea-ice pressure ridge formation.
cmake_minimum_required(VERSION 3.25)
project(ridgedem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(RIDGEDEM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RIDGEDEM_SKIP_SLOW "Skip the slow verification rungs (debug/sanitizer builds)" OFF)
option(RIDGEDEM_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(RIDGEDEM_BUILD_TESTS "Build the verification ladder" ON)

# No -march=native and no -ffast-math: results must be bit-for-bit reproducible across machines of the same
# ISA and the similarity rung relies on IEEE-exact scaling by powers of two (no FMA contraction on x86-64 baseline).
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(RIDGEDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RidgedemHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CGAL REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus QUIET)
if(NOT tomlplusplus_FOUND)
  find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
endif()

# Commit id for `ridgedem info` and result metadata: stamped at build time (lib/CMakeLists.txt).
find_package(Git QUIET)

add_subdirectory(lib)

if(RIDGEDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(verification)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/validation/CMakeLists.txt)
    add_subdirectory(validation)
  endif()
endif()

if(RIDGEDEM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
