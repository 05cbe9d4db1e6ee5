// SPDX-License-Identifier: MIT
// The field check on a simulated trial catches a misconfigured sensor (an 18 s GPST/UTC mistake,
// a 1 s shift, a swapped roll sign), and its correction, applied to the log by the corrector,
// makes the sensor agree with the GNSS attitude.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "attcal/core/angle.hpp"
#include "attcal/io/sensor_correct.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/trial/outputs.hpp"
#include "attcal/trial/trial_run.hpp"

namespace attcal {
namespace {

namespace fs = std::filesystem;

/// A ten-minute trial of the paper's geometry with a good sensor (biases 36", noise 72" per angle,
/// far inside the nominal 6' / 3' / 3'), white GNSS errors.
class FieldCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("attcal-field-check-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    sim::Scenario s;
    s.trial.seed = 77;
    s.gnss_errors.multipath_sigma_enu_m.setZero();
    s.sensor.bias_deg = {0.01, 0.01, 0.01};
    s.sensor.noise_deg = {0.02, 0.02, 0.02};
    sim::simulate(s, dir_.string());
    survey_ = io::read_survey((dir_ / "survey.toml").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  static bool passes(const calibration::Comparison& c) { return c.heading.pass && c.pitch.pass && c.roll.pass; }

  fs::path dir_;
  io::Survey survey_;
};

TEST_F(FieldCheck, AMisconfiguredSensorFailsWhereTheRightConfigurationPasses) {
  const trial::TrialRun right = trial::run_trial(survey_);
  ASSERT_TRUE(passes(right.comparison));
  const double right_roll_std = right.comparison.roll.difference.std;

  // The sensor's UTC stamps declared as GPST: 18 s of motion apart.
  io::Survey gpst = survey_;
  gpst.sensor->time_scale = TimeScale::gpst;
  // A 1 s latency that is not there: the sensor shifted a second against the GNSS epochs.
  io::Survey shifted = survey_;
  shifted.sensor->latency_s = 1.0;
  // Roll read with the wrong sign: the difference is twice the roll (about 2.8 deg RMS here).
  io::Survey flipped = survey_;
  flipped.sensor->flip_roll = true;

  for (const auto& [name, survey] : {std::pair{"18 s GPST/UTC", gpst}, std::pair{"1 s shift", shifted},
                                     std::pair{"swapped roll", flipped}}) {
    SCOPED_TRACE(name);
    const trial::TrialRun wrong = trial::run_trial(survey);
    EXPECT_FALSE(passes(wrong.comparison));
    // Roll moves by degrees within a second (2.5 deg at a 7.5 s period), so each mistake shows
    // as a roll difference std many times that of the right configuration (about 80").
    EXPECT_GT(wrong.comparison.roll.difference.std, 10.0 * right_roll_std);
  }
}

TEST_F(FieldCheck, TheCorrectedLogAgreesWithTheGnss) {
  const trial::TrialRun before = trial::run_trial(survey_);
  const calibration::Comparison& c = before.comparison;
  const io::AngleCorrection correction{c.heading.correction_rad, c.pitch.correction_rad, c.roll.correction_rad};
  io::CorrectionCounts counts;
  const std::string corrected = io::correct_sensor_log(
      io::read_text_file(survey_.sensor->file), trial::sensor_read_options(*survey_.sensor), correction, &counts);
  EXPECT_EQ(counts.lines, counts.corrected + counts.unchanged + counts.uncorrectable);
  EXPECT_EQ(counts.uncorrectable, 0U);
  const fs::path corrected_file = dir_ / "mru" / "corrected.nmea";
  trial::write_output_file(corrected_file.parent_path().string(), corrected_file.filename().string(), corrected);
  io::Survey after_survey = survey_;
  after_survey.sensor->file = corrected_file.string();
  const trial::TrialRun after = trial::run_trial(after_survey);
  for (const auto& [name, b, a] : {std::tuple{"heading", c.heading, after.comparison.heading},
                                   std::tuple{"pitch", c.pitch, after.comparison.pitch},
                                   std::tuple{"roll", c.roll, after.comparison.roll}}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(a.difference.n, b.difference.n);
    // The log's angles lie on a 0.01 deg grid, so the corrector adds the correction rounded to
    // that grid to every reading; interpolation is linear, so every difference moves by exactly
    // that much: the mean by it, the spread not at all, and what is left of the mean is within
    // half a grid step (18") of zero.
    const double q = deg_to_rad(0.01);
    const double applied = q * std::round(-b.difference.mean / q);
    EXPECT_NEAR(a.difference.mean, b.difference.mean + applied, 1e-9);
    EXPECT_LE(std::abs(a.difference.mean), q / 2.0 + 1e-9) << rad_to_arcsec(a.difference.mean) << "\"";
    EXPECT_NEAR(a.difference.std, b.difference.std, 1e-9);
  }
}

}  // namespace
}  // namespace attcal
