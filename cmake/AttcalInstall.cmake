# SPDX-License-Identifier: MIT
# What `cmake --install` puts where (GNUInstallDirs), and the two ways to link the installed
# library:
#   find_package(attcal CONFIG)  ->  attcal::attcal (shared libattcal), attcal::attcal_static
#                                    (every module's static library), attcal::<module>
#   pkg-config attcal            ->  -lattcal
# Included after every module is defined (src/), so that ATTCAL_MODULES is complete.
include(CMakePackageConfigHelpers)

get_property(attcal_modules GLOBAL PROPERTY ATTCAL_MODULES)

# libattcal.so: the modules' objects (compiled position-independent) in one shared library.
add_library(attcal_shared SHARED)
foreach(module IN LISTS attcal_modules)
  target_sources(attcal_shared PRIVATE $<TARGET_OBJECTS:${module}>)
endforeach()
set_target_properties(attcal_shared PROPERTIES
  OUTPUT_NAME attcal EXPORT_NAME attcal
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(attcal_shared PUBLIC cxx_std_20)
target_include_directories(attcal_shared PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Public headers include Eigen and nlohmann/json; the rest is the implementation's.
target_link_libraries(attcal_shared
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE GeographicLib::GeographicLib fmt::fmt tomlplusplus::tomlplusplus)
add_library(attcal::attcal ALIAS attcal_shared)

# Every module's static library at once.
add_library(attcal_static INTERFACE)
target_link_libraries(attcal_static INTERFACE ${attcal_modules})
add_library(attcal::attcal_static ALIAS attcal_static)

install(TARGETS attcal_shared attcal_static ${attcal_modules} EXPORT attcalTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT development
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/attcal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  COMPONENT development)

set(attcal_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/attcal)
install(EXPORT attcalTargets NAMESPACE attcal:: DESTINATION ${attcal_cmake_dir} COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/attcalConfig.cmake.in
  ${PROJECT_BINARY_DIR}/attcalConfig.cmake INSTALL_DESTINATION ${attcal_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/attcalConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/attcalConfig.cmake ${PROJECT_BINARY_DIR}/attcalConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/AttcalGeographicLib.cmake
  DESTINATION ${attcal_cmake_dir} COMPONENT development)

# Relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH ATTCAL_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/attcal.pc.in ${PROJECT_BINARY_DIR}/attcal.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/attcal.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
  COMPONENT development)

# Data the executable reads at run time, found relative to it (apps/attcal/data_dir.hpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/demo ${PROJECT_SOURCE_DIR}/data/scenarios
  DESTINATION ${CMAKE_INSTALL_DATADIR}/attcal COMPONENT runtime)
# The chart library, script and style report.html embeds (AttcalReportAssets.cmake).
install(DIRECTORY ${PROJECT_BINARY_DIR}/apps/share/attcal/report DESTINATION ${CMAKE_INSTALL_DATADIR}/attcal
  COMPONENT runtime PATTERN .stamp EXCLUDE)
# The user's documents: the README, the user guide, the survey-file reference, the conventions.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime
  FILES_MATCHING PATTERN "*.md")
