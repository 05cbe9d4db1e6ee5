# cmake -DRNX2RTKP=... -DCONF=... -DOUT=... -DINPUTS="obs|nav[|nav...]" -P run_rnx2rtkp.cmake
# Runs RTKLIB's rnx2rtkp with trace level 4 (OUT.trace holds every satellite position and clock it
# computed); fails when rnx2rtkp is missing or fails.
if(NOT RNX2RTKP)
  message(FATAL_ERROR "rnx2rtkp not found: scripts/install-deps.sh installs the Debian package rtklib")
endif()
string(REPLACE "|" ";" inputs "${INPUTS}")
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
execute_process(COMMAND ${RNX2RTKP} -k ${CONF} -x 4 -o ${OUT} ${inputs}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT} OR NOT EXISTS ${OUT}.trace)
  message(FATAL_ERROR "rnx2rtkp failed (${rc}) on ${INPUTS}")
endif()
