# Runs Doxygen on the project's Doxyfile (docs/CMakeLists.txt: WARN_IF_UNDOCUMENTED) and fails on any warning or
# error: an undocumented public declaration, or a link in docs/*.md that Doxygen cannot resolve. The pages go to
# OUT, not to the docs target's folder.
# Arguments: -DDOXYGEN=<doxygen> -DDOXYFILE=<Doxyfile> -DOUT=<folder>.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
file(READ "${DOXYFILE}" config)
file(WRITE "${OUT}/Doxyfile" "${config}\nOUTPUT_DIRECTORY = \"${OUT}\"\n")
execute_process(COMMAND "${DOXYGEN}" "${OUT}/Doxyfile" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen exited with ${rc}:\n${err}")
endif()
if(err MATCHES "warning|error")
  message(FATAL_ERROR "Doxygen reported:\n${err}")
endif()
if(NOT EXISTS "${OUT}/html/index.html")
  message(FATAL_ERROR "Doxygen wrote no ${OUT}/html/index.html:\n${err}")
endif()
