# SPDX-License-Identifier: MIT
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DLIBDIR=lib -P check.cmake
# Installs the build into WORK_DIR/prefix, builds tests/package/consumer against it and runs the
# three consumers (CMake package with the shared and the static library, pkg-config), then runs
# the installed executable's demo: nothing may come from the source or build tree.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: exit ${rc}\n${out}\n${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/attcal include/attcal/attitude/gauss_helmert.hpp share/attcal/demo/survey.toml
          share/attcal/report/uPlot.iife.min.js share/attcal/report/report.js
          share/man/man1/attcal.1.gz share/man/man1/attcal-run.1.gz share/doc/attcal/survey-file.md)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

set(ENV{PKG_CONFIG_PATH} ${prefix}/${LIBDIR}/pkgconfig)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${WORK_DIR}/consumer -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
foreach(consumer consumer_shared consumer_static consumer_pkgconfig)
  run(${WORK_DIR}/consumer/${consumer})
  message(STATUS "${consumer}: ${last_output}")
endforeach()

# The installed executable, moved away from the build, finds its own data.
run(${prefix}/bin/attcal --version)
run(${prefix}/bin/attcal demo --out ${WORK_DIR}/demo-out)
if(NOT EXISTS ${WORK_DIR}/demo-out/summary.json)
  message(FATAL_ERROR "the installed demo wrote no summary.json")
endif()
# report.html embeds the installed chart library.
file(READ ${WORK_DIR}/demo-out/report.html page)
string(FIND "${page}" "leeoniya/uPlot" chart_library)
if(chart_library EQUAL -1)
  message(FATAL_ERROR "the installed demo's report.html does not embed the chart library")
endif()
