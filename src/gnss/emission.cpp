// SPDX-License-Identifier: MIT
#include "attcal/gnss/emission.hpp"

#include <cmath>

#include "attcal/gnss/constants.hpp"

namespace attcal::gnss {

double earth_rotation_rate(System s) {
  switch (s) {
    case System::galileo: return constants::kGalileoOmegaEarth;
    case System::beidou: return constants::kBeidouOmegaEarth;
    case System::glonass: return constants::kGlonassOmegaEarth;
    default: return constants::kGpsOmegaEarth;
  }
}

Eigen::Vector3d rotate_for_flight(const Eigen::Vector3d& p, double omega_e, double tau_s) {
  const double a = omega_e * tau_s;
  const double ca = std::cos(a), sa = std::sin(a);
  return Eigen::Vector3d(ca * p.x() + sa * p.y(), -sa * p.x() + ca * p.y(), p.z());
}

Emission emission_from_pseudorange(const Ephemeris& eph, const Time& receive_tag, double pseudorange_m) {
  const Time t_sv = receive_tag.plus_seconds(-pseudorange_m / constants::kSpeedOfLight);
  Time t = t_sv;
  SatelliteState s;
  for (int i = 0; i < 2; ++i) {
    s = eph.state(t);
    t = t_sv.plus_seconds(-s.clock_s);
  }
  return {t, eph.state(t)};
}

LightTime solve_light_time(const Ephemeris& eph, const Time& reception, const Eigen::Vector3d& receiver_ecef_m) {
  const double w = earth_rotation_rate(eph.sat().system);
  LightTime out;
  double tau = 0.075;
  for (out.iterations = 1; out.iterations <= 10; ++out.iterations) {
    out.emission = reception.plus_seconds(-tau);
    const SatelliteState s = eph.state(out.emission);
    out.position_m = rotate_for_flight(s.position_m, w, tau);
    out.clock_s = s.clock_s;
    out.range_m = (out.position_m - receiver_ecef_m).norm();
    const double next = out.range_m / constants::kSpeedOfLight;
    const bool done = std::fabs(next - tau) < 1e-13;
    tau = next;
    if (done) break;
  }
  out.flight_time_s = tau;
  return out;
}

}  // namespace attcal::gnss
