// SPDX-License-Identifier: MIT
// The baseline filter on exact observations written in the test: four antennas on one body
// (baselines of 1, 5 and 20 m), eight GPS satellites at 20 000 km, L1 and L2 code and phase
// with receiver clocks, integer ambiguities and a fractional phase bias per receiver. With no
// noise every epoch must fix and give the true baselines (to the linearisation's 1e-7 m), and an
// injected cycle slip must be found by the test that can see it (LLI, geometry-free, Doppler)
// with the baselines still exact after it. The same with GLONASS's FDMA carriers: every
// satellite on its own frequency channel k (G1 1602 + 0.5625 k MHz, G2 1246 + 0.4375 k MHz).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/signals.hpp"

namespace attcal::gnss {
namespace {

constexpr double kL1 = constants::kSpeedOfLight / constants::kFreqL1;
constexpr double kL2 = constants::kSpeedOfLight / constants::kFreqL2;

struct Scene {
  Eigen::Vector3d x1 = geodesy::ecef_from_geodetic({deg_to_rad(35.13), deg_to_rad(136.98), 100.0});
  std::vector<Eigen::Vector3d> baselines;  // ECEF, m
  std::vector<Eigen::Vector3d> sats;
  Scene() {
    const geodesy::Geodetic g = geodesy::geodetic_from_ecef(x1);
    const Eigen::Matrix3d enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
    for (const Eigen::Vector3d& b_enu : {Eigen::Vector3d(-0.2, -0.97, 0.01), Eigen::Vector3d(3.0, 4.0, 0.0),
                                          Eigen::Vector3d(-12.0, 16.0, 0.3)})
      baselines.push_back(enu.transpose() * b_enu);
    for (int i = 0; i < 8; ++i) {  // azimuths 45 deg apart, elevations 20..80 deg
      const double az = deg_to_rad(45.0 * i + 10.0), el = deg_to_rad(20.0 + 8.5 * i);
      const Eigen::Vector3d u_enu(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
      sats.push_back(x1 + 2.0e7 * (enu.transpose() * u_enu));
    }
  }
};

struct Slip {
  int antenna = -1, sat = -1, epoch = -1;
  bool lli = false;
};

// One epoch's observations, geometry at x1 + predicted baselines.
std::vector<AntennaObservations> epoch(const Scene& s, int k, const std::vector<Eigen::Vector3d>& predicted,
                                       bool dual, bool doppler, const Slip& slip, bool glonass) {
  std::vector<AntennaObservations> out(4);
  const Eigen::Vector3d up = s.x1.normalized();
  for (int a = 0; a < 4; ++a) {
    const Eigen::Vector3d truth = a == 0 ? s.x1 : Eigen::Vector3d(s.x1 + s.baselines[static_cast<std::size_t>(a - 1)]);
    const Eigen::Vector3d model = a == 0 ? s.x1 : Eigen::Vector3d(s.x1 + predicted[static_cast<std::size_t>(a - 1)]);
    const double clock_m = 1e-4 * constants::kSpeedOfLight * (a + 1) + 0.3 * k;  // drifting receiver clocks
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d& sat = s.sats[static_cast<std::size_t>(i)];
      for (int f = 0; f < (dual ? 2 : 1); ++f) {
        const int channel = i - 4;  // GLONASS k, -4..3
        const double lambda = glonass ? constants::kSpeedOfLight / *carrier_frequency_hz(System::glonass, f == 0 ? '1' : '2', channel)
                                      : f == 0 ? kL1 : kL2;
        UndifferencedObservation o;
        o.sat = {glonass ? System::glonass : System::gps, i + 1};
        o.signal = {o.sat.system, f == 0 ? '1' : '2', f == 0 ? 'C' : (glonass ? 'C' : 'W')};
        o.wavelength_m = lambda;
        const double rho = (sat - truth).norm();
        o.code_m = rho + clock_m;
        const double n_int = 1000.0 * (a + 1) + 37.0 * i + 11.0 * f;
        const double bias = 0.1 * a + 0.05 * f;  // receiver phase bias, cycles
        o.phase_cycles = (rho + clock_m) / lambda + n_int + bias;
        if (slip.antenna == a && slip.sat == i && k >= slip.epoch && f == 0) {
          o.phase_cycles += 1.0;
          if (k == slip.epoch && slip.lli) o.lli = 1;
        }
        o.doppler_hz = doppler ? -0.3 / lambda : std::nan("");  // RINEX sign: clock drift 0.3 m/s
        o.range_m = (sat - model).norm();
        o.unit_ecef = (sat - model) / o.range_m;
        o.elevation_rad = std::asin(o.unit_ecef.dot(up));
        out[static_cast<std::size_t>(a)].observations.push_back(o);
      }
    }
  }
  return out;
}

struct Result {
  SlipCounts slips;
  double worst_error_m = 0.0;
  int fixed = 0, epochs = 0;
  double cross_covariance = 0.0;
};

Result run(bool dual, bool doppler, const Slip& slip, bool kinematic = true, bool glonass = false) {
  const Scene s;
  BaselineFilterOptions o;
  o.kinematic = kinematic;
  BaselineFilter filter(4, o);
  const std::vector<Eigen::Vector3d> initial{s.baselines[0] + Eigen::Vector3d(0.5, -0.3, 0.2),
                                             s.baselines[1] + Eigen::Vector3d(-0.4, 0.3, 0.1),
                                             s.baselines[2] + Eigen::Vector3d(0.2, 0.6, -0.5)};
  Result r;
  for (int k = 0; k < 10; ++k) {
    const Time t = Time::from_gps_week_tow(2320, 116400.0 + k);
    std::vector<Eigen::Vector3d> predicted = initial;
    for (int a = 1; a < 4; ++a)
      if (auto p = filter.predicted_baseline(a)) predicted[static_cast<std::size_t>(a - 1)] = *p;
    const BaselineEpoch e = filter.update(t, epoch(s, k, predicted, dual, doppler, slip, glonass), initial);
    ++r.epochs;
    if (!e.fixed) continue;
    ++r.fixed;
    for (int a = 0; a < 3; ++a)
      r.worst_error_m = std::max(r.worst_error_m, (e.fixed_ecef_m[static_cast<std::size_t>(a)] - s.baselines[static_cast<std::size_t>(a)]).norm());
    r.cross_covariance = std::max(r.cross_covariance, std::abs(e.float_covariance_m2(0, 3)));
  }
  r.slips = filter.slips();
  return r;
}

// The linearisation at a baseline 0.8 m off: range curvature 0.8^2 / (2 x 2e7 m) = 1.6e-8 m;
// later epochs start from the fixed-quality float.
constexpr double kExact = 1e-6;

TEST(BaselineFilter, ExactObservationsFixEveryEpochOfThreeBaselines) {
  for (const bool kinematic : {true, false}) {
    const Result r = run(true, true, {}, kinematic);
    EXPECT_EQ(r.fixed, r.epochs);
    EXPECT_LT(r.worst_error_m, kExact);
    EXPECT_EQ(r.slips.lli + r.slips.geometry_free + r.slips.doppler + r.slips.outage, 0u);
    // The shared antenna 1 correlates the baselines.
    EXPECT_GT(r.cross_covariance, 0.0);
  }
}

// (5) with a wavelength per satellite: DD ambiguities N_s - N_r integer, lambda_s N_s - lambda_r N_r
// in the phase DD, the receivers' phase biases (cycles, common to the satellites) left in both
// SD ambiguities; and a slip on one channel found by the geometry-free test.
TEST(BaselineFilter, GlonassFdmaCarriersFixEveryEpoch) {
  for (const bool kinematic : {true, false}) {
    const Result r = run(true, true, {}, kinematic, /*glonass=*/true);
    EXPECT_EQ(r.fixed, r.epochs);
    EXPECT_LT(r.worst_error_m, kExact);
    EXPECT_EQ(r.slips.lli + r.slips.geometry_free + r.slips.doppler + r.slips.outage, 0u);
  }
  const Result slipped = run(true, false, {2, 5, 4, false}, true, /*glonass=*/true);
  EXPECT_EQ(slipped.slips.geometry_free, 1u);
  EXPECT_EQ(slipped.fixed, slipped.epochs);
  EXPECT_LT(slipped.worst_error_m, kExact);
}

TEST(BaselineFilter, LossOfLockResetsTheAmbiguity) {
  const Result r = run(false, false, {2, 3, 5, true});
  EXPECT_EQ(r.slips.lli, 1u);
  EXPECT_EQ(r.fixed, r.epochs);
  EXPECT_LT(r.worst_error_m, kExact);
}

TEST(BaselineFilter, GeometryFreeJumpFindsAnUnflaggedSlip) {
  const Result r = run(true, false, {1, 6, 4, false});
  EXPECT_EQ(r.slips.geometry_free, 1u);  // lambda_1 = 0.19 m > 0.05 m
  EXPECT_EQ(r.slips.doppler, 0u);
  EXPECT_EQ(r.fixed, r.epochs);
  EXPECT_LT(r.worst_error_m, kExact);
}

TEST(BaselineFilter, DopplerFindsASingleFrequencySlip) {
  const Result r = run(false, true, {0, 2, 7, false});  // at antenna 1: every baseline's ambiguity
  EXPECT_EQ(r.slips.doppler, 1u);
  EXPECT_EQ(r.fixed, r.epochs);
  EXPECT_LT(r.worst_error_m, kExact);
}

TEST(BaselineFilter, AnUndetectedSlipIsNotAbsorbed) {
  // Single frequency, no Doppler, no LLI: nothing can see the slip; the float ambiguity keeps
  // its old integer against phases a cycle away, and the epochs after it are either no longer
  // fixed or fixed wrong: the detection above is what keeps them.
  const Result r = run(false, false, {1, 6, 4, false});
  EXPECT_EQ(r.slips.lli + r.slips.geometry_free + r.slips.doppler, 0u);
  EXPECT_TRUE(r.fixed < r.epochs || r.worst_error_m > 1e-3) << r.fixed << " " << r.worst_error_m;
  std::printf("undetected slip: %d of %d epochs fixed, worst fixed error %.2e m\n", r.fixed, r.epochs, r.worst_error_m);
}

}  // namespace
}  // namespace attcal::gnss
