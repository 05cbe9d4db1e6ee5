// SPDX-License-Identifier: MIT
#include "attcal/calibration/comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "attcal/calibration/dms.hpp"
#include "attcal/calibration/statistics.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"

namespace attcal::calibration {
namespace {

using attitude::AttitudeSample;
using attitude::MarineAttitude;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double dms(const char* text) {
  double rad = kNaN;
  EXPECT_TRUE(parse_dms(text, rad)) << text;
  return rad;
}

const NominalAccuracy kPapersSensor{arcsec_to_rad(360.0), arcsec_to_rad(180.0), arcsec_to_rad(180.0)};

// ---------------------------------------------------------------------------------------------
// The paper's Table 3 under attcal's statistics

// A data set with a given population mean and standard deviation: m - s and m + s, once each.
AngleStatistics statistics_with(double mean_rad, double std_rad) {
  RunningStatistics s;
  s.add(mean_rad - std_rad);
  s.add(mean_rad + std_rad);
  return angle_statistics(s);
}

struct Table3Column {
  const char* angle;
  const char* mean;
  const char* std;
  const char* rmse;
  double rmse_excess_arcsec;  ///< sqrt(mean^2 + std^2) - printed RMSE, computed by hand
};

// Table 3 (method.md): mean, std and RMSE of sensor - GNSS. Under the population standard
// deviation, rmse^2 = mean^2 + std^2 reproduces the printed RMSE to 0.19" (pitch) and 0.05"
// (roll). The heading column misses by 1.15", more than the 0.01" the printed rounding allows
// and a little over the 1" that method.md item 4 states; it is still 0.06% of the RMSE, whereas
// the conclusion's heading RMSE 7'36.24" is 25' off (the misprint of item 4).
TEST(Table3, RmseFollowsFromMeanAndStdUnderThePopulationIdentity) {
  const Table3Column columns[] = {{"pitch", "7'24.60\"", "1'25.32\"", "7'32.52\"", 0.19},
                                  {"roll", "51.12\"", "7'40.44\"", "7'43.32\"", -0.05},
                                  {"heading", "17'48.84\"", "27'19.80\"", "32'36.24\"", 1.15}};
  for (const Table3Column& c : columns) {
    const AngleStatistics s = statistics_with(dms(c.mean), dms(c.std));
    EXPECT_NEAR(s.mean, dms(c.mean), 1e-15) << c.angle;
    EXPECT_NEAR(s.std, dms(c.std), 1e-15) << c.angle;
    const double excess_arcsec = rad_to_arcsec(s.rmse - dms(c.rmse));
    EXPECT_NEAR(excess_arcsec, c.rmse_excess_arcsec, 0.01) << c.angle;
    EXPECT_LT(std::abs(excess_arcsec), 1.2) << c.angle << ": " << format_dms(s.rmse) << " against " << c.rmse;
  }
  EXPECT_LT(std::abs(rad_to_arcsec(statistics_with(dms("7'24.60\""), dms("1'25.32\"")).rmse - dms("7'32.52\""))), 1.0);
  EXPECT_LT(std::abs(rad_to_arcsec(statistics_with(dms("51.12\""), dms("7'40.44\"")).rmse - dms("7'43.32\""))), 1.0);
  EXPECT_GT(std::abs(rad_to_arcsec(statistics_with(dms("17'48.84\""), dms("27'19.80\"")).rmse - dms("7'36.24\""))),
            20.0 * 60.0);
}

TEST(Table3, ThePapersNumbersFormatBack) {
  EXPECT_EQ(format_dms(dms("7'24.60\"")), "7' 24.60\"");
  EXPECT_EQ(format_dms(dms("51.12\"")), "51.12\"");
  EXPECT_EQ(format_dms(dms("27'19.80\"")), "27' 19.80\"");
  EXPECT_EQ(format_dms(statistics_with(dms("51.12\""), dms("7'40.44\"")).rmse), "7' 43.27\"");
}

// ---------------------------------------------------------------------------------------------
// A synthetic trial with known truth

constexpr std::int64_t kNs = Time::kNsPerSecond;
const Time kStart = Time::from_calendar({2024, 6, 1, 0, 0, 0.0}, TimeScale::gpst);

// Truth (marine, radians) at t seconds: heading swinging +-2 deg around north, pitch and roll.
MarineAttitude truth(double t) {
  return {wrap_two_pi(deg_to_rad(2.0) * std::sin(2.0 * kPi * t / 50.0)), deg_to_rad(3.0) * std::sin(2.0 * kPi * t / 7.0),
          deg_to_rad(8.0) * std::sin(2.0 * kPi * t / 9.0)};
}

struct SyntheticTrial {
  static constexpr double kSeconds = 1000.0;
  static constexpr double kGnssHz = 10.0;
  // Sensor bias and white noise (1 sigma) per angle, arc seconds.
  static constexpr double kBiasHeading = 360.0, kBiasPitch = -180.0, kBiasRoll = 90.0;
  static constexpr double kNoiseHeading = 60.0, kNoisePitch = 30.0, kNoiseRoll = 30.0;

  std::vector<AttitudeSample> sensor;
  std::vector<Time> epochs;
  std::vector<MarineAttitude> gnss;
  std::vector<AttitudeSigma> sigma;
  std::size_t epochs_beyond_sensor = 0;

  SyntheticTrial() {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> unit(0.0, 1.0);
    const auto noise = [&](double sd_arcsec) { return arcsec_to_rad(sd_arcsec * unit(rng)); };
    std::size_t line = 1;
    for (std::int64_t ns = 0; static_cast<double>(ns) * 1e-9 <= kSeconds; ns += kNs / 33) {
      const double t = static_cast<double>(ns) * 1e-9;
      const MarineAttitude a = truth(t);
      sensor.push_back({Time(kStart.ns() + ns, TimeScale::gpst),
                        wrap_two_pi(a.heading_rad + arcsec_to_rad(kBiasHeading) + noise(kNoiseHeading)),
                        a.pitch_rad + arcsec_to_rad(kBiasPitch) + noise(kNoisePitch),
                        a.roll_rad + arcsec_to_rad(kBiasRoll) + noise(kNoiseRoll), line++});
    }
    // GNSS at 10 Hz, with per-epoch standard deviations like Table 2's and noise drawn from them;
    // its last 5 s lie beyond the sensor's log.
    std::uniform_real_distribution<double> sd_arcsec(12.0, 22.0);
    const auto step = static_cast<std::int64_t>(kNs / kGnssHz);
    for (std::int64_t ns = step / 2; static_cast<double>(ns) * 1e-9 < kSeconds + 5.0; ns += step) {
      const double t = static_cast<double>(ns) * 1e-9;
      const MarineAttitude a = truth(t);
      const AttitudeSigma s{arcsec_to_rad(sd_arcsec(rng)), arcsec_to_rad(1.6 * sd_arcsec(rng)),
                            arcsec_to_rad(1.6 * sd_arcsec(rng))};
      epochs.push_back(Time(kStart.ns() + ns, TimeScale::gpst));
      gnss.push_back({wrap_two_pi(a.heading_rad + s.heading_rad * unit(rng)), a.pitch_rad + s.pitch_rad * unit(rng),
                      a.roll_rad + s.roll_rad * unit(rng)});
      sigma.push_back(s);
      if (t > kSeconds) ++epochs_beyond_sensor;
    }
  }

  // The comparison, and the compared epochs as a trial keeps them.
  struct Compared {
    ComparisonAccumulator acc;
    std::vector<ComparedEpoch> epochs;
  };
  Compared compare(const std::vector<AttitudeSample>& samples, const NominalAccuracy& nominal) const {
    const Alignment a = align(epochs, samples, {});
    Compared out{ComparisonAccumulator(nominal), {}};
    for (std::size_t i = 0; i < epochs.size(); ++i) {
      out.acc.add(gnss[i], sigma[i], a.at_epoch[i]);
      if (a.at_epoch[i]) out.epochs.push_back({i, *a.at_epoch[i]});
    }
    return out;
  }
  Differences differences(const Compared& c) const { return {epochs, gnss, c.epochs}; }
};

class Synthetic : public ::testing::Test {
 protected:
  static const SyntheticTrial& trial() {
    static const SyntheticTrial t;
    return t;
  }
};

TEST_F(Synthetic, TheBiasIsRecoveredWithinThreeStandardErrors) {
  const SyntheticTrial::Compared compared_epochs = trial().compare(trial().sensor, kPapersSensor);
  const Comparison c = compared_epochs.acc.result();
  const std::size_t compared = trial().epochs.size() - trial().epochs_beyond_sensor;
  const struct {
    const char* angle;
    const AngleComparison& result;
    double bias_arcsec;
  } rows[] = {{"heading", c.heading, SyntheticTrial::kBiasHeading},
              {"pitch", c.pitch, SyntheticTrial::kBiasPitch},
              {"roll", c.roll, SyntheticTrial::kBiasRoll}};
  for (const auto& r : rows) {
    const AngleStatistics& d = r.result.difference;
    EXPECT_EQ(d.n, compared) << r.angle;
    const double standard_error = d.std / std::sqrt(static_cast<double>(d.n));
    EXPECT_LT(std::abs(d.mean - arcsec_to_rad(r.bias_arcsec)), 3.0 * standard_error)
        << r.angle << ": mean " << format_dms(d.mean) << ", standard error " << format_dms(standard_error, 3);
    EXPECT_LE(d.min, d.mean);
    EXPECT_GE(d.max, d.mean);
    EXPECT_EQ(r.result.correction_rad, -d.mean) << r.angle;
  }
  // The heading crosses north all the time, and the differences are wrapped before the mean:
  // unwrapped, some would be near +-360 deg.
  std::size_t across_north = 0;
  for (const EpochDifference& e : trial().differences(compared_epochs)) {
    if (std::abs(e.sensor.heading_rad - e.gnss.heading_rad) > kPi) ++across_north;
    EXPECT_LT(std::abs(e.heading_rad), deg_to_rad(1.0));
  }
  EXPECT_GT(across_north, 100U);
}

TEST_F(Synthetic, RmseSquaredIsMeanSquaredPlusPopulationVariance) {
  const SyntheticTrial::Compared compared = trial().compare(trial().sensor, kPapersSensor);
  const Comparison c = compared.acc.result();
  for (const AngleComparison* a : {&c.heading, &c.pitch, &c.roll}) {
    const AngleStatistics& d = a->difference;
    const double rhs = d.mean * d.mean + d.std * d.std;
    EXPECT_NEAR(d.rmse * d.rmse, rhs, 1e-14 * rhs);
  }
  // And the RMSE is the root mean square of the per-epoch differences kept for the CSV.
  long double sum_sq_heading = 0.0L, sum_sq_roll = 0.0L;
  const Differences differences = trial().differences(compared);
  for (const EpochDifference& e : differences) {
    sum_sq_heading += static_cast<long double>(e.heading_rad) * e.heading_rad;
    sum_sq_roll += static_cast<long double>(e.roll_rad) * e.roll_rad;
  }
  const auto n = static_cast<long double>(differences.size());
  EXPECT_NEAR(c.heading.difference.rmse, static_cast<double>(std::sqrt(sum_sq_heading / n)), 1e-12 * c.heading.difference.rmse);
  EXPECT_NEAR(c.roll.difference.rmse, static_cast<double>(std::sqrt(sum_sq_roll / n)), 1e-12 * c.roll.difference.rmse);
}

TEST_F(Synthetic, TheCorrectionMakesTheCorrectedSensorAgree) {
  const Comparison before = trial().compare(trial().sensor, kPapersSensor).acc.result();
  std::vector<AttitudeSample> corrected = trial().sensor;
  for (AttitudeSample& s : corrected) {
    s.heading_rad = wrap_two_pi(s.heading_rad + before.heading.correction_rad);
    s.pitch_rad += before.pitch.correction_rad;
    s.roll_rad += before.roll.correction_rad;
  }
  const Comparison after = trial().compare(corrected, kPapersSensor).acc.result();
  for (const auto& [b, a] : {std::pair{&before.heading, &after.heading}, std::pair{&before.pitch, &after.pitch},
                             std::pair{&before.roll, &after.roll}}) {
    EXPECT_LT(std::abs(rad_to_arcsec(a->difference.mean)), 1e-6);
    EXPECT_NEAR(a->difference.std, b->difference.std, 1e-9 * b->difference.std);
    EXPECT_NEAR(a->difference.rmse, b->difference.std, 1e-9 * b->difference.std) << "what remains is the std";
  }
}

TEST_F(Synthetic, PassIsRmseWithinTheNominalAccuracy) {
  // RMSEs here: heading 6' 04", pitch 3' 04", roll 1' 37" (seed 42).
  const Comparison c = trial().compare(trial().sensor, {arcsec_to_rad(420.0), arcsec_to_rad(180.0), arcsec_to_rad(120.0)})
                           .acc.result();
  EXPECT_TRUE(c.heading.pass);
  EXPECT_FALSE(c.pitch.pass);
  EXPECT_TRUE(c.roll.pass);
  EXPECT_EQ(c.pitch.nominal_rad, arcsec_to_rad(180.0));
  EXPECT_GT(c.pitch.difference.rmse, c.pitch.nominal_rad);
}

TEST_F(Synthetic, GnssPrecisionCoversEveryEpochFed) {
  const Comparison c = trial().compare(trial().sensor, kPapersSensor).acc.result();
  EXPECT_EQ(c.gnss_sigma_heading.n, trial().epochs.size());
  EXPECT_GT(c.gnss_sigma_heading.n, c.heading.difference.n);
  RunningStatistics reference;
  for (const AttitudeSigma& s : trial().sigma) reference.add(s.pitch_rad);
  EXPECT_DOUBLE_EQ(c.gnss_sigma_pitch.mean, reference.mean());
  EXPECT_DOUBLE_EQ(c.gnss_sigma_pitch.std, reference.standard_deviation());
  EXPECT_NEAR(rad_to_arcsec(c.gnss_sigma_heading.mean), 17.0, 0.2);
  EXPECT_GE(rad_to_arcsec(c.gnss_sigma_heading.min), 12.0);
  EXPECT_LE(rad_to_arcsec(c.gnss_sigma_heading.max), 22.0);
  // Uniform over [12", 22"]: std 10" / sqrt(12).
  EXPECT_NEAR(rad_to_arcsec(c.gnss_sigma_heading.std), 10.0 / std::sqrt(12.0), 0.05);
}

// ---------------------------------------------------------------------------------------------
// Edge cases

AlignedSample sensor_at(double heading_deg, double pitch_deg, double roll_deg) {
  return {deg_to_rad(heading_deg), deg_to_rad(pitch_deg), deg_to_rad(roll_deg)};
}

MarineAttitude gnss_at(double heading_deg, double pitch_deg, double roll_deg) {
  return {deg_to_rad(heading_deg), deg_to_rad(pitch_deg), deg_to_rad(roll_deg)};
}

TEST(Comparison, HeadingDifferencesAreWrappedBeforeAnyStatistic) {
  ComparisonAccumulator acc(kPapersSensor);
  acc.add(gnss_at(0.01, 0, 0), {}, sensor_at(359.99, 0, 0));
  acc.add(gnss_at(359.99, 0, 0), {}, sensor_at(0.01, 0, 0));
  acc.add(gnss_at(359.98, 0, 0), {}, sensor_at(0.0, 0, 0));
  const Comparison c = acc.result();
  EXPECT_NEAR(rad_to_deg(epoch_difference(kStart, gnss_at(0.01, 0, 0), sensor_at(359.99, 0, 0)).heading_rad), -0.02, 1e-9);
  EXPECT_NEAR(rad_to_deg(epoch_difference(kStart, gnss_at(359.99, 0, 0), sensor_at(0.01, 0, 0)).heading_rad), 0.02, 1e-9);
  EXPECT_NEAR(rad_to_deg(c.heading.difference.mean), 0.02 / 3.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(c.heading.difference.min), -0.02, 1e-9);
  EXPECT_NEAR(rad_to_deg(c.heading.difference.max), 0.02, 1e-9);
}

TEST(Comparison, HalfATurnIsPlusOneEighty) {
  ComparisonAccumulator acc(kPapersSensor);
  acc.add(gnss_at(90.0, 0, 0), {}, sensor_at(270.0, 0, 0));
  acc.add(gnss_at(270.0, 0, 0), {}, sensor_at(90.0, 0, 0));
  EXPECT_NEAR(rad_to_deg(acc.result().heading.difference.mean), 180.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(epoch_difference(kStart, gnss_at(90.0, 0, 0), sensor_at(270.0, 0, 0)).heading_rad), 180.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(epoch_difference(kStart, gnss_at(270.0, 0, 0), sensor_at(90.0, 0, 0)).heading_rad), 180.0, 1e-9);
}

TEST(Comparison, AHeadingOnlySensorComparesHeadingOnly) {
  ComparisonAccumulator acc(kPapersSensor);
  const AlignedSample heading_only{deg_to_rad(10.001), kNaN, kNaN};
  acc.add(gnss_at(10.0, 1.0, 2.0), {arcsec_to_rad(17.0), kNaN, arcsec_to_rad(28.0)}, heading_only);
  const Comparison c = acc.result();
  EXPECT_EQ(c.heading.difference.n, 1U);
  EXPECT_TRUE(c.heading.pass);
  for (const AngleComparison* a : {&c.pitch, &c.roll}) {
    EXPECT_EQ(a->difference.n, 0U);
    EXPECT_TRUE(std::isnan(a->difference.mean));
    EXPECT_TRUE(std::isnan(a->difference.rmse));
    EXPECT_TRUE(std::isnan(a->correction_rad));
    EXPECT_FALSE(a->pass) << "no evidence is no pass";
  }
  EXPECT_TRUE(std::isnan(epoch_difference(kStart, gnss_at(10.0, 1.0, 2.0), heading_only).pitch_rad));
  EXPECT_EQ(c.gnss_sigma_heading.n, 1U);
  EXPECT_EQ(c.gnss_sigma_pitch.n, 0U) << "an absent sigma is not a zero one";
  EXPECT_EQ(c.gnss_sigma_roll.n, 1U);
}

TEST(Comparison, EpochsWithoutTheSensorCountForTable2Only) {
  ComparisonAccumulator acc(kPapersSensor);
  acc.add(gnss_at(10.0, 1.0, 2.0), {arcsec_to_rad(17.0), arcsec_to_rad(28.0), arcsec_to_rad(28.0)}, std::nullopt);
  const Comparison c = acc.result();
  EXPECT_EQ(c.heading.difference.n, 0U);
  EXPECT_FALSE(c.heading.pass);
  EXPECT_EQ(c.gnss_sigma_roll.n, 1U);
  EXPECT_NEAR(rad_to_arcsec(c.gnss_sigma_roll.mean), 28.0, 1e-9);
  EXPECT_EQ(c.gnss_sigma_roll.std, 0.0);
}

TEST(Comparison, ASolvedEpochGivesItsCovariancesStandardDeviations) {
  attitude::EpochAttitude epoch;
  epoch.time = kStart;
  epoch.solved = true;
  epoch.attitude = gnss_at(200.0, -1.0, 3.0);
  epoch.covariance_rad2 = Eigen::Vector3d(arcsec_to_rad(17.0), arcsec_to_rad(28.0), arcsec_to_rad(30.0))
                              .array()
                              .square()
                              .matrix()
                              .asDiagonal();
  ComparisonAccumulator acc(kPapersSensor);
  acc.add(epoch, sensor_at(200.01, -1.0, 3.0));
  const Comparison c = acc.result();
  EXPECT_NEAR(rad_to_arcsec(c.gnss_sigma_heading.mean), 17.0, 1e-9);
  EXPECT_NEAR(rad_to_arcsec(c.gnss_sigma_pitch.mean), 28.0, 1e-9);
  EXPECT_NEAR(rad_to_arcsec(c.gnss_sigma_roll.mean), 30.0, 1e-9);
  EXPECT_NEAR(rad_to_arcsec(c.heading.difference.mean), 36.0, 1e-6);
}

TEST(Comparison, NothingFedGivesNaNAndNoPass) {
  const Comparison c = ComparisonAccumulator(kPapersSensor).result();
  EXPECT_EQ(c.roll.difference.n, 0U);
  EXPECT_TRUE(std::isnan(c.roll.difference.std));
  EXPECT_FALSE(c.roll.pass);
  EXPECT_TRUE(std::isnan(c.gnss_sigma_heading.max));
}

TEST(Comparison, NominalAccuraciesMustBePositive) {
  EXPECT_THROW(ComparisonAccumulator({0.0, 1e-3, 1e-3}), InputError);
  EXPECT_THROW(ComparisonAccumulator({1e-3, kNaN, 1e-3}), InputError);
  EXPECT_THROW(ComparisonAccumulator({1e-3, 1e-3, -1e-3}), InputError);
}

}  // namespace
}  // namespace attcal::calibration
