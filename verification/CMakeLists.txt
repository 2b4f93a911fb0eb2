# The verification ladder: one folder and one ctest label per rung (plus the umbrella label `verification`).
# Order of the rungs (lower rungs must be green before a higher failure means anything) is in scripts/ladder.
add_library(ridgedem_catch_main STATIC common/catch_main.cpp)
target_include_directories(ridgedem_catch_main PUBLIC ${PROJECT_SOURCE_DIR}/verification)
find_path(CATCH2_INCLUDE_DIR catch2/catch.hpp REQUIRED)
target_include_directories(ridgedem_catch_main PUBLIC ${CATCH2_INCLUDE_DIR})

file(GLOB _rungs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(r ${_rungs})
  if(IS_DIRECTORY ${r} AND EXISTS ${r}/CMakeLists.txt)
    add_subdirectory(${r})
  endif()
endforeach()
