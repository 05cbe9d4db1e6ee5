attcal_module(report
  SOURCES
    attitude_csv.cpp
    summary.cpp
  DEPS attcal::attitude attcal::time attcal::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)
