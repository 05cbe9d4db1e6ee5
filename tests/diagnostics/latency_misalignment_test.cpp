// SPDX-License-Identifier: MIT
// Issue 6, items 1 and 2, against the simulator's injected truth.
//
// Latency: trials with the sensor late by -0.2, 0 and +0.2 s (none of it declared in the survey
// file) must give it back within 2 ms. The scenario is the simulator's default sea trial (roll
// 2.5 deg at 7.5 s and more, pitch 1 deg at 6.2 s: the motion the estimate needs), GNSS at 5 Hz
// with its default errors (multipath included), the Table 3 sensor (bias and noise), ten
// minutes. Per epoch the lag is measured to sigma / rate ~ 85" / 3500"/s ~ 25 ms (pitch, the
// quieter angle); over ~3000 epochs its sd is about 0.5 ms, so 2 ms is four sd.
//
// Misalignment: 0.2 deg about each axis in turn must come back within 5". GNSS errors white
// (multipath off) and an exact survey: a multipath error correlated over 30 s, or a BF survey
// error, rotates the GNSS body frame itself by tens of arc seconds for the whole trial, and
// the estimate is relative to that frame (docs/diagnostics.md). Sensor noise 72"/36"/36", no
// bias (a bias and a mounting rotation read the same at level attitude), ten minutes at 5 Hz:
// sd about 1.5" for heading, well under 1" for pitch and roll.

#include <gtest/gtest.h>

#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/report/diagnostics_report.hpp"
#include "simulated_run.hpp"

namespace attcal {
namespace {

sim::Scenario five_hz_trial(std::uint64_t seed) {
  sim::Scenario s;
  s.trial.seed = seed;
  s.trial.duration_s = 600.0;
  s.trial.gnss_rate_hz = 5.0;
  return s;
}

class LatencyRecovery : public ::testing::TestWithParam<double> {};

TEST_P(LatencyRecovery, InjectedLatencyIsRecoveredWithin2Ms) {
  const double tau = GetParam();
  sim::Scenario s = five_hz_trial(61);
  s.sensor.latency_s = tau;
  s.sensor.declared_latency_s = 0.0;
  const trial::TrialRun run = diagnostics_testing::simulate_and_run(s, "latency");
  const calibration::LatencyEstimate& l = run.diagnostics.latency;
  ASSERT_TRUE(l.ok) << l.why;
  RecordProperty("estimate_ms", std::to_string(l.estimate_s * 1e3));
  RecordProperty("sd_ms", std::to_string(l.sd_s * 1e3));
  EXPECT_NEAR(l.estimate_s, tau, 2e-3) << "sd " << l.sd_s * 1e3 << " ms";
  // The reported sd says what the estimate can do; it must not claim more than it does.
  EXPECT_LT(std::abs(l.estimate_s - tau), 4.0 * l.sd_s);
  EXPECT_LT(l.sd_s, 1e-3);
  // The cross-correlation curve peaks at the same lag to within a tenth of its 50 ms grid step.
  EXPECT_NEAR(l.curve_peak_s, tau, 0.01);
  // The biases estimated jointly are the injected ones (Table 3) within 5 standard errors of a
  // mean of the sensor noise over the epochs.
  const double n = static_cast<double>(l.epochs);
  EXPECT_NEAR(rad_to_deg(l.bias_rad[0]), s.sensor.bias_deg.heading, 5.0 * s.sensor.noise_deg.heading / std::sqrt(n));
  EXPECT_NEAR(rad_to_deg(l.bias_rad[1]), s.sensor.bias_deg.pitch, 5.0 * s.sensor.noise_deg.pitch / std::sqrt(n));
  EXPECT_NEAR(rad_to_deg(l.bias_rad[2]), s.sensor.bias_deg.roll, 5.0 * s.sensor.noise_deg.roll / std::sqrt(n));
}

INSTANTIATE_TEST_SUITE_P(Simulated, LatencyRecovery, ::testing::Values(-0.2, 0.0, 0.2),
                         [](const ::testing::TestParamInfo<double>& test) {
                           return test.param < 0.0 ? std::string("minus_200ms")
                                  : test.param > 0.0 ? std::string("plus_200ms")
                                                     : std::string("zero");
                         });

struct MisalignmentCase {
  const char* name;
  sim::AngleTriple misalignment_deg;
};

class MisalignmentRecovery : public ::testing::TestWithParam<MisalignmentCase> {};

TEST_P(MisalignmentRecovery, A02DegreeMisalignmentIsRecoveredWithin5Arcsec) {
  sim::Scenario s = five_hz_trial(62);
  s.gnss_errors.multipath_sigma_enu_m.setZero();
  s.antennas.sigma_m = 1e-4;
  s.antennas.survey_error = false;
  s.sensor.bias_deg = {0.0, 0.0, 0.0};
  s.sensor.noise_deg = {0.02, 0.01, 0.01};
  s.sensor.decimals = 4;
  s.sensor.misalignment_deg = GetParam().misalignment_deg;
  const trial::TrialRun run = diagnostics_testing::simulate_and_run(s, std::string("mis-") + GetParam().name);
  const calibration::MisalignmentEstimate& m = run.diagnostics.misalignment;
  ASSERT_TRUE(m.ok) << m.why;
  const sim::AngleTriple& truth = s.sensor.misalignment_deg;
  const double got[3] = {rad_to_arcsec(m.angles.heading_rad), rad_to_arcsec(m.angles.pitch_rad),
                         rad_to_arcsec(m.angles.roll_rad)};
  const double want[3] = {truth.heading * 3600.0, truth.pitch * 3600.0, truth.roll * 3600.0};
  const char* angle[3] = {"heading", "pitch", "roll"};
  for (int a = 0; a < 3; ++a) {
    SCOPED_TRACE(angle[a]);
    RecordProperty(std::string(angle[a]) + "_error_arcsec", std::to_string(got[a] - want[a]));
    EXPECT_NEAR(got[a], want[a], 5.0) << "sd " << rad_to_arcsec(m.sd_rad[a]) << "\"";
    EXPECT_LT(std::abs(got[a] - want[a]), 4.0 * rad_to_arcsec(m.sd_rad[a]) + 0.5);
  }
  // The summary's angles are the same numbers, in the contract's keys.
  const nlohmann::json j = [&] {
    nlohmann::json summary;
    report::add_diagnostics_json(run.diagnostics, summary);
    return summary;
  }();
  EXPECT_NEAR(j["misalignment_arcsec"]["heading"]["estimate"].get<double>(), got[0], 1e-9);
  EXPECT_NEAR(j["misalignment_arcsec"]["roll"]["sd"].get<double>(), rad_to_arcsec(m.sd_rad[2]), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Simulated, MisalignmentRecovery,
                         ::testing::Values(MisalignmentCase{"heading", {0.2, 0.0, 0.0}},
                                           MisalignmentCase{"pitch", {0.0, 0.2, 0.0}},
                                           MisalignmentCase{"roll", {0.0, 0.0, 0.2}}),
                         [](const ::testing::TestParamInfo<MisalignmentCase>& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace attcal
