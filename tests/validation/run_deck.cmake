# Runs `openpost run DECK -o OUTDIR` into an emptied OUTDIR, so that a later comparison never
# reads a trajectory left by an earlier build; fails unless the run exits 0 and writes
# OUTDIR/trajectory.csv. Run as:
#   cmake -DOPENPOST=<exe> -DDECK=<deck> -DOUTDIR=<dir> -P run_deck.cmake
cmake_minimum_required(VERSION 3.25)

foreach(var OPENPOST DECK OUTDIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_deck: ${var} not given")
  endif()
endforeach()

file(REMOVE_RECURSE "${OUTDIR}")
execute_process(COMMAND "${OPENPOST}" run "${DECK}" -o "${OUTDIR}" RESULT_VARIABLE status)
if(NOT status STREQUAL "0")
  message(FATAL_ERROR "openpost run ${DECK} -o ${OUTDIR}: exit status ${status}")
endif()
if(NOT EXISTS "${OUTDIR}/trajectory.csv")
  message(FATAL_ERROR "openpost run ${DECK}: no ${OUTDIR}/trajectory.csv")
endif()
