// SPDX-License-Identifier: MIT
// Satellite positions and clocks against a second, straightforward implementation written here
// from the ICDs' equations (not from the library's code): Kepler's equation by fixed-point
// iteration, the true anomaly by the half-angle formula, the orbit rotated into ECEF with
// rotation matrices; GLONASS integrated with RK4 at a 1 s step from the vector form of the
// ICD's equations of motion. Every ephemeris of the real navigation files, at instants over
// its fit interval. Tolerances from the issue: 1 cm and 0.1 ns (GPS, Galileo, and the other
// Keplerian systems), 1 m (GLONASS); the two implementations agree far better.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "attcal/gnss/broadcast_orbit.hpp"
#include "attcal/gnss/emission.hpp"
#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::shared_path;

constexpr double kC = 299792458.0;

// ---- The reference implementation -------------------------------------------------------------

struct SystemConstants {
  double mu, omega_e;
};

// IS-GPS-200 Table 20-IV; Galileo OS SIS ICD 5.1.1; BeiDou B1I ICD 5.2.4.
SystemConstants reference_constants(System s) {
  if (s == System::galileo) return {3.986004418e14, 7.2921151467e-5};
  if (s == System::beidou) return {3.986004418e14, 7.2921150e-5};
  return {3.986005e14, 7.2921151467e-5};
}

Eigen::Matrix3d rot1(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot3(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

struct RefState {
  Eigen::Vector3d r;
  double clock_s;
};

RefState reference_kepler(const KeplerEphemeris& k, const Time& t) {
  const SystemConstants sc = reference_constants(k.sat.system);
  const double a = k.sqrt_a * k.sqrt_a;
  const double tk = static_cast<double>(t.ns() - k.toe.ns()) * 1e-9;
  const double mean_motion = std::sqrt(sc.mu / (a * a * a)) + k.delta_n;
  const double m = k.m0 + mean_motion * tk;
  double e_anom = m;
  for (int i = 0; i < 100; ++i) e_anom = m + k.e * std::sin(e_anom);  // contraction, e < 0.1
  const double nu = 2.0 * std::atan(std::sqrt((1.0 + k.e) / (1.0 - k.e)) * std::tan(e_anom / 2.0));
  const double phi = nu + k.omega;
  const double du = k.cus * std::sin(2 * phi) + k.cuc * std::cos(2 * phi);
  const double dr = k.crs * std::sin(2 * phi) + k.crc * std::cos(2 * phi);
  const double di = k.cis * std::sin(2 * phi) + k.cic * std::cos(2 * phi);
  const double radius = a * (1.0 - k.e * std::cos(e_anom)) + dr;
  const double incl = k.i0 + di + k.idot * tk;
  const Eigen::Vector3d in_plane(radius * std::cos(phi + du), radius * std::sin(phi + du), 0.0);
  const bool geo = k.sat.system == System::beidou && (k.sat.prn <= 5 || k.sat.prn >= 59);
  Eigen::Vector3d r;
  if (geo) {
    // BDS ICD: X_G in the inertial-like frame of the GEO algorithm, then Rz(we tk) Rx(-5 deg).
    const double node = k.omega0 + k.omega_dot * tk - sc.omega_e * k.toe_seconds;
    const Eigen::Vector3d xg = rot3(node) * rot1(incl) * in_plane;
    const double five = -5.0 * 3.1415926535898 / 180.0;
    // The ICD's Rx(p), Rz(p) rotate the frame by p: the matrices of -p here (AngleAxis rotates points).
    r = rot3(-sc.omega_e * tk) * rot1(-five) * xg;
  } else {
    const double node = k.omega0 + (k.omega_dot - sc.omega_e) * tk - sc.omega_e * k.toe_seconds;
    r = rot3(node) * rot1(incl) * in_plane;
  }
  const double tc = static_cast<double>(t.ns() - k.toc.ns()) * 1e-9;
  // IS-GPS-200 20.3.3.3.3.1: F = -2 sqrt(mu) / c^2 with the system's mu.
  const double rel = -2.0 * std::sqrt(sc.mu) / (kC * kC) * k.e * k.sqrt_a * std::sin(e_anom);
  return {r, k.af0 + k.af1 * tc + k.af2 * tc * tc + rel};
}

// GLONASS ICD A.3.1.2 in vector form: gravity with J2, centrifugal and Coriolis terms of the
// rotating PZ-90 frame, and the broadcast luni-solar acceleration.
Eigen::Matrix<double, 6, 1> glonass_f(const Eigen::Matrix<double, 6, 1>& s, const Eigen::Vector3d& a_ls) {
  const double mu = 398600.4418e9, ae = 6378136.0, j2 = 1082625.75e-9, w = 7.292115e-5;
  const Eigen::Vector3d r = s.head<3>(), v = s.tail<3>();
  const double rn = r.norm();
  const double k = 1.5 * j2 * mu * ae * ae / std::pow(rn, 5);
  const double zz = 5.0 * r.z() * r.z() / (rn * rn);
  const Eigen::Vector3d gravity = -mu / std::pow(rn, 3) * r + k * Eigen::Vector3d((zz - 1) * r.x(), (zz - 1) * r.y(), (zz - 3) * r.z());
  const Eigen::Vector3d omega(0, 0, w);
  const Eigen::Vector3d accel = gravity - omega.cross(omega.cross(r)) - 2.0 * omega.cross(v) + a_ls;
  Eigen::Matrix<double, 6, 1> d;
  d << v, accel;
  return d;
}

RefState reference_glonass(const GlonassEphemeris& g, const Time& t) {
  const double dt = static_cast<double>(t.ns() - g.toe.ns()) * 1e-9;
  Eigen::Matrix<double, 6, 1> s;
  s << g.position_m, g.velocity_mps;
  const int steps = static_cast<int>(std::ceil(std::fabs(dt)));
  const double h = steps > 0 ? dt / steps : 0.0;
  for (int i = 0; i < steps; ++i) {
    const auto k1 = glonass_f(s, g.acceleration_mps2);
    const auto k2 = glonass_f(s + h / 2 * k1, g.acceleration_mps2);
    const auto k3 = glonass_f(s + h / 2 * k2, g.acceleration_mps2);
    const auto k4 = glonass_f(s + h * k3, g.acceleration_mps2);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  // PZ-90.11 -> ITRF2008, EPSG 7960 (coordinate-frame rotation convention).
  const double mas = 3.14159265358979323846 / 180.0 / 3600.0 / 1000.0;
  const double rx = 0.019 * mas, ry = -0.042 * mas, rz = 0.002 * mas;
  Eigen::Matrix3d rm;
  rm << 1, rz, -ry, -rz, 1, rx, ry, -rx, 1;
  const Eigen::Vector3d x = Eigen::Vector3d(-0.003, -0.001, 0.0) + rm * s.head<3>();
  return {x, g.minus_tau_n + g.gamma_n * dt};
}

// ---- The comparisons ------------------------------------------------------------------------------

struct Worst {
  double position_m = 0.0;
  double clock_s = 0.0;
  std::size_t n = 0;
};

void compare_kepler(const NavData& nav, std::map<System, Worst>& worst) {
  for (const KeplerEphemeris& k : nav.kepler) {
    const double half_s = 1800.0 * k.fit_interval_h;
    for (double dt = -half_s; dt <= half_s; dt += half_s / 8) {
      const Time t = k.toe.plus_seconds(dt + 0.123456789);
      const SatelliteState lib = kepler_state(k, t);
      const RefState ref = reference_kepler(k, t);
      Worst& w = worst[k.sat.system];
      w.position_m = std::max(w.position_m, (lib.position_m - ref.r).norm());
      w.clock_s = std::max(w.clock_s, std::fabs(lib.clock_s - ref.clock_s));
      ++w.n;
    }
  }
}

TEST(OrbitReference, KeplerianSystemsOfTheMixedFile) {
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  std::map<System, Worst> worst;
  compare_kepler(nav, worst);
  for (System s : {System::gps, System::galileo, System::beidou, System::qzss}) {
    const Worst& w = worst[s];
    EXPECT_GT(w.n, 20u) << system_name(s);
    EXPECT_LT(w.position_m, 0.01) << system_name(s);
    EXPECT_LT(w.clock_s, 0.1e-9) << system_name(s);
    RecordProperty(std::string(system_name(s)) + "_max_position_difference_m", std::to_string(w.position_m));
    RecordProperty(std::string(system_name(s)) + "_max_clock_difference_s", std::to_string(w.clock_s));
    std::printf("%-8s %5zu states: max |dx| %.3e m, max |dt| %.3e s\n", std::string(system_name(s)).c_str(), w.n,
                w.position_m, w.clock_s);
  }
}

TEST(OrbitReference, GpsOfTheGeonetFiles) {
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/geonet-0759-3040-3km/07590920.05n"));
  std::map<System, Worst> worst;
  compare_kepler(nav, worst);
  EXPECT_GT(worst[System::gps].n, 1000u);
  EXPECT_LT(worst[System::gps].position_m, 0.01);
  EXPECT_LT(worst[System::gps].clock_s, 0.1e-9);
  std::printf("GPS 2005 %5zu states: max |dx| %.3e m, max |dt| %.3e s\n", worst[System::gps].n,
              worst[System::gps].position_m, worst[System::gps].clock_s);
}

TEST(OrbitReference, Glonass) {
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  Worst w;
  for (const GlonassEphemeris& g : nav.glonass) {
    for (double dt = -900.0; dt <= 900.0; dt += 225.0) {
      const Time t = g.toe.plus_seconds(dt + 0.37);
      const SatelliteState lib = glonass_state(g, t);
      const RefState ref = reference_glonass(g, t);
      w.position_m = std::max(w.position_m, (lib.position_m - ref.r).norm());
      w.clock_s = std::max(w.clock_s, std::fabs(lib.clock_s - ref.clock_s));
      ++w.n;
    }
  }
  EXPECT_EQ(w.n, 19u * 9u);
  EXPECT_LT(w.position_m, 1.0);
  EXPECT_LT(w.clock_s, 0.1e-9);
  std::printf("GLONASS  %5zu states: max |dx| %.3e m, max |dt| %.3e s\n", w.n, w.position_m, w.clock_s);
}

// Independent broadcast messages of one satellite describe one orbit: at the midpoint between
// consecutive toes, the two ephemerides agree to the broadcast orbits' metre-level accuracy
// (a wrong frame rotation, week or time system shows as kilometres).
TEST(OrbitReference, ConsecutiveEphemeridesAgree) {
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  std::map<System, double> worst;
  std::map<System, int> pairs;
  for (std::size_t i = 0; i < nav.kepler.size(); ++i) {
    for (std::size_t j = 0; j < nav.kepler.size(); ++j) {
      const KeplerEphemeris &a = nav.kepler[i], &b = nav.kepler[j];
      const double gap = seconds_between(b.toe, a.toe);
      if (a.sat != b.sat || gap <= 0.0 || gap > 7200.0 || a.health != 0 || b.health != 0) continue;
      const Time mid = a.toe.plus_seconds(gap / 2);
      const double d = (kepler_state(a, mid).position_m - kepler_state(b, mid).position_m).norm();
      worst[a.sat.system] = std::max(worst[a.sat.system], d);
      ++pairs[a.sat.system];
    }
  }
  for (int i = 0; i + 1 < static_cast<int>(nav.glonass.size()); ++i) {
    for (const GlonassEphemeris& b : nav.glonass) {
      const GlonassEphemeris& a = nav.glonass[static_cast<std::size_t>(i)];
      const double gap = seconds_between(b.toe, a.toe);
      if (a.sat != b.sat || gap <= 0.0 || gap > 1800.0) continue;
      const Time mid = a.toe.plus_seconds(gap / 2);
      const double d = (glonass_state(a, mid).position_m - glonass_state(b, mid).position_m).norm();
      worst[System::glonass] = std::max(worst[System::glonass], d);
      ++pairs[System::glonass];
    }
  }
  for (const auto& [s, d] : worst) {
    std::printf("%-8s %3d pairs: max difference at the midpoint %.2f m\n", std::string(system_name(s)).c_str(), pairs[s], d);
    EXPECT_GT(pairs[s], 0);
    // Broadcast orbit errors (1-sigma): GPS, Galileo ~0.3-0.5 m, BeiDou, QZSS ~1 m, GLONASS ~2 m;
    // two independent fits differ by less than 10 m in any case.
    EXPECT_LT(d, 10.0) << system_name(s);
  }
}

TEST(OrbitReference, LightTimeSatisfiesItsEquation) {
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  const EphemerisStore store(nav);
  const Eigen::Vector3d rx(-3817680.727, 3562839.5216, 3650159.2407);  // base.obs APPROX POSITION
  const Time t = Time::from_calendar({2024, 6, 24, 8, 22, 30.0}, TimeScale::gpst);
  int solved = 0;
  for (const KeplerEphemeris& k : nav.kepler) {
    const Ephemeris e = store.select(k.sat, k.sat.system == System::beidou ? '2' : '1', t);
    if (!e || e.kepler != &k) continue;
    const LightTime lt = solve_light_time(e, t, rx);
    // The equation, evaluated here: c tau = |R3(w tau) x(t - tau) - x_rx|.
    const double tau = lt.flight_time_s;
    const RefState at = reference_kepler(k, t.plus_seconds(-tau));
    const double w = reference_constants(k.sat.system).omega_e;
    const Eigen::Vector3d rotated = rot3(-w * tau) * at.r;
    EXPECT_NEAR((rotated - rx).norm(), kC * tau, 2e-3) << to_string(k.sat);  // 1 ns of Time's resolution
    EXPECT_LT((rotated - lt.position_m).norm(), 5e-3) << to_string(k.sat);
    EXPECT_LE(lt.iterations, 4);
    ++solved;
  }
  EXPECT_GT(solved, 40);
}

}  // namespace
}  // namespace attcal::gnss
