// SPDX-License-Identifier: MIT
// End to end over simulated trials (sim -> survey.toml -> run_trial): the GNSS attitude's error
// against the simulator's truth is consistent with its predicted covariance (NEES in its 99 %
// chi-square band), the injected sensor biases come back within three standard errors, and every
// epoch and line is used or rejected with the reason the truth predicts.
//
// The scenarios keep the GNSS errors white between epochs (no multipath process; the common-mode
// error cancels in the baselines), so the NEES sum over N epochs is chi-square with 3N degrees of
// freedom and the standard error of a mean difference is std / sqrt(n). The survey carries a
// drawn error of 0.1 mm (sigma_m), negligible beside the 2-4 mm GNSS noise and declared as such.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/core/chi_square.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/trial/solve_epoch.hpp"
#include "attcal/trial/trial_run.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal {
namespace {

namespace fs = std::filesystem;

/// One row of truth.csv (degrees; q per antenna: 0 missing, 1 fix, 2 float).
struct TruthRow {
  double heading_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0, height_m = 0.0;
  std::vector<int> q;
};

/// truth.csv keyed by its GPST epoch in whole milliseconds.
std::map<std::int64_t, TruthRow> read_truth(const fs::path& file) {
  std::map<std::int64_t, TruthRow> rows;
  for (const std::vector<std::string>& f : sim::testing::read_csv_rows(file.string())) {
    Time t;
    if (f.size() < 10 || !parse_iso(f[0], TimeScale::gpst, t)) throw std::runtime_error("truth.csv: " + f.front());
    TruthRow r;
    r.heading_deg = std::stod(f[1]);
    r.pitch_deg = std::stod(f[2]);
    r.roll_deg = std::stod(f[3]);
    r.lat_deg = std::stod(f[6]);
    r.lon_deg = std::stod(f[7]);
    r.height_m = std::stod(f[8]);
    for (std::size_t i = 9; i < f.size(); ++i) r.q.push_back(std::stoi(f[i]));
    rows.emplace(t.ns() / 1'000'000, r);
  }
  return rows;
}

std::int64_t ms_key(const Time& t) { return (t.ns() + 500'000) / 1'000'000; }

/// The reason run_attitude must give an epoch, from the truth's solution qualities alone, or
/// kStatusOk where it has enough antennas.
std::string_view predicted_status(const TruthRow& r, io::PositionQuality min_quality) {
  const int worst = static_cast<int>(min_quality);
  auto usable = [&](int q) { return q != 0 && q <= worst; };
  if (r.q[0] == 0) return trial::kAntenna1Missing;
  if (!usable(r.q[0])) return trial::kAntenna1BelowQuality;
  int n = 0;
  for (const int q : r.q) n += usable(q) ? 1 : 0;
  return n < 3 ? trial::kTooFewAntennas : trial::kStatusOk;
}

struct Case {
  std::string name;
  std::function<void(sim::Scenario&)> shape;
  io::PositionQuality min_quality = io::PositionQuality::fixed;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
};

/// What every case shares: white GNSS errors, a 0.1 mm survey, a clean sensor with bias and noise.
sim::Scenario base_scenario() {
  sim::Scenario s;
  s.trial.seed = 4242;
  s.trial.duration_s = 600.0;
  s.gnss_errors.multipath_sigma_enu_m.setZero();
  s.antennas.sigma_m = 1e-4;
  s.antennas.survey_error = true;
  s.sensor.bias_deg = {0.2969, 0.1235, 0.0142};
  s.sensor.noise_deg = {0.05, 0.02, 0.03};
  return s;
}

class SimulatedTrial : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("attcal-e2e-" + GetParam().name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    scenario_ = base_scenario();
    GetParam().shape(scenario_);
    std::string why;
    ASSERT_TRUE(scenario_.IsValid(&why)) << why;
    summary_ = sim::simulate(scenario_, dir_.string());
    survey_ = io::read_survey((dir_ / "survey.toml").string());
    survey_.gnss.min_quality = GetParam().min_quality;
    run_ = trial::run_trial(survey_);
    truth_ = read_truth(dir_ / "truth.csv");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  sim::Scenario scenario_;
  sim::SimulationSummary summary_;
  io::Survey survey_;
  trial::TrialRun run_;
  std::map<std::int64_t, TruthRow> truth_;
};

TEST_P(SimulatedTrial, EveryEpochHasThePredictedOutcome) {
  ASSERT_EQ(truth_.size(), summary_.gnss_epochs);
  std::map<std::string, std::size_t, std::less<>> predicted;
  std::size_t without_any_antenna = 0;
  for (const auto& [key, row] : truth_) {
    bool any = false;
    for (const int q : row.q) any = any || q != 0;
    if (!any) ++without_any_antenna;
    else ++predicted[std::string(predicted_status(row, GetParam().min_quality))];
  }
  // Epochs no antenna has are not epochs of the run (design.md: an epoch is a time some file has).
  ASSERT_EQ(run_.attitude.epochs.size() + without_any_antenna, truth_.size());
  for (const auto& e : run_.attitude.epochs) {
    const auto it = truth_.find(ms_key(e.time));
    ASSERT_NE(it, truth_.end()) << format_iso(e.time);
    const std::string_view want = predicted_status(it->second, GetParam().min_quality);
    if (want == trial::kStatusOk) {
      // Enough antennas: solved, unless the adjustment itself refused (counted under its reason).
      EXPECT_TRUE(e.solved || e.status == trial::kAntenna1Outlier || e.status == trial::kNotConverged)
          << format_iso(e.time) << ": " << e.status;
    } else {
      EXPECT_EQ(e.status, want) << format_iso(e.time);
    }
  }
  for (const std::string_view reason : {trial::kAntenna1Missing, trial::kAntenna1BelowQuality, trial::kTooFewAntennas}) {
    EXPECT_EQ(run_.attitude.rejected_epochs.count(std::string(reason)), predicted[std::string(reason)]) << reason;
  }
  const auto& epochs = run_.epochs;
  EXPECT_EQ(epochs.gnss, run_.attitude.epochs.size());
  ASSERT_TRUE(epochs.compared.has_value());
  EXPECT_EQ(epochs.gnss, *epochs.compared + epochs.rejected.total());
  // The sensor covers the trial but for its dropouts, so nearly every solved epoch is compared.
  EXPECT_GE(*epochs.compared + 2 * scenario_.sensor.dropout_count + 2, epochs.solved);
}

TEST_P(SimulatedTrial, EverySensorLineIsUsedOrRejected) {
  const auto& lines = run_.sensor_lines;
  // The CSV's header line is counted as used (sensor_log.hpp).
  const std::size_t header = scenario_.sensor.format == sim::SensorFormat::csv ? 1 : 0;
  EXPECT_EQ(lines.lines, summary_.sensor.written + header);
  EXPECT_EQ(lines.lines, lines.used + lines.rejected.total());
  // Each corrupted line, and nothing else, is rejected.
  EXPECT_EQ(lines.rejected.total(), summary_.sensor.corrupted());
  for (std::size_t i = 0; i < summary_.antennas.size(); ++i) {
    EXPECT_EQ(run_.attitude.positions[i].data_lines, summary_.antennas[i].written) << summary_.antennas[i].name;
    EXPECT_EQ(run_.attitude.positions[i].rejected.total(), 0U) << summary_.antennas[i].name;
  }
}

TEST_P(SimulatedTrial, AttitudeErrorIsConsistentWithItsCovariance) {
  double nees = 0.0;
  std::size_t n = 0;
  for (const auto& e : run_.attitude.epochs) {
    if (!e.solved) continue;
    const TruthRow& t = truth_.at(ms_key(e.time));
    const Eigen::Vector3d err(wrap_pi(e.attitude.heading_rad - deg_to_rad(t.heading_deg)),
                              e.attitude.pitch_rad - deg_to_rad(t.pitch_deg),
                              e.attitude.roll_rad - deg_to_rad(t.roll_deg));
    nees += err.dot(e.covariance_rad2.ldlt().solve(err));
    ++n;
  }
  ASSERT_GT(n, 100U);
  const double dof = 3.0 * static_cast<double>(n);
  RecordProperty("mean_nees", std::to_string(nees / static_cast<double>(n)));
  EXPECT_GT(nees, chi_square_quantile(0.005, dof)) << "mean NEES " << nees / static_cast<double>(n);
  EXPECT_LT(nees, chi_square_quantile(0.995, dof)) << "mean NEES " << nees / static_cast<double>(n);
}

TEST_P(SimulatedTrial, InjectedBiasesAreRecoveredWithinThreeStandardErrors) {
  const auto& c = run_.comparison;
  const sim::AngleTriple& bias = scenario_.sensor.bias_deg;
  const bool has_heading = scenario_.sensor.format != sim::SensorFormat::tss1;  // TSS1 carries no heading
  struct Angle {
    const char* name;
    const calibration::AngleComparison& row;
    double bias_deg;
    bool carried;
  };
  for (const Angle& a : {Angle{"heading", c.heading, bias.heading, has_heading}, Angle{"pitch", c.pitch, bias.pitch, true},
                         Angle{"roll", c.roll, bias.roll, true}}) {
    SCOPED_TRACE(a.name);
    if (!a.carried) {
      EXPECT_EQ(a.row.difference.n, 0U);
      continue;
    }
    ASSERT_GT(a.row.difference.n, 100U);
    const double se = a.row.difference.std / std::sqrt(static_cast<double>(a.row.difference.n));
    RecordProperty(std::string(a.name) + "_bias_error_in_se",
                   std::to_string((a.row.difference.mean - deg_to_rad(a.bias_deg)) / se));
    EXPECT_NEAR(a.row.difference.mean, deg_to_rad(a.bias_deg), 3.0 * se)
        << rad_to_arcsec(a.row.difference.mean) << "\" against " << a.bias_deg * 3600.0 << "\", SE "
        << rad_to_arcsec(se) << "\"";
    // The correction is what makes the corrected sensor agree: minus the mean difference.
    EXPECT_EQ(a.row.correction_rad, -a.row.difference.mean);
  }
}

/// Track length from the truth's positions of antenna 1, metres.
double track_length_m(const std::map<std::int64_t, TruthRow>& truth) {
  double length = 0.0;
  Eigen::Vector3d previous;
  bool first = true;
  for (const auto& [key, r] : truth) {
    const Eigen::Vector3d x =
        geodesy::ecef_from_geodetic({deg_to_rad(r.lat_deg), deg_to_rad(r.lon_deg), r.height_m});
    if (!first) length += (x - previous).norm();
    previous = x;
    first = false;
  }
  return length;
}

int north_crossings(const std::map<std::int64_t, TruthRow>& truth) {
  int crossings = 0;
  double previous = std::nan("");
  for (const auto& [key, r] : truth) {
    if (std::isfinite(previous) && std::abs(r.heading_deg - previous) > 180.0) ++crossings;
    previous = r.heading_deg;
  }
  return crossings;
}

TEST_P(SimulatedTrial, TheScenarioIsWhatItsNameSays) {
  if (GetParam().name == "long_track") {
    EXPECT_GT(track_length_m(truth_), 10'000.0);
  }
  if (GetParam().name == "heading_across_north") {
    EXPECT_GE(north_crossings(truth_), 10);
  }
  if (GetParam().name == "three_antennas") {
    EXPECT_EQ(survey_.antennas.size(), 3U);
  }
  if (GetParam().name.starts_with("float")) {
    std::size_t one_float = 0;
    for (const auto& [key, r] : truth_) one_float += std::count(r.q.begin(), r.q.end(), 2) == 1 ? 1 : 0;
    EXPECT_GT(one_float, 50U);
  }
}

const Case kCases[] = {
    {"paper_geometry", [](sim::Scenario&) {}},
    {"three_antennas",
     [](sim::Scenario& s) {
       s.antennas.antennas.resize(3);
       s.sensor.format = sim::SensorFormat::tss1;
       s.sensor.roll_definition = sim::RollDefinition::tss;
     }},
    {"float_excluded",
     [](sim::Scenario& s) {
       s.gnss_errors.float_fraction = 0.15;
       s.sensor.format = sim::SensorFormat::csv;
     }},
    {"float_used",
     [](sim::Scenario& s) {
       s.gnss_errors.float_fraction = 0.15;
       s.sensor.format = sim::SensorFormat::csv;
     },
     io::PositionQuality::floating},
    {"heading_across_north",
     [](sim::Scenario& s) {
       s.route.legs = {{355.0, 6.0, 120.0, 0.0}, {5.0, 6.0, 120.0, 0.0}, {352.0, 6.0, 120.0, 0.0},
                       {8.0, 6.0, 120.0, 0.0}, {358.0, 6.0, 120.0, 0.0}};
       s.motion.yaw = {{3.0, 9.0, 0.0}, {1.0, 13.0, 70.0}};
       s.sensor.format = sim::SensorFormat::pashr;
     }},
    {"long_track",
     [](sim::Scenario& s) {
       s.trial.duration_s = 1800.0;
       s.route.legs = {{75.0, 12.0, 900.0, 0.0}, {80.0, 12.0, 900.0, 0.0}};
       s.sensor.time_scale = TimeScale::gpst;
       s.sensor.format = sim::SensorFormat::csv;
     }},
};

INSTANTIATE_TEST_SUITE_P(EndToEnd, SimulatedTrial, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& test) { return test.param.name; });

}  // namespace
}  // namespace attcal
