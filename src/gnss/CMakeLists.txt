attcal_module(gnss
  SOURCES
    satellite.cpp
    time_systems.cpp
    read_report.cpp
    line_source.cpp
    # observation files
    observation.cpp
    obs_header_parser.cpp
    rinex_obs_reader.cpp
    rinex3_epochs.cpp
    rinex2_epochs.cpp
    # navigation files
    rinex_nav_reader.cpp
    # satellite orbits and clocks
    broadcast_orbit.cpp
    ephemeris_store.cpp
    emission.cpp
    # single-point positioning
    signals.cpp
    atmosphere.cpp
    spp.cpp
    # what the CLI shows and writes
    obs_summary.cpp
    pos_writer.cpp
    # carrier-phase baselines
    double_difference.cpp rigid_body_check.cpp baseline_filter.cpp baseline_run.cpp
    baselines_csv.cpp
    # integer ambiguities (LAMBDA)
    lambda_decorrelation.cpp lambda_search.cpp lambda_success_rate.cpp lambda_partial_fix.cpp
  DEPS attcal::geodesy attcal::time attcal::core Eigen3::Eigen)
