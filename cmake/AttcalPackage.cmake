# SPDX-License-Identifier: MIT
# Debian packages with CPack (`make package`): attcal (the executable, libattcal.so, data, manual
# pages; run-time dependencies found by dpkg-shlibdeps) and attcal-dev (headers, static libraries,
# the CMake package and pkg-config file; depends on attcal and on Debian's -dev packages of the
# libraries the public headers and the static libraries need).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME attcal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "attcal developers <attcal@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME attcal)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME attcal-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "attcal (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), nlohmann-json3-dev (>= 3.10), libfmt-dev, libgeographiclib-dev, libtomlplusplus-dev")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "Field check and calibration of vessel attitude sensors (MRU, gyrocompass, INS) against heading, pitch and roll from three or more GNSS antennas.")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "attcal library: headers, static libraries, CMake package and pkg-config file.")
include(CPack)
