// SPDX-License-Identifier: MIT
// End to end from raw GNSS: the shipped four-antenna scenario (data/scenarios/rinex.toml: the
// paper's antennas, RINEX observations from the real broadcast ephemerides of the mosaic-X5
// set, code and phase noise, multipath, receiver clocks, cycle slips) simulated, then the survey
// run as `attcal run` runs it: carrier-phase baselines, attitude with their joint covariance,
// the sensor comparison. Against the simulator's truth:
//   - every epoch record of every observation file is used or counted (counted independently
//     here, from the files' "> " epoch lines);
//   - the GNSS attitude's errors are those its covariance predicts: the mean NEES of the solved
//     epochs is in the chi-square band of the effective number of independent epochs. The
//     multipath is a Gauss-Markov process of 60 s (the scenario), so N epochs 1 s apart carry
//     about N / (2 tau) independent errors (the variance of a mean of a first-order process);
//   - the sensor's injected biases come back within 3 combined standard uncertainties of the
//     correction (the tool's own, with its effective sample size).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "attcal/core/angle.hpp"
#include "attcal/core/chi_square.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/trial/trial_run.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal {
namespace {

namespace fs = std::filesystem;

struct Truth {
  double heading_deg, pitch_deg, roll_deg;
};

class RawGnssTrial : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("attcal-e2e-rinex-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    scenario_ = new sim::Scenario(sim::read_scenario(std::string(ATTCAL_SOURCE_DIR) + "/data/scenarios/rinex.toml"));
    sim::simulate(*scenario_, dir_->string());
    survey_ = new io::Survey(io::read_survey((*dir_ / "survey.toml").string()));
    run_ = new trial::TrialRun(trial::run_trial(*survey_));
    truth_ = new std::map<std::int64_t, Truth>();
    for (const std::vector<std::string>& f : sim::testing::read_csv_rows((*dir_ / "truth.csv").string())) {
      Time t;
      if (f.size() < 4 || !parse_iso(f[0], TimeScale::gpst, t)) continue;  // the header
      (*truth_)[t.ns() / 1'000'000] = {std::stod(f[1]), std::stod(f[2]), std::stod(f[3])};
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete scenario_;
    delete survey_;
    delete run_;
    delete truth_;
  }

  static fs::path* dir_;
  static sim::Scenario* scenario_;
  static io::Survey* survey_;
  static trial::TrialRun* run_;
  static std::map<std::int64_t, Truth>* truth_;
};

fs::path* RawGnssTrial::dir_ = nullptr;
sim::Scenario* RawGnssTrial::scenario_ = nullptr;
io::Survey* RawGnssTrial::survey_ = nullptr;
trial::TrialRun* RawGnssTrial::run_ = nullptr;
std::map<std::int64_t, Truth>* RawGnssTrial::truth_ = nullptr;

TEST_F(RawGnssTrial, EveryEpochRecordIsUsedOrCounted) {
  ASSERT_EQ(survey_->gnss.format, io::GnssFormat::rinex);
  ASSERT_TRUE(run_->attitude.baselines);
  for (std::size_t a = 0; a < survey_->antennas.size(); ++a) {
    std::ifstream in(survey_->antennas[a].observations);
    std::size_t records = 0;
    for (std::string line; std::getline(in, line);) records += line.rfind("> ", 0) == 0 ? 1 : 0;
    const io::PositionLog& log = run_->attitude.positions[a];
    // The file's epoch records, counted here, are the records used and those counted.
    EXPECT_EQ(log.records.size() + log.rejected.total(), records) << survey_->antennas[a].name;
    EXPECT_EQ(log.data_lines, records) << survey_->antennas[a].name;
  }
  const report::EpochAccount& e = run_->epochs;
  EXPECT_EQ(e.gnss, run_->attitude.positions[0].records.size());  // one epoch per antenna-1 epoch
  ASSERT_TRUE(e.compared.has_value());
  EXPECT_EQ(e.gnss, *e.compared + e.rejected.total());
  // Raw observations at sea: most epochs fixed and solved.
  EXPECT_GE(static_cast<double>(e.solved), 0.95 * static_cast<double>(e.gnss));
}

TEST_F(RawGnssTrial, AttitudeErrorIsWhatItsCovarianceSays) {
  double nees = 0.0;
  std::size_t n = 0;
  for (const attitude::EpochAttitude& e : run_->attitude.epochs) {
    if (!e.solved) continue;
    const Truth& t = truth_->at((e.time.ns() + 500'000) / 1'000'000);
    const Eigen::Vector3d err(wrap_pi(e.attitude.heading_rad - deg_to_rad(t.heading_deg)),
                              e.attitude.pitch_rad - deg_to_rad(t.pitch_deg), e.attitude.roll_rad - deg_to_rad(t.roll_deg));
    nees += err.dot(e.covariance_rad2.ldlt().solve(err));
    ++n;
  }
  ASSERT_GT(n, 500u);
  const double mean = nees / static_cast<double>(n);
  const double tau_s = scenario_->rinex.multipath_correlation_time_s;
  const double independent = static_cast<double>(n) / (2.0 * tau_s);  // epochs 1 s apart
  const double dof = 3.0 * independent;
  std::printf("raw GNSS attitude: %zu epochs, mean NEES %.2f (band %.2f .. %.2f for %.1f independent epochs)\n", n, mean,
              chi_square_quantile(0.005, dof) / independent, chi_square_quantile(0.995, dof) / independent, independent);
  EXPECT_GT(mean, chi_square_quantile(0.005, dof) / independent);
  EXPECT_LT(mean, chi_square_quantile(0.995, dof) / independent);
}

TEST_F(RawGnssTrial, InjectedBiasesAreRecovered) {
  const sim::AngleTriple& bias = scenario_->sensor.bias_deg;
  const calibration::CorrectionUncertainty& u = run_->diagnostics.uncertainty;
  struct Angle {
    const char* name;
    const calibration::AngleComparison& row;
    const calibration::AngleUncertainty& u;
    double bias_deg;
  };
  const calibration::Comparison& c = run_->comparison;
  for (const Angle& a : {Angle{"heading", c.heading, u.heading, bias.heading}, Angle{"pitch", c.pitch, u.pitch, bias.pitch},
                         Angle{"roll", c.roll, u.roll, bias.roll}}) {
    SCOPED_TRACE(a.name);
    ASSERT_GT(a.row.difference.n, 500u);
    std::printf("%s: correction %.1f\" (truth %.1f\"), u %.1f\"\n", a.name, rad_to_arcsec(a.row.correction_rad),
                -a.bias_deg * 3600.0, rad_to_arcsec(a.u.combined_rad));
    EXPECT_NEAR(a.row.correction_rad, -deg_to_rad(a.bias_deg), 3.0 * a.u.combined_rad);
  }
}

}  // namespace
}  // namespace attcal
