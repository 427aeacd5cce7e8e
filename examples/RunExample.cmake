# Runs one example program: it must exit with 0 and print what its header comment says (EXPECT, a regex).
#   cmake -DEXAMPLE=<executable> -DEXPECT=<regex> -P RunExample.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND "${EXAMPLE}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXAMPLE}: exit '${rc}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "${EXAMPLE}: the output does not match '${EXPECT}':\n${out}")
endif()
