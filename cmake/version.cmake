# Writes OUT with the code version recorded in run files: PROJECT VERSION plus
# `git describe --always --dirty --tags` of SRC, at every build (not only at configure
# time, so that an incremental build after a commit records that commit). The file is
# rewritten only when the text changes, so an unchanged version recompiles nothing.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE describe
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT describe)
  set(describe "unknown")
endif()
set(text "// Generated at build time by cmake/version.cmake.\n#define PENDULAR_VERSION \"${VERSION}-${describe}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
