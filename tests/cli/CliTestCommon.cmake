# Shared by the command-line test scripts: include() it after setting ERRT (the errt executable).

# run(<expected> args...): runs errt with args and sets OUT, ERR and RC in the caller. <expected> is `ok` (exit 0)
# or a regular expression the one-line error must match after "errt: error: " (bad input: a non-zero exit and
# exactly one line on stderr). TIMEOUT (seconds, default 120) and RUN_DIRECTORY (the working directory, default the
# script's) may be set by the caller.
function(run expected)
  if(NOT DEFINED TIMEOUT)
    set(TIMEOUT 120)
  endif()
  set(directory)
  if(DEFINED RUN_DIRECTORY)
    set(directory WORKING_DIRECTORY "${RUN_DIRECTORY}")
  endif()
  execute_process(COMMAND "${ERRT}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT ${TIMEOUT} ${directory})
  set(OUT "${out}" PARENT_SCOPE)
  set(ERR "${err}" PARENT_SCOPE)
  set(RC "${rc}" PARENT_SCOPE)
  if(expected STREQUAL "ok")
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "errt ${ARGN}: exit ${rc}, expected 0\nstdout: ${out}\nstderr: ${err}")
    endif()
  else()
    if(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$")
      message(FATAL_ERROR "errt ${ARGN}: exit '${rc}', expected a non-zero exit code\nstderr: ${err}")
    endif()
    string(REGEX MATCHALL "\n" newlines "${err}")
    list(LENGTH newlines lines)
    if(NOT lines EQUAL 1 OR NOT err MATCHES "^errt: error: ${expected}")
      message(FATAL_ERROR "errt ${ARGN}: expected one line 'errt: error: ${expected}...' on stderr, got:\n${err}")
    endif()
  endif()
endfunction()

# expect_match(<text> <regex>): fails unless text matches regex.
function(expect_match text regex)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "expected a match for '${regex}' in:\n${text}")
  endif()
endfunction()
