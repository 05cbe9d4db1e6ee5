# The version and git revision, refreshed at every build (cmake/AttcalRevision.cmake).
set(version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/version_data.hpp)
add_custom_target(attcal_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${version_header}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/AttcalRevision.cmake
  BYPRODUCTS ${version_header}
  COMMENT "Version header")

attcal_module(core SOURCES chi_square.cpp error.cpp fixed_decimal.cpp tally.cpp version.cpp)
add_dependencies(attcal_core attcal_revision)
target_include_directories(attcal_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
