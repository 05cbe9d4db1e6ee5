attcal_module(io
  SOURCES
    nmea_sentence.cpp
    position_record.cpp
    text_file.cpp
    survey.cpp
    # antenna-position readers
    # attitude-sensor log readers
  DEPS attcal::core attcal::time attcal::geodesy attcal::attitude Eigen3::Eigen
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
