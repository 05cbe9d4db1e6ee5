attcal_module(attitude
  SOURCES conventions.cpp
  DEPS attcal::core attcal::time Eigen3::Eigen)
