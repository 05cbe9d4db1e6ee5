attcal_module(plan
  SOURCES
    plan_model.cpp
    plan_observations.cpp
    predicted_precision.cpp
    precision_table.cpp
    bias_resolution.cpp
    trial_plan.cpp
    plan_rendering.cpp
  DEPS attcal::trial attcal::io attcal::attitude attcal::geodesy attcal::core Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json)
