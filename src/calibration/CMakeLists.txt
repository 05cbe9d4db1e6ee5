attcal_module(calibration
  SOURCES alignment.cpp sample_store.cpp comparison.cpp dms.cpp statistics.cpp
    autocorrelation.cpp hac_covariance.cpp gnss_series.cpp latency.cpp misalignment.cpp correction_uncertainty.cpp
    sensor_diagnostics.cpp error_bins.cpp sounding_uncertainty.cpp
  DEPS attcal::attitude attcal::time attcal::core Eigen3::Eigen)
