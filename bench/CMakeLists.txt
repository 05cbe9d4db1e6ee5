# SPDX-License-Identifier: MIT
find_package(benchmark REQUIRED)

# attcal_benchmark(NAME SOURCES ... LIBS ...): one Google Benchmark program, built with the
# project's warnings. Run from the build tree, e.g. bench/attitude_bench --benchmark_repetitions=5.
function(attcal_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE attcal_build_flags benchmark::benchmark_main ${ARG_LIBS})
endfunction()

attcal_benchmark(attitude_bench SOURCES attitude_bench.cpp LIBS attcal::attitude)
attcal_benchmark(sensor_bench SOURCES sensor_bench.cpp LIBS attcal::io)
attcal_benchmark(io_bench SOURCES io_bench.cpp LIBS attcal::io attcal_allocator)
attcal_benchmark(alignment_bench SOURCES alignment_bench.cpp LIBS attcal::calibration)
attcal_benchmark(diagnostics_bench SOURCES diagnostics_bench.cpp LIBS attcal::calibration)
attcal_benchmark(text_bench SOURCES text_bench.cpp LIBS attcal::core)
# Not a Google Benchmark: the phases of one streamed field check (bench/README.md).
add_executable(trial_phases trial_phases.cpp)
target_link_libraries(trial_phases PRIVATE attcal_build_flags attcal_allocator attcal::trial)
target_compile_definitions(trial_phases PRIVATE ATTCAL_REPORT_ASSETS_DIR="${PROJECT_BINARY_DIR}/apps/share/attcal/report")
add_dependencies(trial_phases attcal_report_assets)
attcal_benchmark(gnss_bench SOURCES gnss_bench.cpp LIBS attcal::gnss)
target_compile_definitions(gnss_bench PRIVATE ATTCAL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
attcal_benchmark(lambda_bench SOURCES lambda_bench.cpp LIBS attcal::gnss)
