# Runs a command and checks its exit status and output, for command-line tests:
#   cmake -DCOMMAND="<exe>;<args...>" -DEXPECT_STATUS=<n>[;<n>...] [-DEXPECT_OUTPUT=<regex>] -P expect_exit.cmake
# EXPECT_STATUS lists the statuses accepted (a crash's status is its signal's name, never accepted);
# EXPECT_OUTPUT is matched against standard output and standard error together.
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status IN_LIST EXPECT_STATUS)
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
