# SPDX-License-Identifier: MIT
# The progress line (issue 7 item 7): `attcal run` shows "attcal: <stage> ..." on standard error
# when it runs longer than about two seconds and standard error is a terminal (script(1) gives the
# run one), and erases it at the end; nothing with --quiet, nothing when stderr is not a terminal.
#   cmake -DATTCAL=exe -DSCENARIO=toml -DWORKDIR=dir -P progress.cmake
set(trial ${WORKDIR}/progress-trial)
execute_process(COMMAND ${ATTCAL} simulate ${SCENARIO} --out ${trial} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate: exit code ${rc}")
endif()
set(run ${ATTCAL} run ${trial}/survey.toml --out ${trial}/out)
set(line "attcal: (reading the inputs +[0-9]+ % of [0-9]+ MB|computing the diagnostics|writing the outputs) \\([0-9]+ s\\)")

# stderr not a terminal: nothing on it, quiet or not.
foreach(quiet "" "--quiet")
  execute_process(COMMAND ${run} ${quiet} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
    message(FATAL_ERROR "run ${quiet} with stderr not a terminal: exit code ${rc}, stderr '${err}'")
  endif()
endforeach()

# On a terminal (stdout to /dev/null: what script records is stderr).
string(REPLACE ";" " " run_line "${run}")
string(TIMESTAMP t0 "%s")
execute_process(COMMAND script -qec "${run_line} > /dev/null" /dev/null RESULT_VARIABLE rc OUTPUT_VARIABLE tty)
string(TIMESTAMP t1 "%s")
math(EXPR elapsed "${t1} - ${t0}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run on a terminal: exit code ${rc}\n${tty}")
endif()
if(elapsed GREATER_EQUAL 4)
  if(NOT tty MATCHES "${line}")
    message(FATAL_ERROR "a ${elapsed} s run on a terminal showed no progress line:\n${tty}")
  endif()
  string(ASCII 27 esc)
  if(NOT tty MATCHES "\r${esc}\\[K$")
    message(FATAL_ERROR "the progress line was not erased at the end:\n${tty}")
  endif()
elseif(elapsed LESS 2 AND tty MATCHES "attcal: ")
  message(FATAL_ERROR "a ${elapsed} s run showed a progress line:\n${tty}")
endif()
message(STATUS "run on a terminal: ${elapsed} s")

execute_process(COMMAND script -qec "${run_line} --quiet" /dev/null RESULT_VARIABLE rc OUTPUT_VARIABLE tty)
if(NOT rc EQUAL 0 OR tty MATCHES "attcal: ")
  message(FATAL_ERROR "run --quiet on a terminal: exit code ${rc}, output '${tty}'")
endif()
