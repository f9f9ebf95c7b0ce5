# One penumbra-render test, run with `cmake -D... -P RunRender.cmake`:
#   COMMAND        the command line (a list)
#   WORK_DIR       emptied, then the working directory
#   EXPECT_EXIT    0, nonzero or a number
#   ONE_ERROR_LINE standard error is exactly one line starting "error: "
#   STDOUT_REGEX, STDERR_REGEX
#   PICTURE, SIZE (WxH), MIN_COLOURS, CHECKER: check-picture's verdict on
#                  the PNG written
#   MUST_NOT_EXIST paths (relative to WORK_DIR) that must not be there
# Whatever happens, no temporary file (.NAME.tmp-PID) may be left behind.

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND ${COMMAND}
  WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit: ${rc}\nstdout:\n${out}\nstderr:\n${err}")

if(EXPECT_EXIT STREQUAL "nonzero")
  if(rc STREQUAL "0" OR NOT rc MATCHES "^[0-9]+$")
    message(FATAL_ERROR "expected a non-zero exit status, got '${rc}'")
  endif()
elseif(NOT rc STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "expected exit status ${EXPECT_EXIT}, got '${rc}'")
endif()
if(ONE_ERROR_LINE AND NOT err MATCHES "^error: [^\n]+\n$")
  message(FATAL_ERROR "standard error is not one 'error: ' line")
endif()
if(DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  message(FATAL_ERROR "standard output does not match '${STDOUT_REGEX}'")
endif()
if(DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  message(FATAL_ERROR "standard error does not match '${STDERR_REGEX}'")
endif()

file(GLOB_RECURSE leftovers LIST_DIRECTORIES false "${WORK_DIR}/.*.tmp-*")
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()
foreach(path IN LISTS MUST_NOT_EXIST)
  if(EXISTS "${WORK_DIR}/${path}")
    message(FATAL_ERROR "'${path}' exists")
  endif()
endforeach()

if(DEFINED PICTURE)
  string(REGEX MATCH "^([0-9]+)x([0-9]+)$" size "${SIZE}")
  execute_process(COMMAND "${CHECKER}" "${WORK_DIR}/${PICTURE}" ${CMAKE_MATCH_1} ${CMAKE_MATCH_2}
                          ${MIN_COLOURS}
    RESULT_VARIABLE check_rc OUTPUT_VARIABLE check_out ERROR_VARIABLE check_err)
  message(STATUS "${check_out}${check_err}")
  if(NOT check_rc STREQUAL "0")
    message(FATAL_ERROR "the picture fails: ${check_err}")
  endif()
endif()
