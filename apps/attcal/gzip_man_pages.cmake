# SPDX-License-Identifier: MIT
# cmake -DMAN_DIR=dir -DOUT_DIR=dir -P gzip_man_pages.cmake
# Each manual page of MAN_DIR compressed into OUT_DIR as Debian installs them (gzip -9n: no name
# or time stamp in the header, so the package is reproducible).
find_program(GZIP gzip REQUIRED)
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
file(GLOB pages ${MAN_DIR}/*.1)
foreach(page IN LISTS pages)
  get_filename_component(name ${page} NAME)
  execute_process(COMMAND ${GZIP} -9nc ${page} OUTPUT_FILE ${OUT_DIR}/${name}.gz RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip ${page}: exit ${rc}")
  endif()
endforeach()
