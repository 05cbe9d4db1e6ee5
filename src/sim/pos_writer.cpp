// SPDX-License-Identifier: MIT
#include "attcal/sim/pos_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "attcal/core/angle.hpp"

namespace attcal::sim {

std::string format_rtklib_time(const Time& t, int decimals) {
  std::string s = format_iso(t, decimals);  // YYYY-MM-DDThh:mm:ss[.s...]
  s[4] = '/';
  s[7] = '/';
  s[10] = ' ';
  return s;
}

double signed_sqrt(double c) { return c < 0.0 ? -std::sqrt(-c) : std::sqrt(c); }

namespace {

std::string week_tow(const Time& t) {
  constexpr std::int64_t kNsPerWeek = 7 * Time::kNsPerDay;
  const std::int64_t week = t.ns() / kNsPerWeek;
  const double tow = static_cast<double>(t.ns() - week * kNsPerWeek) * 1e-9;
  return fmt::format("week{:04d} {:8.1f}s", week, tow);
}

}  // namespace

std::string format_pos_header(const PosHeader& h) {
  std::string s;
  s += "% program   : attcal simulate\n";
  s += fmt::format("% inp file  : simulated antenna {} (seed {})\n", h.antenna, h.seed);
  s += fmt::format("% obs start : {} GPST ({})\n", format_rtklib_time(h.first_gpst, 1), week_tow(h.first_gpst));
  s += fmt::format("% obs end   : {} GPST ({})\n", format_rtklib_time(h.last_gpst, 1), week_tow(h.last_gpst));
  s += "% pos mode  : kinematic\n";
  s += "% solution  : forward\n";
  s += "%\n";
  s += "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n";
  // outsolheads(): "%  " then the time system left-justified in 16 + timeu + 1 = 20 columns.
  s += fmt::format("%  {:<20} {:>14} {:>14} {:>10} {:>3} {:>3} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>6} {:>6}\n", "GPST",
                   "latitude(deg)", "longitude(deg)", "height(m)", "Q", "ns", "sdn(m)", "sde(m)", "sdu(m)", "sdne(m)",
                   "sdeu(m)", "sdun(m)", "age(s)", "ratio");
  return s;
}

std::string format_pos_record(const PosRecord& r) {
  const Eigen::Matrix3d& q = r.cov_enu_m2;  // rows/columns e, n, u
  return fmt::format("{} {:14.9f} {:14.9f} {:10.4f} {:3d} {:3d} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:6.2f} {:6.1f}\n",
                     format_rtklib_time(r.time_gpst, 3), rad_to_deg(r.position.lat_rad), rad_to_deg(r.position.lon_rad),
                     r.position.height_m, r.quality, r.satellites, std::sqrt(q(1, 1)), std::sqrt(q(0, 0)),
                     std::sqrt(q(2, 2)), signed_sqrt(q(1, 0)), signed_sqrt(q(0, 2)), signed_sqrt(q(2, 1)), r.age_s,
                     r.ratio);
}

}  // namespace attcal::sim
