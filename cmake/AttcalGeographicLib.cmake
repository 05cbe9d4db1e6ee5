# SPDX-License-Identifier: MIT
# GeographicLib::GeographicLib from Debian's FindGeographicLib module (the package ships no
# CMake config file), for the build and for consumers of the installed attcal package.
list(APPEND CMAKE_MODULE_PATH "/usr/share/cmake/geographiclib")
if(NOT TARGET GeographicLib::GeographicLib)
  find_package(GeographicLib REQUIRED)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GeographicLib_LIBRARIES}"
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}")
endif()
