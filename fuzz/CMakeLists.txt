# SPDX-License-Identifier: MIT
# libFuzzer targets, one per parser (README.md in this folder). Built when ATTCAL_FUZZ is on, with
# clang: the library's own code is instrumented for coverage and with ASan and UBSan through
# attcal_build_flags, the targets link libFuzzer. cmake --preset fuzz; fuzz/run.sh SECONDS.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ATTCAL_FUZZ needs clang (libFuzzer): cmake --preset fuzz, or -DCMAKE_CXX_COMPILER=clang++")
endif()

# libstdc++'s checked operator[] (string_view, array, vector) turns an out-of-range index into
# a finding even where it stays inside an allocation ASan would not flag.
target_compile_options(attcal_build_flags INTERFACE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
target_link_options(attcal_build_flags INTERFACE -fsanitize=address,undefined)

add_custom_target(attcal_fuzzers)

# attcal_fuzzer(NAME LIBS ...): fuzz/NAME.cpp as the program fuzz_NAME.
function(attcal_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE attcal_build_flags ${ARG_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(attcal_fuzzers fuzz_${name})
endfunction()

# GNSS positions
attcal_fuzzer(rtklib_pos LIBS attcal::io)
attcal_fuzzer(nmea_positions LIBS attcal::io)
attcal_fuzzer(nmea_gga LIBS attcal::io)
attcal_fuzzer(nmea_gst LIBS attcal::io)
attcal_fuzzer(nmea_zda LIBS attcal::io)
attcal_fuzzer(position_csv LIBS attcal::io)
# NMEA framing and fields
attcal_fuzzer(nmea_sentence LIBS attcal::io)
# attitude-sensor logs
attcal_fuzzer(sensor_nmea LIBS attcal::io)
attcal_fuzzer(sensor_hdt LIBS attcal::io)
attcal_fuzzer(sensor_psxn LIBS attcal::io)
attcal_fuzzer(sensor_pashr LIBS attcal::io)
attcal_fuzzer(sensor_prdid LIBS attcal::io)
attcal_fuzzer(sensor_tss1 LIBS attcal::io)
attcal_fuzzer(sensor_csv LIBS attcal::io)
attcal_fuzzer(sensor_correct LIBS attcal::io)
attcal_fuzzer(logger_tag LIBS attcal::io)
attcal_fuzzer(logger_clock LIBS attcal::io)
# RINEX
attcal_fuzzer(rinex_obs LIBS attcal::gnss)
attcal_fuzzer(rinex_nav LIBS attcal::gnss)
# configuration files and times
attcal_fuzzer(survey LIBS attcal::io)
attcal_fuzzer(scenario LIBS attcal::sim)
attcal_fuzzer(iso_time LIBS attcal::io)
