# SPDX-License-Identifier: MIT
# Runs `attcal plan ... --json` for one attitude, parses its JSON and checks it.
#   cmake -DCOMMAND="exe;arg;..." -DLOW="h;p;r" -DHIGH="h;p;r" -P check_plan_json.cmake
# The command must exit 0 and print one JSON object with exactly the members sd_heading_arcsec,
# sd_pitch_arcsec and sd_roll_arcsec, each within [LOW, HIGH] (arc seconds; CMake has no
# floating-point arithmetic, so the caller gives the bounds; if() compares numbers as doubles).
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code ${rc}\n${out}${err}")
endif()
string(JSON type ERROR_VARIABLE json_error TYPE "${out}")
if(json_error OR NOT type STREQUAL "OBJECT")
  message(FATAL_ERROR "not a JSON object: ${json_error}\n${out}")
endif()
string(JSON members LENGTH "${out}")
if(NOT members EQUAL 3)
  message(FATAL_ERROR "${members} members, expected 3\n${out}")
endif()
set(keys sd_heading_arcsec sd_pitch_arcsec sd_roll_arcsec)
foreach(i RANGE 2)
  list(GET keys ${i} key)
  list(GET LOW ${i} low)
  list(GET HIGH ${i} high)
  string(JSON value ERROR_VARIABLE key_error GET "${out}" ${key})
  if(key_error)
    message(FATAL_ERROR "no ${key}: ${key_error}\n${out}")
  endif()
  if(NOT value MATCHES "^[0-9]+(\\.[0-9]+)?$" OR value LESS low OR value GREATER high)
    message(FATAL_ERROR "${key} = ${value}, expected ${low} .. ${high}\n${out}")
  endif()
endforeach()
message(STATUS "${out}")
