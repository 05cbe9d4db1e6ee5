attcal_module(attitude
  SOURCES conventions.cpp
  DEPS attcal::core Eigen3::Eigen)
