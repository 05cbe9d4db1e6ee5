# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(attcal VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Field check and calibration of vessel attitude sensors against multi-antenna GNSS")

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

option(ATTCAL_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(ATTCAL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(ATTCAL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ATTCAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ATTCAL_FUZZ "Build the libFuzzer targets in fuzz/ (clang; the library instrumented, ASan and UBSan)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(AttcalModule)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
include(AttcalGeographicLib)
include(AttcalAllocator)

add_subdirectory(src)
add_subdirectory(apps/attcal)
include(AttcalInstall)
include(AttcalPackage)

if(ATTCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ATTCAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(ATTCAL_FUZZ)
  add_subdirectory(fuzz)
endif()
