# SPDX-License-Identifier: MIT
# A project outside attcal that uses the installed package, built by tests/package/check.cmake
# against a fresh `cmake --install` tree: find_package(attcal CONFIG) with the shared and the
# static library, and pkg-config.
cmake_minimum_required(VERSION 3.25)
project(attcal_consumer CXX)

find_package(attcal 0.1 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ATTCAL_PC REQUIRED IMPORTED_TARGET attcal)

add_executable(consumer_shared consumer.cpp)
target_link_libraries(consumer_shared PRIVATE attcal::attcal)
add_executable(consumer_static consumer.cpp)
target_link_libraries(consumer_static PRIVATE attcal::attcal_static)
add_executable(consumer_pkgconfig consumer.cpp)
target_link_libraries(consumer_pkgconfig PRIVATE PkgConfig::ATTCAL_PC)
