attcal_module(sim
  SOURCES
    random.cpp
    scenario.cpp
    scenario_reader.cpp
    route.cpp
    sea_state.cpp
    timeline.cpp
    trajectory.cpp
    truth.cpp
    antenna_errors.cpp
    sensor_model.cpp
    pos_writer.cpp
    sensor_writer.cpp
    truth_writer.cpp
    survey_writer.cpp
    rinex_observation_model.cpp
    rinex_obs_writer.cpp
    rinex_output.cpp
    simulate.cpp
  DEPS attcal::attitude attcal::gnss attcal::geodesy attcal::time attcal::core Eigen3::Eigen
  PRIVATE_DEPS attcal::io tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
