# Regenerates the reference pages into WORK_DIR and compares them with SOURCE_DOCS:
#   cmake -DDOCGEN=<openpost_docgen> -DSOURCE_DOCS=<docs/> -DWORK_DIR=<scratch> -P check_docs.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${DOCGEN} ${WORK_DIR} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "openpost_docgen failed (${status})")
endif()
foreach(page deck-reference.md variables.md messages.md)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/${page} ${SOURCE_DOCS}/${page}
                  RESULT_VARIABLE differs)
  if(differs)
    message(FATAL_ERROR "docs/${page} is out of date: run `cmake --build <build dir> --target docs` and commit it")
  endif()
endforeach()
