# cmake -DSOURCE_DIR=<repo> -DOUTPUT=<file.cpp> [-DGIT_EXECUTABLE=<git>] -P StampCommit.cmake
# Run at every build (target ridgedem_commit_stamp in lib/CMakeLists.txt): writes build_info::commit() with
# `git rev-parse --short=12 HEAD` of SOURCE_DIR ("unknown" outside a git checkout), rewriting OUTPUT only when
# the text changes, so a build at the same commit recompiles nothing and a new commit recompiles one file.
set(_commit "unknown")
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE _out RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_rc EQUAL 0 AND _out)
    set(_commit "${_out}")
  endif()
endif()
set(_text [=[// Generated at build time by cmake/StampCommit.cmake.
#include "core/build_info.hpp"

namespace ridgedem::build_info {
const char* commit() { return "@COMMIT@"; }
}  // namespace ridgedem::build_info
]=])
string(REPLACE "@COMMIT@" "${_commit}" _text "${_text}")
set(_old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} _old)
endif()
if(NOT _old STREQUAL _text)
  file(WRITE ${OUTPUT} "${_text}")
endif()
