# SPDX-License-Identifier: MIT
# Bad input, end to end (issue 7 item 3): every case under cases/ (made by make_corpus.py, see
# README.md) runs through the CLI. check_run.cmake asserts the exit code, the message that names
# file and line where the run is refused, no crash and no hang, and, where the run completes,
# that summary.json accounts for every input line and every GNSS epoch. SUMMARY regexes pin the
# reasons a case must produce (a '.' stands for each quote of the JSON).

# attcal_bad_input(CASE RC REGEX [VERB run|attitude] [SUMMARY re...])
function(attcal_bad_input case rc regex)
  cmake_parse_arguments(ARG "" "VERB" "SUMMARY" ${ARGN})
  if(NOT ARG_VERB)
    set(ARG_VERB run)
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${ARG_VERB}-${case})
  add_test(NAME bad_input.${ARG_VERB}.${case}
           COMMAND ${CMAKE_COMMAND}
                   "-DCOMMAND=$<TARGET_FILE:attcal>;${ARG_VERB};${CMAKE_CURRENT_SOURCE_DIR}/cases/${case}/survey.toml;--out;${out};--quiet"
                   -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" -DOUT_DIR=${out} "-DSUMMARY_REGEX=${ARG_SUMMARY}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  set_tests_properties(bad_input.${ARG_VERB}.${case} PROPERTIES LABELS bad_input TIMEOUT 60)
endfunction()

# The sensor account of the good log in common/: 340 lines, 3 with a bad checksum (data/demo's).
set(clean_sensor ".read.: 340,[^a-z]*rejected.: [^a-z]*bad checksum.: 3[^a-z]*rejected_first")
set(all_solved ".solved.: 10[^0-9]")

# --- position files (antenna A2's RTKLIB .pos) ---
attcal_bad_input(pos_empty 2 "pos_empty/A2.pos: empty file: no header and no positions")
attcal_bad_input(pos_binary 2 "pos_binary/A2.pos:1: no column-label header line")
attcal_bad_input(pos_no_header 2 "pos_no_header/A2.pos:1: no column-label header line .* before the data")
attcal_bad_input(pos_missing_file 2 "pos_missing_file/no_such_A2.pos: cannot open")
foreach(verb run attitude)
  attcal_bad_input(pos_junk_after_header 0 "" VERB ${verb} SUMMARY "${all_solved}" ".wrong column count.: 6")
  attcal_bad_input(pos_truncated_last_line 0 "" VERB ${verb} SUMMARY "${all_solved}" ".wrong column count.: 1")
  attcal_bad_input(pos_crlf_mixed 0 "" VERB ${verb} SUMMARY "${all_solved}"
                   "pos_crlf_mixed/A2.pos.,[^a-z]*read.: 10,[^a-z]*rejected.: {}")
  attcal_bad_input(pos_non_monotonic 0 "" VERB ${verb} SUMMARY "${all_solved}")
  attcal_bad_input(pos_duplicate_time 0 "" VERB ${verb} SUMMARY "${all_solved}" ".duplicate epoch.: 1")
  attcal_bad_input(pos_nan_huge 0 "" VERB ${verb}
                   SUMMARY ".unparsable number.: 3" ".position out of range.: 1" ".covariance out of range.: 1")
  attcal_bad_input(pos_wrong_columns 0 "" VERB ${verb} SUMMARY ".wrong column count.: 3")
  # Every antenna on one line: each epoch rejected with its reason, none solved.
  attcal_bad_input(survey_collinear 0 "" VERB ${verb}
                   SUMMARY ".collinear or degenerate antenna geometry.: 10" ".solved.: 0")
endforeach()

# --- position CSV (antenna A2) ---
attcal_bad_input(csv_empty 2 "csv_empty/A2.csv: no header line naming the columns")
attcal_bad_input(csv_binary 2 "csv_binary/A2.csv:1: unknown column '[^\n]*\\.\\.\\.'\n")
attcal_bad_input(csv_header_only 0 "" SUMMARY "csv_header_only/A2.csv.,[^a-z]*read.: 0,")
attcal_bad_input(csv_truncated_last_line 0 "" SUMMARY "${all_solved}" ".wrong column count.: 1")
attcal_bad_input(csv_bad_cells 0 "" SUMMARY "${all_solved}" ".bad quality.: 1" ".unparsable number.: 1"
                 ".wrong column count.: 2")

# --- the survey file ---
attcal_bad_input(survey_unknown_key 2 "survey_unknown_key/survey.toml:5: unknown key 'colour' in \\[antennas\\]")
attcal_bad_input(survey_wrong_type 2 "survey_wrong_type/survey.toml:4: \\[antennas\\].sigma_m must be a number")
attcal_bad_input(survey_wrong_type_xyz 2 "survey_wrong_type_xyz/survey.toml:18: xyz_m must have three numbers")
attcal_bad_input(survey_missing_sensor 2 "survey_missing_sensor/no_such.nmea: cannot open")
attcal_bad_input(survey_two_antennas 2 "survey_two_antennas/survey.toml:2: at least three antennas are needed, the file names 2")
attcal_bad_input(survey_identical_coordinates 2
                 "survey_identical_coordinates/survey.toml:18: antenna 'A3' has the coordinates of antenna 'A2'")
attcal_bad_input(survey_binary 2 "survey_binary/survey.toml:1: ")
attcal_bad_input(survey_empty 2 "survey_empty/survey.toml: no \\[antennas\\] section")

# --- the sensor log ---
attcal_bad_input(sensor_empty 0 "" SUMMARY ".compared.: 0" ".outside sensor span.: 10")
attcal_bad_input(sensor_binary 0 "" SUMMARY ".compared.: 0" ".not an NMEA sentence.: 6")
attcal_bad_input(sensor_junk_lines 0 "" SUMMARY ".compared.: 9" ".not an NMEA sentence.: 6")
attcal_bad_input(sensor_truncated_last_line 0 "" SUMMARY ".compared.: 9" ".truncated.: 1")
attcal_bad_input(sensor_crlf_mixed 0 "" SUMMARY ".compared.: 9" "${clean_sensor}")
attcal_bad_input(sensor_non_monotonic 0 "" SUMMARY ".time not increasing.: 99")
attcal_bad_input(sensor_duplicate_time 0 "" SUMMARY ".compared.: 9" ".time not increasing.: 2")
attcal_bad_input(sensor_nan_huge 0 "" SUMMARY ".compared.: 9" ".malformed field.: 3" ".heading out of range.: 1")
attcal_bad_input(sensor_wrong_fields 0 "" SUMMARY ".compared.: 9" ".truncated.: 1" ".not an NMEA sentence.: 1")
attcal_bad_input(sensor_bad_time_tags 0 "" SUMMARY ".compared.: 9" ".bad time tag.: 7")
