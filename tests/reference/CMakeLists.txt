# SPDX-License-Identifier: MIT
# A sensor compared with another attitude source on the real ships' logs of
# ../shared/data/sensor-real/: the surveys name the logs by the shared folder's path.
set(reference_surveys ${CMAKE_CURRENT_BINARY_DIR}/surveys)
file(REAL_PATH "${ATTCAL_SHARED_DIR}" ATTCAL_SHARED_DIR)  # without "..", as the reports name the files
foreach(pair nbp1406_s200_vs_s330 nbp1406_gyro_vs_s200 nbp1406_gyro_vs_s330 skq_gyro1_vs_seapath
        skq_gyro2_vs_seapath skq_gyro2_vs_gyro1)
  configure_file(surveys/${pair}.toml.in ${reference_surveys}/${pair}.toml @ONLY)
endforeach()

attcal_test(reference_test SOURCES reference_run_test.cpp reference_synthetic_test.cpp LIBS attcal::trial)
target_compile_definitions(reference_test PRIVATE ATTCAL_REFERENCE_SURVEYS="${reference_surveys}")

# attcal run on a survey with [reference]: the report on stdout, the files written.
add_test(NAME cli.run_reference
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:attcal>;run;${reference_surveys}/nbp1406_s200_vs_s330.toml;--out;run-reference"
                 -DEXPECT_RC=0
                 "-DEXPECT_REGEX=Angles compared: \\*\\*heading, pitch, roll\\*\\*.*Sensor minus reference.*Latency.*Not trusted.*NBP1406_PCOD.*1000 × ZDA: 1024 weeks early.*reference samples \\(epochs\\): 625.*Wrote run-reference/"
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_cli.cmake)
set_tests_properties(cli.run_reference PROPERTIES LABELS cli)

# attcal correct applies the reference comparison's corrections (heading only for a gyrocompass);
# attcal attitude has no antennas to solve with.
add_test(NAME cli.correct_reference
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:attcal>;correct;${reference_surveys}/nbp1406_gyro_vs_s330.toml;--in;${ATTCAL_SHARED_DIR}/data/sensor-real/nbp1406-palmer/NBP1406_gyr1-2014-08-01;--out;corrected/gyr1.log"
                 -DEXPECT_RC=0 "-DEXPECT_REGEX=Applied heading -[0-9]+\\.[0-9][0-9]\", pitch \\+0\\.00\", roll \\+0\\.00\" to 5000 records of 5000 lines"
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_cli.cmake)
add_test(NAME cli.attitude_reference
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:attcal>;attitude;${reference_surveys}/nbp1406_gyro_vs_s330.toml"
                 -DEXPECT_RC=2 "-DEXPECT_REGEX=nbp1406_gyro_vs_s330.toml: no \\[antennas\\]: the survey compares the sensor with its \\[reference\\]"
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_cli.cmake)
set_tests_properties(cli.correct_reference cli.attitude_reference PROPERTIES LABELS cli)
