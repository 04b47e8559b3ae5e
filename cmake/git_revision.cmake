# Run at every build (cmake -P, by the granwave_git_revision target of src/CMakeLists.txt):
# writes the checkout's revision into OUTPUT, touching the file only when the revision
# changed, so that `granwave --version` names the commit the binary was built from (not
# the one CMake was configured at) and an unchanged checkout recompiles nothing.
# "unknown" outside a git checkout or without git.
set(GRANWAVE_GIT_REVISION "unknown")
find_program(_git git)
if(_git)
  execute_process(COMMAND ${_git} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE _revision OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _git_status ERROR_QUIET)
  if(_git_status EQUAL 0 AND _revision)
    set(GRANWAVE_GIT_REVISION ${_revision})
  endif()
endif()
set(_text "#pragma once\n// Generated at build time by cmake/git_revision.cmake: do not edit.\nnamespace granwave::build_info {\ninline constexpr const char* kGitRevision = \"${GRANWAVE_GIT_REVISION}\";\n}\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} _old)
endif()
if(NOT _old STREQUAL _text)
  file(WRITE ${OUTPUT} "${_text}")
endif()
