attcal_module(io
  SOURCES nmea_sentence.cpp
  DEPS attcal::core attcal::time attcal::geodesy Eigen3::Eigen)
