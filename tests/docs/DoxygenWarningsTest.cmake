# Runs Doxygen on the project's Doxyfile (docs/CMakeLists.txt: WARN_IF_UNDOCUMENTED) and fails on any warning: an
# undocumented public declaration, or a link in docs/*.md that Doxygen cannot resolve.
# Arguments: -DDOXYGEN=<doxygen> -DDOXYFILE=<Doxyfile>.
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen exited with ${rc}:\n${err}")
endif()
if(err MATCHES "warning")
  message(FATAL_ERROR "Doxygen warnings:\n${err}")
endif()
