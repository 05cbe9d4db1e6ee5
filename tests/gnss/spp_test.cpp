// SPDX-License-Identifier: MIT
// Single-point positioning on epochs simulated from the real broadcast ephemerides: exact
// pseudoranges give back the true position and clocks, one corrupted pseudorange is excluded by
// RAIM, Monte-Carlo noise drawn from the stated variances scatters the positions as the
// reported covariance says, and the DOPs agree with a direct computation from the elevations
// and azimuths. The atmosphere models against their formulas' published magnitudes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <algorithm>
#include <random>
#include <string>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/atmosphere.hpp"
#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/emission.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/gnss/spp.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::shared_path;
constexpr double kC = 299792458.0;

// A header with one pseudorange per system: C1C (GPS, GLONASS, Galileo, QZSS), C2I (BeiDou).
ObsHeader simulated_header() {
  ObsHeader h;
  h.version = 3.04;
  h.system_letter = 'M';
  for (System s : {System::gps, System::glonass, System::galileo, System::qzss}) {
    ObsCode c;
    ObsCode::parse("C1C", c, true);
    h.codes[static_cast<std::size_t>(system_index(s))] = {c};
  }
  ObsCode c2i;
  ObsCode::parse("C2I", c2i, true);
  h.codes[static_cast<std::size_t>(system_index(System::beidou))] = {c2i};
  return h;
}

struct Scenario {
  NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  EphemerisStore store{nav};
  ObsHeader header = simulated_header();
  Eigen::Vector3d truth = geodesy::ecef_from_geodetic({deg_to_rad(35.134707705), deg_to_rad(136.977577939), 104.853});
  Time tag = Time::from_calendar({2024, 6, 24, 8, 22, 0.0}, TimeScale::gpst);
  // Receiver clocks: GPS 0.5 ms (the time tag is 0.5 ms late), other systems offset by ns.
  std::array<double, kSystemCount> clock_s{5e-4, 5e-4 + 40e-9, 5e-4 + 12e-9, 5e-4 - 25e-9, 5e-4 + 3e-9, 0.0, 0.0};

  // Exact pseudoranges (no atmosphere) of the satellites above 10 degrees.
  ObsEpoch epoch() const {
    ObsEpoch e;
    e.time = tag;
    const Time reception = tag.plus_seconds(-clock_s[0]);
    const geodesy::Geodetic g = geodesy::geodetic_from_ecef(truth);
    const Eigen::Matrix3d enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
    for (System s : {System::gps, System::glonass, System::galileo, System::beidou, System::qzss}) {
      for (int prn = 1; prn <= 63; ++prn) {
        const SatelliteId sat{s, prn};
        const char band = s == System::beidou ? '2' : '1';
        const Ephemeris eph = store.select(sat, band, tag);
        if (!eph) continue;
        const LightTime lt = solve_light_time(eph, reception, truth);
        const Eigen::Vector3d l = enu * (lt.position_m - truth).normalized();
        if (std::asin(l.z()) < deg_to_rad(10.0)) continue;
        const double tgd = *EphemerisStore::group_delay_s(eph, band);
        const double p = lt.range_m + kC * clock_s[static_cast<std::size_t>(system_index(s))] - kC * (lt.clock_s - tgd);
        e.satellites.push_back({sat, static_cast<std::uint32_t>(e.values.size()), 1, 0});
        ObsValue v;
        v.value = p;
        e.values.push_back(v);
      }
    }
    return e;
  }
};

SppOptions geometry_only() {
  SppOptions o;
  o.ionosphere = false;
  o.troposphere = false;
  o.elevation_mask_rad = deg_to_rad(10.0);
  return o;
}

TEST(Spp, ExactPseudorangesGiveTheTruth) {
  const Scenario sc;
  const ObsEpoch e = sc.epoch();
  ASSERT_GT(e.satellites.size(), 30u);
  const SinglePointPositioning spp(sc.store, geometry_only());
  const SppSolution s = spp.solve(sc.header, e);  // from the Earth's centre
  ASSERT_TRUE(s.valid) << s.status;
  // Left over: the emission instant of a system taken with its ISB and group delay (tens of ns,
  // 0.2 mm of satellite motion) and the Sagnac rotation angle from the uncorrected range.
  EXPECT_LT((s.position_ecef_m - sc.truth).norm(), 1e-3);
  for (System sys : {System::gps, System::glonass, System::galileo, System::beidou, System::qzss}) {
    const auto i = static_cast<std::size_t>(system_index(sys));
    ASSERT_TRUE(s.receiver_clock_s[i]) << system_name(sys);
    EXPECT_NEAR(*s.receiver_clock_s[i], sc.clock_s[i], 1e-12) << system_name(sys);
  }
  EXPECT_EQ(s.reference_system, System::gps);
  EXPECT_EQ(s.time, sc.tag.plus_seconds(-sc.clock_s[0]));
  EXPECT_EQ(s.satellites_used, static_cast<int>(e.satellites.size()));
  EXPECT_EQ(s.unknowns, 8);
  EXPECT_LT(s.wssr, 1e-6);
  EXPECT_FALSE(s.raim_excluded);
}

TEST(Spp, RaimExcludesOneBadPseudorange) {
  const Scenario sc;
  ObsEpoch e = sc.epoch();
  const std::size_t bad = 7;
  e.values[e.satellites[bad].first].value += 30.0;  // a 30 m multipath or receiver fault
  SppOptions o = geometry_only();
  const SinglePointPositioning spp(sc.store, o);
  const SppSolution s = spp.solve(sc.header, e, sc.truth);
  ASSERT_TRUE(s.valid) << s.status;
  ASSERT_TRUE(s.raim_excluded);
  EXPECT_EQ(*s.raim_excluded, e.satellites[bad].sat);
  EXPECT_EQ(s.satellites[bad].use, SppUse::excluded_by_raim);
  EXPECT_LT((s.position_ecef_m - sc.truth).norm(), 1e-3);
  // Without RAIM the epoch fails its test.
  o.raim = false;
  const SppSolution f = SinglePointPositioning(sc.store, o).solve(sc.header, e, sc.truth);
  EXPECT_FALSE(f.valid);
  EXPECT_EQ(f.status, "failed the chi-square test");
}

TEST(Spp, CovarianceMatchesMonteCarloScatter) {
  const Scenario sc;
  const ObsEpoch exact = sc.epoch();
  const SinglePointPositioning spp(sc.store, geometry_only());
  const SppSolution s0 = spp.solve(sc.header, exact, sc.truth);
  ASSERT_TRUE(s0.valid);
  std::mt19937_64 rng(20240624);
  std::normal_distribution<double> normal;
  const int trials = 2000;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double wssr_sum = 0.0;
  int valid = 0;
  for (int k = 0; k < trials; ++k) {
    ObsEpoch e = exact;
    for (std::size_t i = 0; i < e.satellites.size(); ++i) e.values[i].value += s0.satellites[i].sigma_m * normal(rng);
    const SppSolution s = spp.solve(sc.header, e, sc.truth);
    if (!s.valid) continue;
    const Eigen::Vector3d d = s.position_ecef_m - sc.truth;
    scatter += d * d.transpose();
    wssr_sum += s.wssr;
    ++valid;
  }
  scatter /= valid;
  // The chi-square test at 1e-3 with RAIM repairing: practically every epoch valid.
  EXPECT_GE(valid, trials - 5);
  // Each variance within 4 standard errors (sqrt(2 / N) relative: 3.2 %) of the prediction.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(scatter(i, i) / s0.covariance_ecef_m2(i, i), 1.0, 4.0 * std::sqrt(2.0 / valid)) << i;
  }
  // E[Omega] = n - p.
  const double dof = s0.satellites_used - s0.unknowns;
  EXPECT_NEAR(wssr_sum / valid / dof, 1.0, 4.0 * std::sqrt(2.0 / (dof * valid)));
}

TEST(Spp, DopsFromElevationsAndAzimuths) {
  const Scenario sc;
  const SinglePointPositioning spp(sc.store, geometry_only());
  const SppSolution s = spp.solve(sc.header, sc.epoch(), sc.truth);
  ASSERT_TRUE(s.valid);
  // H rows: minus the ENU unit vector to the satellite, and 1 in its system's clock column.
  std::vector<System> systems;
  for (const auto& sat : s.satellites) {
    if (sat.use == SppUse::used && std::find(systems.begin(), systems.end(), sat.sat.system) == systems.end()) {
      systems.push_back(sat.sat.system);
    }
  }
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(s.satellites_used, 3 + static_cast<int>(systems.size()));
  int k = 0;
  for (const auto& sat : s.satellites) {
    if (sat.use != SppUse::used) continue;
    const double ce = std::cos(sat.elevation_rad);
    h.block<1, 3>(k, 0) << -ce * std::sin(sat.azimuth_rad), -ce * std::cos(sat.azimuth_rad), -std::sin(sat.elevation_rad);
    h(k, 3 + (std::find(systems.begin(), systems.end(), sat.sat.system) - systems.begin())) = 1.0;
    ++k;
  }
  const Eigen::MatrixXd q = (h.transpose() * h).inverse();
  const int gps = 3 + static_cast<int>(std::find(systems.begin(), systems.end(), System::gps) - systems.begin());
  EXPECT_NEAR(s.dops.hdop, std::sqrt(q(0, 0) + q(1, 1)), 1e-9);
  EXPECT_NEAR(s.dops.vdop, std::sqrt(q(2, 2)), 1e-9);
  EXPECT_NEAR(s.dops.pdop, std::sqrt(q(0, 0) + q(1, 1) + q(2, 2)), 1e-9);
  EXPECT_NEAR(s.dops.tdop, std::sqrt(q(gps, gps)), 1e-9);
  EXPECT_NEAR(s.dops.gdop, std::sqrt(q(0, 0) + q(1, 1) + q(2, 2) + q(gps, gps)), 1e-9);
}

TEST(Spp, TooFewSatellitesAndBadOptions) {
  const Scenario sc;
  ObsEpoch e = sc.epoch();
  e.satellites.resize(4);  // four satellites of GPS: 4 unknowns, no redundancy
  SppOptions o = geometry_only();
  o.systems = {true, false, false, false, false, false, false};
  const SppSolution s = SinglePointPositioning(sc.store, o).solve(sc.header, e);
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.status.rfind("too few satellites", 0), 0u) << s.status;
  o.false_alarm_probability = 0.0;
  EXPECT_THROW(SinglePointPositioning(sc.store, o), InputError);
}

TEST(Atmosphere, SaastamoinenZenithDelayOfTheStandardAtmosphere) {
  // At sea level and 45 degrees: Zh = 0.0022768 * 1013.25 hPa = 2.3070 m, Zw = 0.1204 m at
  // 15 C and 70 % humidity (the textbook 2.3 m hydrostatic and ~0.1 m wet delays).
  EXPECT_NEAR(saastamoinen_delay_m(deg_to_rad(45.0), 0.0, kPi / 2), 2.3070 + 0.1204, 2e-4);
  // 1 / sin(el): twice the zenith delay at 30 degrees.
  EXPECT_NEAR(saastamoinen_delay_m(deg_to_rad(45.0), 0.0, deg_to_rad(30.0)),
              2.0 * saastamoinen_delay_m(deg_to_rad(45.0), 0.0, kPi / 2), 1e-12);
  // Lower pressure higher up: about 12 % less per kilometre.
  EXPECT_NEAR(saastamoinen_delay_m(deg_to_rad(45.0), 1000.0, kPi / 2) / saastamoinen_delay_m(deg_to_rad(45.0), 0.0, kPi / 2),
              0.885, 0.01);
}

TEST(Atmosphere, KlobucharAtItsAfternoonPeakAndAtNight) {
  // A satellite at the zenith, azimuth 0, with the coefficients of the mosaic file. The ICD's
  // steps by hand: psi = 0.0137 / (0.5 + 0.11) - 0.022, phi_i = phi_u + psi, lambda_i = lambda_u,
  // phi_m = phi_i + 0.064 cos(lambda_i - 1.617) (semicircles), F = 1 + 16 (0.53 - 0.5)^3.
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  const KlobucharCoefficients& k = *nav.gps_klobuchar;
  const double lat = deg_to_rad(35.0), lon = deg_to_rad(137.0);
  const double psi = 0.0137 / 0.61 - 0.022;
  const double phi_m = lat / kPi + psi + 0.064 * std::cos((lon / kPi - 1.617) * kPi);
  const double f = 1.0 + 16.0 * std::pow(0.03, 3);
  double amp = 0.0, per = 0.0;
  for (int n = 0; n < 4; ++n) {
    amp += k.alpha[static_cast<std::size_t>(n)] * std::pow(phi_m, n);
    per += k.beta[static_cast<std::size_t>(n)] * std::pow(phi_m, n);
  }
  amp = std::max(amp, 0.0);
  per = std::max(per, 72000.0);
  // GPS seconds of the week at which the local time 4.32e4 lambda_i + t is `local` on Monday.
  auto at_local = [&](double local) {
    double t = local - 4.32e4 * lon / kPi;
    t -= std::floor(t / 86400.0) * 86400.0;
    return Time::from_gps_week_tow(2320, 86400.0 + t);
  };
  // 14 h local time: x = 0, the delay F (5 ns + AMP).
  EXPECT_NEAR(klobuchar_delay_m(k, lat, lon, 0.0, kPi / 2, at_local(50400.0)), f * (5e-9 + amp) * kC, 1e-6);
  // 2 h local time: |x| = 2 pi 43200 / PER >= 1.57, the night-time constant F 5 ns.
  ASSERT_GE(2.0 * kPi * 43200.0 / per, 1.57);
  EXPECT_NEAR(klobuchar_delay_m(k, lat, lon, 0.0, kPi / 2, at_local(7200.0)), f * 5e-9 * kC, 1e-6);
  // Lower elevations see more ionosphere: the obliquity factor grows to ~3 at the horizon.
  EXPECT_GT(klobuchar_delay_m(k, lat, lon, 0.0, deg_to_rad(10.0), at_local(7200.0)), 2.5 * f * 5e-9 * kC);
}

}  // namespace
}  // namespace attcal::gnss
