# Test driver for penumbra-batch (cmake -P): runs COMMAND in a fresh WORK_DIR
# and checks its exit status, output and the files it leaves.
#
#   COMMAND          the command line (a ;-list)
#   WORK_DIR         emptied first; the command runs there
#   EXPECT_EXIT      "0", "nonzero" or a number
#   STDOUT_REGEX     stdout must match (optional)
#   STDERR_REGEX     stderr must match (optional)
#   ONE_ERROR_LINE   ON: stderr is `warning:` lines and exactly one final
#                    `error:` line (contract §1 diagnostics)
#   MUST_EXIST       paths (relative to WORK_DIR) that must exist afterwards
#   MUST_NOT_EXIST   paths that must not
#   ONLY_FILES       the complete sorted list of files WORK_DIR may hold
#                    afterwards (catches stray temporary files); "" = empty
cmake_minimum_required(VERSION 3.20)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(
  COMMAND ${COMMAND}
  WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)

set(failures "")
if(EXPECT_EXIT STREQUAL "nonzero")
  if(status EQUAL 0 OR NOT status MATCHES "^[0-9]+$")
    string(APPEND failures "expected a non-zero exit status, got '${status}'\n")
  endif()
elseif(NOT status STREQUAL EXPECT_EXIT)
  string(APPEND failures "expected exit status ${EXPECT_EXIT}, got '${status}'\n")
endif()
if(DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  string(APPEND failures "stdout does not match '${STDOUT_REGEX}'\n")
endif()
if(DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  string(APPEND failures "stderr does not match '${STDERR_REGEX}'\n")
endif()
if(ONE_ERROR_LINE)
  string(REGEX REPLACE "\n$" "" trimmed "${err}")
  string(REPLACE ";" "," trimmed "${trimmed}")  # keep ;s from splitting lines
  string(REPLACE "\n" ";" lines "${trimmed}")
  list(LENGTH lines count)
  set(errors 0)
  foreach(line IN LISTS lines)
    if(line MATCHES "^error: ")
      math(EXPR errors "${errors} + 1")
    elseif(NOT line MATCHES "^warning: ")
      string(APPEND failures "stderr line is neither warning: nor error:: '${line}'\n")
    endif()
  endforeach()
  list(GET lines -1 last)
  if(NOT errors EQUAL 1 OR NOT last MATCHES "^error: ")
    string(APPEND failures "stderr must end with exactly one error: line\n")
  endif()
endif()
foreach(path IN LISTS MUST_EXIST)
  if(NOT EXISTS "${WORK_DIR}/${path}")
    string(APPEND failures "missing ${path}\n")
  endif()
endforeach()
foreach(path IN LISTS MUST_NOT_EXIST)
  if(EXISTS "${WORK_DIR}/${path}")
    string(APPEND failures "${path} should not exist\n")
  endif()
endforeach()
if(DEFINED ONLY_FILES)
  file(GLOB_RECURSE left RELATIVE "${WORK_DIR}" LIST_DIRECTORIES true "${WORK_DIR}/*" "${WORK_DIR}/.*")
  list(SORT left)
  list(SORT ONLY_FILES)
  if(NOT "${left}" STREQUAL "${ONLY_FILES}")
    string(APPEND failures "WORK_DIR holds '${left}', expected '${ONLY_FILES}'\n")
  endif()
endif()

if(failures)
  string(REPLACE ";" " " shown "${COMMAND}")
  message(FATAL_ERROR "${shown}\n${failures}--- stdout ---\n${out}--- stderr ---\n${err}")
endif()
