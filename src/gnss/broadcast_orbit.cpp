// SPDX-License-Identifier: MIT
#include "attcal/gnss/broadcast_orbit.hpp"

#include <cmath>

#include "attcal/gnss/constants.hpp"

namespace attcal::gnss {
namespace {

namespace c = constants;

struct KeplerConstants {
  double mu, omega_e, f;
};

KeplerConstants constants_of(System s) {
  switch (s) {
    case System::galileo: return {c::kGalileoMu, c::kGalileoOmegaEarth, c::kGalileoRelativityF};
    case System::beidou: return {c::kBeidouMu, c::kBeidouOmegaEarth, c::kBeidouRelativityF};
    default: return {c::kGpsMu, c::kGpsOmegaEarth, c::kGpsRelativityF};  // GPS, QZSS, NavIC
  }
}

// Kepler's equation M = E - e sin E by Newton's method from E = M (converges for e < 0.1 in a
// few steps; the loop stops at the double's resolution).
double eccentric_anomaly(double m, double e) {
  double ek = m;
  for (int i = 0; i < 30; ++i) {
    const double step = (ek - e * std::sin(ek) - m) / (1.0 - e * std::cos(ek));
    ek -= step;
    if (std::fabs(step) < 1e-15) break;
  }
  return ek;
}

// The right-hand side of the GLONASS equations of motion [GLO A.3.1.2]: state (r, v), PZ-90.
struct Derivative {
  Eigen::Vector3d dr, dv;
};

Derivative glonass_rhs(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& a_ls) {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  const double mu_r3 = c::kGlonassMu / (r2 * rn);
  const double j2 = 1.5 * c::kGlonassJ2 * c::kGlonassMu * c::kGlonassEarthRadius * c::kGlonassEarthRadius / (r2 * r2 * rn);
  const double z2 = 5.0 * r.z() * r.z() / r2;
  const double w = c::kGlonassOmegaEarth;
  Derivative d;
  d.dr = v;
  d.dv.x() = -mu_r3 * r.x() - j2 * r.x() * (1.0 - z2) + w * w * r.x() + 2.0 * w * v.y() + a_ls.x();
  d.dv.y() = -mu_r3 * r.y() - j2 * r.y() * (1.0 - z2) + w * w * r.y() - 2.0 * w * v.x() + a_ls.y();
  d.dv.z() = -mu_r3 * r.z() - j2 * r.z() * (3.0 - z2) + a_ls.z();
  return d;
}

}  // namespace

SatelliteState kepler_state(const KeplerEphemeris& eph, const Time& t) {
  const KeplerConstants k = constants_of(eph.sat.system);
  const double a = eph.sqrt_a * eph.sqrt_a;
  const double n = std::sqrt(k.mu / (a * a * a)) + eph.delta_n;
  const double tk = seconds_between(t, eph.toe);
  const double ek = eccentric_anomaly(eph.m0 + n * tk, eph.e);
  const double sin_e = std::sin(ek), cos_e = std::cos(ek);
  const double nu = std::atan2(std::sqrt(1.0 - eph.e * eph.e) * sin_e, cos_e - eph.e);
  const double phi = nu + eph.omega;
  const double s2 = std::sin(2.0 * phi), c2 = std::cos(2.0 * phi);
  const double u = phi + eph.cus * s2 + eph.cuc * c2;
  const double r = a * (1.0 - eph.e * cos_e) + eph.crs * s2 + eph.crc * c2;
  const double i = eph.i0 + eph.idot * tk + eph.cis * s2 + eph.cic * c2;
  const double xp = r * std::cos(u), yp = r * std::sin(u);
  const bool geo = eph.beidou_geo();
  const double big_omega = geo ? eph.omega0 + eph.omega_dot * tk - k.omega_e * eph.toe_seconds
                               : eph.omega0 + (eph.omega_dot - k.omega_e) * tk - k.omega_e * eph.toe_seconds;
  const double so = std::sin(big_omega), co = std::cos(big_omega), si = std::sin(i), ci = std::cos(i);
  Eigen::Vector3d x(xp * co - yp * ci * so, xp * so + yp * ci * co, yp * si);
  if (geo) {
    // X = Rz(Omega_e tk) Rx(-5 deg) X_G with Rx(p) = [1 0 0; 0 cos p sin p; 0 -sin p cos p] and
    // Rz(p) = [cos p sin p 0; -sin p cos p 0; 0 0 1] [BDS 5.2.4].
    const double p = c::kBeidouGeoTiltRad;
    const Eigen::Vector3d xr(x.x(), std::cos(p) * x.y() + std::sin(p) * x.z(), -std::sin(p) * x.y() + std::cos(p) * x.z());
    const double q = k.omega_e * tk;
    x = Eigen::Vector3d(std::cos(q) * xr.x() + std::sin(q) * xr.y(), -std::sin(q) * xr.x() + std::cos(q) * xr.y(), xr.z());
  }
  SatelliteState s;
  s.position_m = x;
  const double dt = seconds_between(t, eph.toc);
  s.relativity_s = k.f * eph.e * eph.sqrt_a * sin_e;
  s.clock_s = eph.af0 + eph.af1 * dt + eph.af2 * dt * dt + s.relativity_s;
  return s;
}

GlonassPv glonass_integrate(const GlonassEphemeris& eph, double seconds_from_tb) {
  Eigen::Vector3d r = eph.position_m, v = eph.velocity_mps;
  const Eigen::Vector3d& a = eph.acceleration_mps2;
  double left = seconds_from_tb;
  while (left != 0.0) {
    const double h = std::fabs(left) > c::kGlonassStepSeconds ? std::copysign(c::kGlonassStepSeconds, left) : left;
    const Derivative k1 = glonass_rhs(r, v, a);
    const Derivative k2 = glonass_rhs(r + 0.5 * h * k1.dr, v + 0.5 * h * k1.dv, a);
    const Derivative k3 = glonass_rhs(r + 0.5 * h * k2.dr, v + 0.5 * h * k2.dv, a);
    const Derivative k4 = glonass_rhs(r + h * k3.dr, v + h * k3.dv, a);
    r += h / 6.0 * (k1.dr + 2.0 * k2.dr + 2.0 * k3.dr + k4.dr);
    v += h / 6.0 * (k1.dv + 2.0 * k2.dv + 2.0 * k3.dv + k4.dv);
    left -= h;
  }
  return {r, v};
}

Eigen::Vector3d itrf_from_pz90(const Eigen::Vector3d& p) {
  const double rx = c::kPz90RxRad, ry = c::kPz90RyRad, rz = c::kPz90RzRad;
  const Eigen::Vector3d rotated(p.x() + rz * p.y() - ry * p.z(), -rz * p.x() + p.y() + rx * p.z(),
                                ry * p.x() - rx * p.y() + p.z());
  return Eigen::Vector3d(c::kPz90TxM, c::kPz90TyM, c::kPz90TzM) + (1.0 + c::kPz90Scale) * rotated;
}

SatelliteState glonass_state(const GlonassEphemeris& eph, const Time& t) {
  const double dt = seconds_between(t, eph.toe);
  SatelliteState s;
  s.position_m = itrf_from_pz90(glonass_integrate(eph, dt).position_m);
  s.clock_s = eph.minus_tau_n + eph.gamma_n * dt;
  return s;
}

}  // namespace attcal::gnss
