# Runs one case of the `errt nmpc` command-line tests on tests/data/nmpc_line.csv.
#   cmake -DERRT=<errt executable> -DDATA=<tests/data> -DWORK=<scratch dir> -DCASE=<name> -P NmpcCliTest.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/CliTestCommon.cmake)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

if(CASE STREQUAL "json")
  # A solve: exit 0, valid JSON whose status is success, a finite actuation cost, nothing on stderr.
  run(ok nmpc --path "${DATA}/nmpc_line.csv" --config "${DATA}/nmpc_config.yaml" --json)
  string(JSON status GET "${OUT}" status)
  string(JSON actuation GET "${OUT}" actuation)
  if(NOT status STREQUAL "success" OR NOT actuation MATCHES "^[0-9.e+-]+$")
    message(FATAL_ERROR "status '${status}', actuation '${actuation}':\n${OUT}")
  endif()
  if(NOT ERR STREQUAL "")
    message(FATAL_ERROR "a solve wrote to stderr:\n${ERR}")
  endif()
elseif(CASE STREQUAL "bad_csv")
  # Not a path file (a YAML file): one line naming the file, its line and the expected header; exit 2.
  run("[^\n]*nmpc_config.yaml:2: expected the header 'x,y,z'" nmpc --path "${DATA}/nmpc_config.yaml")
  if(NOT RC EQUAL 2)
    message(FATAL_ERROR "exit ${RC}, expected 2")
  endif()
else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
