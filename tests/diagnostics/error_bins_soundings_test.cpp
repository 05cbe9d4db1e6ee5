// SPDX-License-Identifier: MIT
// Issue 6, items 4 and 5, on simulated trials.
//
// Error bins. The simulator's sensor has no speed-dependent error, so the test injects one: the
// sensor log is read as the trial would read it and every sample's heading gets
// k * (true speed over ground at its time), k = 0.05 deg/kn (of the order of a gyrocompass's
// uncorrected speed error, ~0.07 deg/kn on a northerly course at 26 deg N), before the
// comparison (trial::compare_sensor). The speed in the bins is the one attcal measures from
// antenna 1's positions.
//
// Scenario: the simulator's default route (legs at 8, 10, 6 and 11 kn with turns between), ten
// minutes at 5 Hz, no sensor bias (so that "no error" means zero), the default sensor noise
// (heading 0.46 deg, pitch 0.024 deg, roll 0.13 deg). GNSS errors white (multipath off) and an
// exact survey (sigma_m 0.1 mm): a multipath error correlated over 30 s, or a BF survey error,
// rotates the GNSS body frame by tens of arc seconds for minutes, the same in a whole bin, which
// no bin's own scatter can reveal (docs/diagnostics.md) and which would dwarf the pitch bins' se
// (85" / sqrt(500) ~ 4").
//
// Thresholds: a bin mean is compared with its expectation within 4 se (two-sided p = 6e-5 per
// check; about 100 checks in a trial: family-wise about 0.6 %), bins of at least 30 epochs.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "attcal/core/angle.hpp"
#include "attcal/sim/route.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "attcal/trial/outputs.hpp"
#include "simulated_run.hpp"

namespace attcal {
namespace {

constexpr double kPerKnotDeg = 0.05;
constexpr std::size_t kMinEpochs = 30;
constexpr double kSe = 4.0;

sim::Scenario quiet_trial() {
  sim::Scenario s;
  s.trial.seed = 64;
  s.trial.duration_s = 600.0;
  s.trial.gnss_rate_hz = 5.0;
  s.sensor.bias_deg = {};
  s.gnss_errors.multipath_sigma_enu_m.setZero();
  s.antennas.sigma_m = 1e-4;
  return s;
}

/// Runs the scenario end to end, with `edit` applied to the sensor log before the comparison.
trial::TrialRun run_with(const sim::Scenario& scenario, const std::string& name,
                         const std::function<void(io::SensorLog&)>& edit) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("attcal-bins-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  sim::simulate(scenario, dir.string());
  const io::Survey survey = io::read_survey((dir / "survey.toml").string());
  trial::AttitudeRun attitude = trial::run_attitude(survey);
  io::SensorReadOptions options = trial::sensor_read_options(*survey.sensor);
  if (!options.has_date && !attitude.epochs.empty()) options.date_reference = attitude.epochs.front().time;
  io::SensorLog log = io::read_sensor_log(survey.sensor->file, options);
  edit(log);
  trial::TrialRun run = trial::compare_sensor(std::move(attitude), std::move(log), *survey.sensor,
                                              trial::SurveyErrorModel{trial::solve_options(survey), survey.gnss.max_time_offset_s},
                                              survey.soundings);
  fs::remove_all(dir);
  return run;
}

void expect_bins_near(const calibration::BinnedVariable& v, const std::function<Eigen::Vector3d(const calibration::ErrorBin&)>& expected,
                      std::size_t& checked) {
  for (const calibration::ErrorBin& b : v.bins) {
    if (b.epochs < kMinEpochs) continue;
    const Eigen::Vector3d e = expected(b);
    const calibration::BinAngleStatistics* s[3] = {&b.heading, &b.pitch, &b.roll};
    for (int a = 0; a < 3; ++a) {
      ASSERT_TRUE(std::isfinite(s[a]->se_rad));
      EXPECT_LE(std::abs(s[a]->mean_rad - e[a]), kSe * s[a]->se_rad)
          << v.name << " bin at " << b.centre << " " << v.unit << ", angle " << a << ": mean "
          << rad_to_arcsec(s[a]->mean_rad) << "\" expected " << rad_to_arcsec(e[a]) << "\" se "
          << rad_to_arcsec(s[a]->se_rad) << "\"";
      ++checked;
    }
  }
}

TEST(ErrorBinsSimulated, ASpeedDependentHeadingErrorShowsInTheSpeedBins) {
  const sim::Scenario s = quiet_trial();
  const sim::Route route(s.route);
  const Time start = to_gpst(s.trial.start_utc);
  const trial::TrialRun run = run_with(s, "speed", [&](io::SensorLog& log) {
    for (attitude::AttitudeSample& x : log.samples) {
      const double t = seconds_between(to_gpst(x.time), start);
      x.heading_rad = wrap_two_pi(x.heading_rad + deg_to_rad(kPerKnotDeg) * route.speed_mps(t) / sim::kMetresPerSecondPerKnot);
    }
  });
  const calibration::BinnedVariable& speed = run.bins.speed;
  ASSERT_FALSE(run.bins.speed_source.empty());
  // Antenna 1's speed is missing only next to its own missing or float records (~1.5 % each).
  EXPECT_LT(speed.epochs_without_value, run.differences().size() / 20);
  // Every well-filled speed bin holds k * its mean speed (the measured speed) in heading, zero
  // in pitch and roll.
  std::size_t checked = 0;
  expect_bins_near(speed, [](const calibration::ErrorBin& b) {
    return Eigen::Vector3d(deg_to_rad(kPerKnotDeg * b.variable_mean), 0.0, 0.0);
  }, checked);
  EXPECT_GE(checked, 3u * 4u);  // at least the four legs' speeds

  // The trend, by weighted least squares of the bins' heading means on their speeds: k within
  // 4 of its standard errors, and more than 5 of them from zero (what "visible" means).
  double sw = 0, swx = 0, swy = 0, swxx = 0, swxy = 0;
  for (const calibration::ErrorBin& b : speed.bins) {
    if (b.epochs < kMinEpochs) continue;
    const double w = 1.0 / (b.heading.se_rad * b.heading.se_rad);
    const double x = b.variable_mean, y = b.heading.mean_rad;
    sw += w, swx += w * x, swy += w * y, swxx += w * x * x, swxy += w * x * y;
  }
  const double det = sw * swxx - swx * swx;
  const double slope = (sw * swxy - swx * swy) / det;
  const double slope_se = std::sqrt(sw / det);
  RecordProperty("slope_deg_per_kn", std::to_string(rad_to_deg(slope)));
  RecordProperty("slope_se_deg_per_kn", std::to_string(rad_to_deg(slope_se)));
  EXPECT_NEAR(slope, deg_to_rad(kPerKnotDeg), kSe * slope_se);
  EXPECT_GT(slope / slope_se, 5.0);
}

TEST(ErrorBinsSimulated, WithoutSuchErrorEveryBinAgreesWithZero) {
  const trial::TrialRun run = run_with(quiet_trial(), "none", [](io::SensorLog&) {});
  std::size_t checked = 0;
  const auto zero = [](const calibration::ErrorBin&) { return Eigen::Vector3d::Zero().eval(); };
  for (const calibration::BinnedVariable* v : {&run.bins.heading, &run.bins.turn_rate, &run.bins.speed, &run.bins.roll,
                                               &run.bins.pitch}) {
    expect_bins_near(*v, zero, checked);
  }
  RecordProperty("checks", std::to_string(checked));
  EXPECT_GE(checked, 30u);

  // The outputs carry both sections.
  const nlohmann::json j = trial::trial_summary(run);
  ASSERT_TRUE(j["diagnostics"].contains("bins"));
  EXPECT_EQ(j["diagnostics"]["bins"]["speed"].size(), run.bins.speed.bins.size());
  EXPECT_EQ(j["diagnostics"]["bins"]["unit"]["speed"], "kn");
  ASSERT_TRUE(j.contains("soundings"));
  EXPECT_EQ(j["soundings"]["depth_m"], 20.0);
  EXPECT_EQ(j["soundings"]["s44"].size(), 4u);

  // Soundings: the default 20 m at 60 deg; as installed the roll RMSE (no bias: about its
  // noise, 0.13 deg) gives a depth sigma of z tan(60) RMSE.
  const calibration::SoundingAssessment& a = run.soundings;
  EXPECT_NEAR(a.installed.depth_m, 20.0 * std::sqrt(3.0) * run.comparison.roll.difference.rmse, 1e-12);
  EXPECT_LE(a.corrected.depth_m, a.installed.depth_m * (1.0 + 1e-9) + 20.0 * std::sqrt(3.0) * run.diagnostics.uncertainty.roll.combined_rad);
}

}  // namespace
}  // namespace attcal

namespace attcal {
namespace {

std::string survey_text(const std::string& soundings) {
  return "[antennas]\n"
         "[[antennas.antenna]]\nname = \"A1\"\nxyz_m = [0, 0, 0]\npositions = \"a1.pos\"\n"
         "[[antennas.antenna]]\nname = \"A2\"\nxyz_m = [0, 10, 0]\npositions = \"a2.pos\"\n"
         "[[antennas.antenna]]\nname = \"A3\"\nxyz_m = [5, 5, 0]\npositions = \"a3.pos\"\n" +
         soundings;
}

TEST(SoundingsSection, DefaultsAndValidationWithFileAndLine) {
  const io::Survey d = io::parse_survey(survey_text(""), "s.toml");
  EXPECT_DOUBLE_EQ(d.soundings.depth_m, 20.0);
  EXPECT_DOUBLE_EQ(d.soundings.beam_angle_deg, 60.0);
  const io::Survey s = io::parse_survey(survey_text("[soundings]\ndepth_m = 45\nbeam_angle_deg = 70\n"), "s.toml");
  EXPECT_DOUBLE_EQ(s.soundings.depth_m, 45.0);
  EXPECT_DOUBLE_EQ(s.soundings.beam_angle_deg, 70.0);
  // [soundings] is line 14 of the text (after the 13 lines of the antennas), its key line 15.
  const auto message = [](const std::string& text) {
    try {
      io::parse_survey(survey_text(text), "s.toml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[soundings]\ndepth_m = 0\n").find("s.toml:15"), std::string::npos) << message("[soundings]\ndepth_m = 0\n");
  EXPECT_NE(message("[soundings]\nbeam_angle_deg = 86\n").find("s.toml:15"), std::string::npos);
  EXPECT_NE(message("[soundings]\nbeam = 60\n").find("unknown key 'beam'"), std::string::npos);
}

}  // namespace
}  // namespace attcal
