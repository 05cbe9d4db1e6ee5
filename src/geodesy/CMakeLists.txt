attcal_module(geodesy SOURCES geodetic.cpp local_level.cpp
              DEPS attcal::core Eigen3::Eigen PRIVATE_DEPS GeographicLib::GeographicLib)
