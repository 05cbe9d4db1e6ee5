# The leap-second table is data (data/leap_seconds.txt), compiled in so that nothing at run time
# looks into the source tree.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/leap_seconds.txt)
file(READ ${PROJECT_SOURCE_DIR}/data/leap_seconds.txt ATTCAL_LEAP_SECONDS_TEXT)
configure_file(leap_seconds_data.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/leap_seconds_data.hpp @ONLY)

attcal_module(time SOURCES time.cpp leap_seconds.cpp DEPS attcal::core PRIVATE_DEPS fmt::fmt)
target_include_directories(attcal_time PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
