// SPDX-License-Identifier: MIT
// baselines.csv, baselines_cross.csv and the per-baseline .pos (baselines_csv.hpp) of the real
// mosaic-X5 pair (../shared/data/gnss-real/mosaic-x5-1m-static, 0.9902 m, 301 epochs), with
// the rover's file as antennas 2 and 3 so that the cross-covariances are written too. Read back
// as text: the columns design.md names, every row's and every epoch's joint covariance positive
// definite, the ENU frame against one built here from its definition, the vector against the
// data author's reference coordinates, and the .pos through attcal's own RTKLIB reader
// (io/rtklib_pos.hpp) equal to the CSV's baselines.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/baselines_csv.hpp"
#include "attcal/io/rtklib_pos.hpp"
#include "gnss/reference_position.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::position_file;
using testing::shared_path;

const std::string kDir = "data/gnss-real/mosaic-x5-1m-static/";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) out.push_back(f);
  return out;
}

std::vector<std::vector<std::string>> rows(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<std::string>> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(split(line));
  return out;
}

// Local level at (lat, lon): rows east, north, up (ellipsoid normal) in ECEF.
Eigen::Matrix3d enu_rows(double lat, double lon) {
  Eigen::Matrix3d r;
  r << -std::sin(lon), std::cos(lon), 0.0,                                          //
      -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat),  //
      std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
  return r;
}

class BaselinesOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new BaselineRun(process_baselines(
        {shared_path(kDir + "base.obs"), shared_path(kDir + "rover.obs"), shared_path(kDir + "rover.obs")},
        {shared_path(kDir + "base.nav")}, BaselineFilterOptions{}));
    info_ = new BaselineOutputInfo;
    info_->names = {"base", "rover", "rover2"};
    info_->inputs = {"base.obs", "rover.obs", "rover.obs", "base.nav"};
    info_->systems = "GPS Galileo BeiDou QZSS";
  }
  static void TearDownTestSuite() {
    delete run_;
    delete info_;
  }
  static BaselineRun* run_;
  static BaselineOutputInfo* info_;
};
BaselineRun* BaselinesOutput::run_ = nullptr;
BaselineOutputInfo* BaselinesOutput::info_ = nullptr;

Eigen::Matrix3d row_covariance(const std::vector<std::string>& f) {
  const double se = std::stod(f[6]), sn = std::stod(f[7]), su = std::stod(f[8]);
  const double en = std::stod(f[11]), eu = std::stod(f[12]), nu = std::stod(f[13]);
  Eigen::Matrix3d c;
  c << se * se, en, eu, en, sn * sn, nu, eu, nu, su * su;
  return c;
}

TEST_F(BaselinesOutput, CsvColumnsCovarianceAndFrame) {
  std::string header;
  const auto r = rows(format_baselines_csv(*run_, *info_), header);
  // design.md's columns first, in its order, then the covariances and the epoch's counts.
  EXPECT_EQ(header,
            "time_gpst,from,to,e_m,n_m,u_m,sd_e_m,sd_n_m,sd_u_m,fix,ratio,cov_en_m2,cov_eu_m2,cov_nu_m2,phase_dd,"
            "ambiguities_fixed");
  ASSERT_EQ(r.size(), 2 * run_->epochs.size());  // every epoch has both rovers
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(run_->antenna1_mean_ecef_m);
  const Eigen::Matrix3d rot = enu_rows(g.lat_rad, g.lon_rad);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t fixed_rows = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& f = r[k];
    ASSERT_EQ(f.size(), 16u) << "row " << k;
    const BaselineEpoch& e = run_->epochs[k / 2];
    const int a = static_cast<int>(k % 2) + 1;
    EXPECT_EQ(f[0], format_iso(e.time, 3));
    EXPECT_EQ(f[1], "base");
    EXPECT_EQ(f[2], a == 1 ? "rover" : "rover2");
    const bool fixed = f[9] == "fixed";
    EXPECT_TRUE(fixed || f[9] == "float") << f[9];
    EXPECT_EQ(fixed, e.fixed && e.baseline_fixed[static_cast<std::size_t>(a - 1)]);
    const Eigen::Vector3d enu(std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
    // %.5f: half a unit, 5e-6 m, per ENU component.
    EXPECT_LT((enu - rot * e.best(a)).cwiseAbs().maxCoeff(), 5e-6 + 1e-9) << "row " << k;
    const Eigen::Matrix3d c = row_covariance(f);
    EXPECT_EQ(Eigen::LLT<Eigen::Matrix3d>(c).info(), Eigen::Success) << "row " << k;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(c).eigenvalues().minCoeff(), 0.0) << "row " << k;
    if (fixed && a == 1) {
      sum += enu;
      ++fixed_rows;
    }
  }
  ASSERT_GT(fixed_rows, 0u);
  // Against the reference coordinates, in ENU at the base's: the 1 mm plus their
  // rounding, 0.87 mm as a vector (baseline_real_test.cpp); the frames at the base's reference
  // and at its mean single-point position differ by metres over 6.4e6 m, a micrometre here.
  const Eigen::Vector3d base = position_file(shared_path(kDir + "base_position.txt"));
  const Eigen::Vector3d truth = position_file(shared_path(kDir + "rover_position.txt")) - base;
  const geodesy::Geodetic gb = geodesy::geodetic_from_ecef(base);
  const Eigen::Vector3d truth_enu = enu_rows(gb.lat_rad, gb.lon_rad) * truth;
  const Eigen::Vector3d mean = sum / static_cast<double>(fixed_rows);
  std::printf("mean fixed ENU %.5f %.5f %.5f m, reference %.5f %.5f %.5f m, difference %.2f mm\n", mean(0), mean(1),
              mean(2), truth_enu(0), truth_enu(1), truth_enu(2), 1e3 * (mean - truth_enu).norm());
  EXPECT_LT((mean - truth_enu).norm(), 1.0e-3 + 0.87e-3);
}

TEST_F(BaselinesOutput, JointCovariancePositiveDefinite) {
  std::string h1, h2;
  const auto r = rows(format_baselines_csv(*run_, *info_), h1);
  const auto x = rows(format_baselines_cross_csv(*run_, *info_), h2);
  EXPECT_EQ(h2, "time_gpst,to_a,to_b,c_ee,c_en,c_eu,c_ne,c_nn,c_nu,c_ue,c_un,c_uu");
  ASSERT_EQ(x.size(), run_->epochs.size());  // one pair of baselines an epoch
  for (std::size_t k = 0; k < x.size(); ++k) {
    ASSERT_EQ(x[k].size(), 12u);
    EXPECT_EQ(x[k][0], r[2 * k][0]);
    EXPECT_EQ(x[k][1], "rover");
    EXPECT_EQ(x[k][2], "rover2");
    Eigen::Matrix<double, 6, 6> j;
    j.block<3, 3>(0, 0) = row_covariance(r[2 * k]);
    j.block<3, 3>(3, 3) = row_covariance(r[2 * k + 1]);
    for (int i = 0; i < 9; ++i) j(i / 3, 3 + i % 3) = std::stod(x[k][static_cast<std::size_t>(3 + i)]);
    j.block<3, 3>(3, 0) = j.block<3, 3>(0, 3).transpose();
    // The same observations for both rovers: the two baselines are almost fully correlated and
    // the joint covariance nearly singular, so the check is that the printed one is the
    // library's to its 5 digits (%.4e: 5e-5 of a term, 1e-4 of a variance from its sd), and
    // that the library's, in ENU, is positive definite.
    const BaselineEpoch& e = run_->epochs[k];
    const Eigen::MatrixXd& lib = e.fixed ? e.fixed_covariance_m2 : e.float_covariance_m2;
    const double scale = lib.cwiseAbs().maxCoeff();
    Eigen::Matrix<double, 6, 6> rot6 = Eigen::Matrix<double, 6, 6>::Zero();
    rot6.block<3, 3>(0, 0) = rot6.block<3, 3>(3, 3) = baseline_enu_rotation(*run_);
    const Eigen::Matrix<double, 6, 6> lib_enu = rot6 * lib * rot6.transpose();
    EXPECT_LT((j - lib_enu).cwiseAbs().maxCoeff(), 1.1e-4 * scale) << "epoch " << k;
    const double lib_min = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(lib_enu).eigenvalues()(0);
    EXPECT_GT(lib_min, 0.0) << "epoch " << k;
  }
}

TEST_F(BaselinesOutput, PosReadBackEqualsCsv) {
  std::string header;
  const auto r = rows(format_baselines_csv(*run_, *info_), header);
  const io::PositionLog log = io::parse_rtklib_pos(format_baseline_pos(*run_, *info_, 1), "rover.pos");
  EXPECT_EQ(log.rejected.total(), 0u);
  ASSERT_EQ(log.records.size(), run_->epochs.size());
  const Eigen::Matrix3d rot = baseline_enu_rotation(*run_);
  for (std::size_t k = 0; k < log.records.size(); ++k) {
    const io::PositionRecord& p = log.records[k];
    const auto& f = r[2 * k];
    EXPECT_EQ(format_iso(p.time, 3), f[0]);
    EXPECT_EQ(p.quality, f[9] == "fixed" ? io::PositionQuality::fixed : io::PositionQuality::floating);
    // The reader's position is its "% ref pos" (%.4f, half a unit per ECEF component: 5e-5 sqrt 3
    // m as a vector) plus the rotated baseline (%.4f, 5e-5 m per component); the CSV's 5e-6.
    const Eigen::Vector3d enu = rot * (p.ecef_m - run_->antenna1_mean_ecef_m);
    const Eigen::Vector3d csv(std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
    EXPECT_LT((enu - csv).cwiseAbs().maxCoeff(), 5e-5 * std::sqrt(3.0) + 5e-5 + 5e-6 + 1e-9) << "epoch " << k;
  }
}

// The .pos header names the ambiguity mode in RTKLIB's words ("% amb res").
TEST_F(BaselinesOutput, PosHeaderNamesTheAmbiguityMode) {
  BaselineOutputInfo info = *info_;
  EXPECT_NE(format_baseline_pos(*run_, info, 1).find("\n% amb res   : Fix and Hold\n"), std::string::npos);
  info.ambiguity_mode = AmbiguityMode::continuous;
  EXPECT_NE(format_baseline_pos(*run_, info, 1).find("\n% amb res   : Continuous\n"), std::string::npos);
}

}  // namespace
}  // namespace attcal::gnss
