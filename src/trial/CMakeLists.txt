attcal_module(trial
  SOURCES
    epoch_assembly.cpp
    epoch_observations.cpp
    solve_epoch.cpp
    attitude_run.cpp
    raw_gnss.cpp
    baseline_outputs.cpp
    accounting.cpp
    outputs.cpp
    trial_run.cpp
    reference_run.cpp
    reference_outputs.cpp
    trial_stream.cpp
    vessel_speed.cpp
  DEPS attcal::io attcal::gnss attcal::report attcal::calibration attcal::attitude attcal::geodesy attcal::time attcal::core
  PRIVATE_DEPS fmt::fmt)
