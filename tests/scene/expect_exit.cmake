# Runs a command and checks its exit code, and optionally its output.
#   cmake -DCOMMAND=<exe> -DARGS="a|b|c" -DEXPECT_EXIT=<n>
#         [-DEXPECT_STDERR=<regex>] [-DEXPECT_STDOUT=<file>]
#         [-DOUT=<file> -DEXPECT_OUT=<file>] [-DEXPECT_NO_FILE=<file>] -P expect_exit.cmake
# Arguments are separated by '|' so that ctest passes them through as one value.
string(REPLACE "|" ";" args "${ARGS}")
if(DEFINED EXPECT_NO_FILE)
  file(REMOVE "${EXPECT_NO_FILE}")
endif()
execute_process(COMMAND "${COMMAND}" ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit status '${rc}', expected ${EXPECT_EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(DEFINED EXPECT_STDOUT)
  file(READ "${EXPECT_STDOUT}" want)
  if(NOT out STREQUAL want)
    message(FATAL_ERROR "stdout differs from ${EXPECT_STDOUT}:\n${out}")
  endif()
endif()
if(DEFINED EXPECT_OUT)
  file(READ "${OUT}" got)
  file(READ "${EXPECT_OUT}" want)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "${OUT} differs from ${EXPECT_OUT}:\n${got}")
  endif()
endif()
if(DEFINED EXPECT_NO_FILE AND EXISTS "${EXPECT_NO_FILE}")
  message(FATAL_ERROR "${EXPECT_NO_FILE} was left behind")
endif()
message(STATUS "exit ${rc} as expected\n${err}")
