# SPDX-License-Identifier: MIT
# The CLI through CTest: exit codes (design.md: 0 done, 2 bad input, 3 --strict failure) and
# messages naming file and line.

# attcal_cli_test(NAME RC REGEX ARGS...)
function(attcal_cli_test name rc regex)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:attcal>;${ARGN}" -DEXPECT_RC=${rc}
                   "-DEXPECT_REGEX=${regex}" -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_cli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad)

attcal_cli_test(help 0 "attitude.*run.*correct.*demo" --help)
attcal_cli_test(attitude_help 0 "survey.*--out" attitude --help)
attcal_cli_test(run_help 0 "--strict" run --help)
attcal_cli_test(correct_help 0 "--in.*--out" correct --help)
attcal_cli_test(demo_help 0 "--data" demo --help)
attcal_cli_test(no_verb 2 "A subcommand is required")
attcal_cli_test(unknown_option 2 "--nonsense" attitude ${bad}/unknown_key.toml --nonsense)
attcal_cli_test(missing_survey 2 "nonexistent.toml: cannot open" attitude nonexistent.toml)
attcal_cli_test(unknown_key 2 "unknown_key.toml:7: unknown key 'colour' in \\[antennas.antenna\\]"
                attitude ${bad}/unknown_key.toml)
attcal_cli_test(two_antennas 2 "two_antennas.toml:2: at least three antennas are needed, the file names 2"
                attitude ${bad}/two_antennas.toml)
attcal_cli_test(missing_positions 2 "no_such_A1.pos: cannot open" attitude ${bad}/missing_positions.toml)
attcal_cli_test(run_without_sensor 2 "no \\[sensor\\] section" run ${bad}/missing_positions.toml)

# simulate: values out of range name the line of their key.
attcal_cli_test(simulate_help 0 "scenario.*--out" simulate --help)
attcal_cli_test(simulate_range 2 "scenario_duration.toml:3: trial.duration_s = -5 is outside \\(0, 86400\\]"
                simulate ${bad}/scenario_duration.toml --out sim-bad)
attcal_cli_test(simulate_leg 2 "scenario_leg_speed.toml:4: route.legs\\[2\\].speed_kn = 45 is outside"
                simulate ${bad}/scenario_leg_speed.toml --out sim-bad)

# The shipped demo: the whole chain, the report on stdout; the paper's sensor fails its nominal
# accuracy, which --strict turns into exit code 3.
set(demo ${PROJECT_SOURCE_DIR}/data/demo)
attcal_cli_test(demo 0 "Table 2.*Table 3.*verdict.*FAIL.*GNSS epochs: 301.*9900 lines read" demo --out demo-out)
attcal_cli_test(run_strict_fails 3 "" run ${demo}/survey.toml --out run-strict --strict --quiet)

# Version from one place; manual pages from the same definitions as --help.
attcal_cli_test(version 0 "^attcal [0-9]+\\.[0-9]+\\.[0-9]+" --version)
add_test(NAME cli.man_pages
         COMMAND ${CMAKE_COMMAND} -DATTCAL=$<TARGET_FILE:attcal> -DMAN_DIR=${PROJECT_BINARY_DIR}/man
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/man_pages.cmake)
set_tests_properties(cli.man_pages PROPERTIES LABELS cli)
