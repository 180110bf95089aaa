# Writes OUT, a header defining IMITATE_GIT_REVISION, the revision the experiment records name:
# `git rev-parse --short=12 HEAD` of SRC, with "-dirty" when tracked files differ from it, or
# "unknown" outside a git checkout. Run at every build (experiments/CMakeLists.txt), not once at
# configure time, so that a build tree configured at an older commit does not record that one;
# the file is rewritten only when the revision changed, so an unchanged one rebuilds nothing.
#
#   cmake -DSRC=<source dir> -DOUT=<header> -P git_revision.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SRC}"
  OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT rev)
  set(rev unknown)
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY "${SRC}"
    RESULT_VARIABLE dirty OUTPUT_QUIET ERROR_QUIET)
  if(dirty EQUAL 1)
    string(APPEND rev -dirty)
  endif()
endif()
set(content "// Generated at build time by cmake/git_revision.cmake.\n#pragma once\n#define IMITATE_GIT_REVISION \"${rev}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL content)
  file(WRITE "${OUT}" "${content}")
endif()
