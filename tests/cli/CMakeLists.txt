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

# plan: the paper's reproduction figure through the survey file (10.0", 16.7", 16.0"; method.md), --json parsed.
set(plan_data ${PROJECT_SOURCE_DIR}/tests/plan/data)
add_test(NAME cli.plan_json COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:attcal>;plan;${plan_data}/paper_plan.toml;--heading;30;--pitch;1;--roll;2;--json" "-DLOW=9.9;16.6;15.9" "-DHIGH=10.1;16.8;16.1" -P ${PROJECT_SOURCE_DIR}/tests/plan/check_plan_json.cmake)
attcal_cli_test(plan_table 0 "heading.*level.*worst of pitch \\+-5, roll \\+-10 deg.*   345.0 .*max.*Smallest sensor bias resolvable at 95 %.*white errors assumed" plan ${plan_data}/paper_plan.toml)
attcal_cli_test(plan_text_attitude 0 "At heading 30, pitch 1, roll 2 deg.*heading (9\\.9|10\\.0)[0-9]\"   pitch 16\\.[67][0-9]\"   roll (15\\.9|16\\.0)[0-9]\"" plan ${plan_data}/paper_plan.toml --heading 30 --pitch 1 --roll 2)
attcal_cli_test(plan_without_plan 2 "no_plan.toml:26: no \\[plan\\] section: attcal plan needs \\[plan\\] gnss_sigma_enu_m" plan ${plan_data}/no_plan.toml --json)
attcal_cli_test(plan_bad_sigma 2 "bad_plan_sigma.toml:29: \\[plan\\].gnss_sigma_enu_m must have three numbers" plan ${plan_data}/bad_plan_sigma.toml)
attcal_cli_test(plan_unknown_key 2 "bad_plan_key.toml:30: unknown key 'step_deg' in \\[plan\\]" plan ${plan_data}/bad_plan_key.toml)
attcal_cli_test(plan_range 2 "bad_plan_range.toml:30: \\[plan\\].roll_amplitude_deg = 60.000000 is out of range" plan ${plan_data}/bad_plan_range.toml)
attcal_cli_test(plan_bad_heading 2 "--heading" plan ${plan_data}/paper_plan.toml --heading 400)

# gnss-info and spp on the real RINEX files (shared/data/gnss-real) and on a damaged file.
set(gnss_real ${ATTCAL_SHARED_DIR}/data/gnss-real)
set(gnss_bad ${PROJECT_SOURCE_DIR}/tests/gnss/data)
attcal_cli_test(gnss_info_mosaic 0 "RINEX 3.04 observations.*receiver: SEPT MOSAIC-X5.*span: 2024-06-24T08:20:00.000 to 2024-06-24T08:25:00.000 GPST.*epochs: 301 with observations.*gaps: 0.*GPS: 12 satellites, 3506 records.*C1C 3505.*base.nav: GPS 13, GLONASS 19, Galileo 67, BeiDou 32, QZSS 3 ephemerides"
                gnss-info ${gnss_real}/mosaic-x5-1m-static/base.obs ${gnss_real}/mosaic-x5-1m-static/base.nav)
attcal_cli_test(gnss_info_geonet 0 "RINEX 2.10 observations.*TRIMBLE 5700.*interval: 30.000 s \\(header\\).*epochs: 120 with observations \\(0 after a power failure\\), 3 events"
                gnss-info ${gnss_real}/geonet-0759-3040-3km/07590920.05o)
attcal_cli_test(gnss_info_bad 0 "interval: 1.000 s \\(most frequent spacing\\).*gaps: 1.*08:20:01.000 to 2024-06-24T08:20:05.000.*slips flagged: 1 phase.*rejected: 1 malformed observation.*bad_epochs.obs:8: malformed observation: G07.*bad_epochs.obs:13: truncated last epoch"
                gnss-info ${gnss_bad}/bad_epochs.obs)
attcal_cli_test(spp_mosaic 0 "301 observation epochs: 301 solved .*wrote spp-base.pos"
                spp ${gnss_real}/mosaic-x5-1m-static/base.obs ${gnss_real}/mosaic-x5-1m-static/base.nav --out spp-base.pos)
attcal_cli_test(spp_geonet 0 "120 observation epochs: 115 solved .*5 without a solution; 3 event records.*no solution: 5 weak geometry"
                spp ${gnss_real}/geonet-0759-3040-3km/07590920.05o ${gnss_real}/geonet-0759-3040-3km/07590920.05n --out spp-0759.pos)
attcal_cli_test(spp_missing_nav 2 "no_such.nav: cannot open"
                spp ${gnss_real}/mosaic-x5-1m-static/base.obs no_such.nav --out spp-x.pos)
attcal_cli_test(spp_nav_as_obs 2 "base.nav:1: not an observation file"
                spp ${gnss_real}/mosaic-x5-1m-static/base.nav ${gnss_real}/mosaic-x5-1m-static/base.nav --out spp-x.pos)
attcal_cli_test(spp_bad_systems 2 "--systems: 'X' is not one of G R E C J I"
                spp ${gnss_real}/mosaic-x5-1m-static/base.obs ${gnss_real}/mosaic-x5-1m-static/base.nav --systems GX --out spp-x.pos)

# baselines on the real mosaic-X5 pair: the issue's >= 99 % of the 301 epochs fixed (298 or more).
set(mosaic ${gnss_real}/mosaic-x5-1m-static)
attcal_cli_test(baselines_help 0 "--nav.*--out.*--static.*--systems.*--signals" baselines --help)
attcal_cli_test(baselines_mosaic 0 "301 antenna-1 epochs processed: (29[89]|30[01]) fixed.*A1 .*base.obs: 301 epochs with observations.*A2 .*rover.obs: 301 epochs.*without an antenna-1 partner 0.*slips"
                baselines ${mosaic}/base.obs ${mosaic}/rover.obs --nav ${mosaic}/base.nav --out baselines-mosaic)
attcal_cli_test(baselines_missing_nav 2 "no_such.nav: cannot open"
                baselines ${mosaic}/base.obs ${mosaic}/rover.obs --nav no_such.nav --out baselines-x)
attcal_cli_test(baselines_missing_obs 2 "no_such.obs: cannot open"
                baselines ${mosaic}/base.obs no_such.obs --nav ${mosaic}/base.nav --out baselines-x)
attcal_cli_test(baselines_one_obs 2 "obs: at least two observation files, or one survey file"
                baselines ${mosaic}/base.obs --nav ${mosaic}/base.nav --out baselines-x)
# baselines from a survey: it must be raw observations, and it sets what the options would.
attcal_cli_test(baselines_survey_of_positions 2 "survey.toml:[0-9]+: \\[gnss\\] format is not \"rinex\""
                baselines ${PROJECT_SOURCE_DIR}/data/demo/survey.toml --out baselines-x)
attcal_cli_test(baselines_survey_and_option 2 "--systems: the survey's \\[gnss\\] section sets this"
                baselines ${PROJECT_SOURCE_DIR}/data/demo/survey.toml --systems G)

# From raw observations end to end: the shipped four-antenna RINEX scenario simulated, then run:
# the baselines' section and files beside the attitude and the comparison.
add_test(NAME cli.rinex_simulate COMMAND attcal simulate ${PROJECT_SOURCE_DIR}/data/scenarios/rinex.toml --out sim-rinex
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.rinex_simulate PROPERTIES LABELS cli FIXTURES_SETUP sim_rinex)
attcal_cli_test(rinex_run 0 "## GNSS baselines.*A1-A4 \\| 9[0-9][0-9] \\| (8[0-9][0-9]|900) .*observations A4 .*Wrote .*baselines.csv"
                run sim-rinex/survey.toml)
attcal_cli_test(rinex_baselines 0 "antenna-1 epochs processed.*rigid-body test"
                baselines sim-rinex/survey.toml --out sim-rinex/baselines)
set_tests_properties(cli.rinex_run cli.rinex_baselines PROPERTIES FIXTURES_REQUIRED sim_rinex)
attcal_cli_test(baselines_bad_systems 2 "--systems: 'X' is not one of G R E C J I"
                baselines ${mosaic}/base.obs ${mosaic}/rover.obs --nav ${mosaic}/base.nav --systems GX --out baselines-x)
# A static start at the dock, then kinematic; --static excludes it.
attcal_cli_test(baselines_static_start 0 "301 antenna-1 epochs processed: 301 fixed, 0 float"
                baselines ${mosaic}/base.obs ${mosaic}/rover.obs --nav ${mosaic}/base.nav --static-start 150 --out baselines-ss)
attcal_cli_test(baselines_static_start_static 2 "--static excludes --static-start"
                baselines ${mosaic}/base.obs ${mosaic}/rover.obs --nav ${mosaic}/base.nav --static-start 150 --static --out baselines-ss2)
# GLONASS's FDMA carriers (two mosaic-X5 receivers: equal inter-frequency biases), with GPS.
attcal_cli_test(baselines_glonass 0 "301 antenna-1 epochs processed: 301 fixed, 0 float"
                baselines ${mosaic}/base.obs ${mosaic}/rover.obs --nav ${mosaic}/base.nav --systems GR --out baselines-gr)

# Version from one place; manual pages from the same definitions as --help.
attcal_cli_test(version 0 "^attcal [0-9]+\\.[0-9]+\\.[0-9]+" --version)
add_test(NAME cli.man_pages
         COMMAND ${CMAKE_COMMAND} -DATTCAL=$<TARGET_FILE:attcal> -DMAN_DIR=${PROJECT_BINARY_DIR}/man
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/man_pages.cmake)
set_tests_properties(cli.man_pages PROPERTIES LABELS cli)

# The progress line: only on a terminal, only for runs over about 2 s, never with --quiet.
add_test(NAME cli.progress
         COMMAND ${CMAKE_COMMAND} -DATTCAL=$<TARGET_FILE:attcal> -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/progress_trial.toml
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/progress.cmake)
set_tests_properties(cli.progress PROPERTIES LABELS cli TIMEOUT 300)
