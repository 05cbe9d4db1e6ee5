attcal_module(calibration
  SOURCES alignment.cpp comparison.cpp dms.cpp statistics.cpp
  DEPS attcal::attitude attcal::time attcal::core Eigen3::Eigen)
