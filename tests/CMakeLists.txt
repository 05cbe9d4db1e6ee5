find_package(GTest REQUIRED)
include(GoogleTest)

# Real data and format vectors are read by path from the shared folder beside the project.
set(ATTCAL_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared folder with formats and real data")

add_library(attcal_test_support INTERFACE)
target_include_directories(attcal_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(attcal_test_support INTERFACE
  ATTCAL_SHARED_DIR="${ATTCAL_SHARED_DIR}"
  ATTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(attcal_test_support INTERFACE GTest::gmock GTest::gtest_main attcal_build_flags)

# attcal_test(NAME SOURCES ... LIBS ...): one test program, its tests registered with CTest.
function(attcal_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE attcal_test_support ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

attcal_test(core_test SOURCES core/angle_test.cpp core/chi_square_test.cpp core/error_test.cpp core/fixed_decimal_test.cpp
            core/tally_test.cpp
            LIBS attcal::core)
attcal_test(time_test SOURCES time/time_test.cpp time/leap_seconds_test.cpp LIBS attcal::time)
attcal_test(geodesy_test SOURCES geodesy/geodetic_test.cpp geodesy/local_level_test.cpp
            LIBS attcal::geodesy GeographicLib::GeographicLib)
attcal_test(attitude_test SOURCES attitude/conventions_test.cpp attitude/direct_closed_form_test.cpp
            attitude/gauss_helmert_test.cpp attitude/gauss_helmert_statistics_test.cpp attitude/rejection_test.cpp
            attitude/weak_geometry_test.cpp
            LIBS attcal::attitude)
attcal_test(calibration_test SOURCES calibration/alignment_test.cpp calibration/comparison_test.cpp
            calibration/sample_store_test.cpp
            calibration/dms_test.cpp calibration/statistics_test.cpp LIBS attcal::calibration)
attcal_test(calibration_diagnostics_test SOURCES calibration/autocorrelation_test.cpp
            calibration/correction_uncertainty_test.cpp calibration/latency_test.cpp calibration/misalignment_test.cpp
            calibration/error_bins_test.cpp calibration/sounding_uncertainty_test.cpp
            calibration/sensor_diagnostics_test.cpp
            LIBS attcal::calibration)
attcal_test(io_test SOURCES io/nmea_sentence_test.cpp io/text_file_test.cpp io/survey_test.cpp io/survey_schema_test.cpp
            LIBS attcal::io)
attcal_test(io_positions_test SOURCES io/rtklib_pos_test.cpp io/nmea_positions_test.cpp io/position_csv_test.cpp
            io/position_real_data_test.cpp io/position_accounting_test.cpp
            LIBS attcal::io GeographicLib::GeographicLib)
attcal_test(io_sensor_test SOURCES io/sensor_vectors_test.cpp io/sensor_real_test.cpp io/sensor_convention_test.cpp
            io/sensor_time_test.cpp io/sensor_csv_test.cpp io/sensor_correct_test.cpp io/logger_clock_test.cpp
            LIBS attcal::io)
attcal_test(trial_test SOURCES trial/epoch_assembly_test.cpp trial/attitude_run_test.cpp
            trial/output_file_test.cpp trial/raw_gnss_test.cpp
            LIBS attcal::trial)
attcal_test(io_stream_test SOURCES io/stream_readers_test.cpp LIBS attcal::io GeographicLib::GeographicLib)
attcal_test(trial_stream_test SOURCES trial/trial_stream_test.cpp trial/vessel_speed_test.cpp
            LIBS attcal::trial attcal::sim)
attcal_test(sim_test SOURCES sim/scenario_test.cpp sim/determinism_test.cpp sim/geometry_test.cpp
            sim/motion_test.cpp sim/noise_test.cpp sim/sensor_file_test.cpp sim/pos_format_test.cpp
            sim/survey_file_test.cpp
            LIBS attcal::sim tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
attcal_test(sim_rinex_test SOURCES sim/rinex_observations_test.cpp sim/rinex_baselines_test.cpp
            LIBS attcal::sim attcal::gnss attcal::geodesy fmt::fmt)
attcal_test(e2e_test SOURCES e2e/simulated_trial_test.cpp e2e/field_check_test.cpp e2e/raw_gnss_trial_test.cpp
            LIBS attcal::trial attcal::sim attcal::geodesy)
attcal_test(diagnostics_test SOURCES diagnostics/latency_misalignment_test.cpp diagnostics/correction_coverage_test.cpp
            diagnostics/error_bins_soundings_test.cpp
            LIBS attcal::trial attcal::sim)
attcal_test(plan_test SOURCES plan/predicted_precision_test.cpp plan/plan_monte_carlo_test.cpp plan/precision_table_test.cpp
            plan/bias_resolution_test.cpp plan/plan_rendering_test.cpp LIBS attcal::plan fmt::fmt nlohmann_json::nlohmann_json)
attcal_test(report_test SOURCES report/display_series_test.cpp report/histogram_test.cpp report/html_report_test.cpp
            report/svg_chart_test.cpp
            LIBS attcal::trial attcal::sim)
add_subdirectory(gnss)
add_subdirectory(cli)
add_subdirectory(reference)
add_subdirectory(bad_input)
add_subdirectory(browser)

# The installed tree: CMake package (shared and static), pkg-config, and the installed demo. Not
# in a sanitizer build: its libraries need the sanitizer runtime, which a consumer does not link.
if(NOT ATTCAL_SANITIZE)
  add_test(NAME package.install_and_consume
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-check -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check.cmake)
  set_tests_properties(package.install_and_consume PROPERTIES LABELS package TIMEOUT 600)
endif()
