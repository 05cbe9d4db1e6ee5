attcal_module(io
  SOURCES
    nmea_sentence.cpp
    position_record.cpp
    text_file.cpp
    survey_schema.cpp
    survey.cpp
    # antenna-position readers
    position_covariance.cpp
    position_log_builder.cpp
    rtklib_pos_header.cpp
    rtklib_pos.cpp
    nmea_positions.cpp
    position_csv.cpp
    position_stream.cpp
    # attitude-sensor log readers
    sensor_convention.cpp
    logger_tag.cpp
    pashr.cpp
    psxn.cpp
    prdid.cpp
    hdt.cpp
    tss1.cpp
    sensor_csv.cpp
    sensor_line.cpp
    sensor_log.cpp
    sensor_correct.cpp
    logger_clock.cpp
  DEPS attcal::core attcal::time attcal::geodesy attcal::attitude Eigen3::Eigen
  PRIVATE_DEPS tomlplusplus::tomlplusplus fmt::fmt)
