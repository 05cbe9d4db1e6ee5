// SPDX-License-Identifier: MIT
#include "attcal/sim/scenario.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cctype>
#include <cmath>
#include <set>

#include "attcal/gnss/signals.hpp"

namespace attcal::sim {
namespace {

constexpr double kMaxAxisAmplitudeDeg = 45.0;

/// Collects the first problem found; every check returns whether it passed.
class Checker {
 public:
  bool ok() const { return why_.empty(); }
  const std::string& why() const { return why_; }

  void fail(std::string message) {
    if (why_.empty()) why_ = std::move(message);
  }
  void finite(double v, std::string_view key) {
    if (!std::isfinite(v)) fail(fmt::format("{} must be a finite number", key));
  }
  /// lo < v <= hi (open_lo) or lo <= v <= hi.
  void range(double v, double lo, double hi, std::string_view key, bool open_lo = false) {
    const bool below = open_lo ? !(v > lo) : !(v >= lo);
    if (!std::isfinite(v) || below || !(v <= hi)) {
      fail(fmt::format("{} = {} is outside {}{}, {}]", key, v, open_lo ? "(" : "[", lo, hi));
    }
  }
  void non_negative(const Eigen::Vector3d& v, std::string_view key) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(v[i]) || v[i] < 0.0) fail(fmt::format("{} must be three finite values >= 0", key));
    }
  }

 private:
  std::string why_;
};

void check_trial(const TrialConfig& t, Checker& c) {
  if (t.start_utc.scale() != TimeScale::utc) c.fail("trial.start_utc must be on UTC");
  if (t.start_utc.ns() % 1'000'000 != 0) c.fail("trial.start_utc must be on a whole millisecond");
  c.range(t.duration_s, 0.0, 86400.0, "trial.duration_s", true);
  c.range(t.gnss_rate_hz, 1.0, 20.0, "trial.gnss_rate_hz");
  if (c.ok() && gnss_interval_ms(t) == 0) {
    c.fail(fmt::format("trial.gnss_rate_hz = {}: 1 / rate must be a whole number of milliseconds", t.gnss_rate_hz));
  }
  c.range(t.lat_deg, -80.0, 80.0, "trial.place.lat_deg");
  c.range(t.lon_deg, -180.0, 180.0, "trial.place.lon_deg");
  c.range(t.height_m, -1000.0, 10000.0, "trial.place.height_m");
}

void check_route(const RouteConfig& r, Checker& c) {
  c.range(r.turn_rate_deg_s, 0.0, 3.0, "route.turn_rate_deg_s", true);
  if (r.legs.empty()) c.fail("route.legs must list at least one leg");
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    const RouteLeg& leg = r.legs[i];
    const std::string key = fmt::format("route.legs[{}]", i + 1);
    c.range(leg.heading_deg, 0.0, 360.0, key + ".heading_deg");
    if (leg.heading_deg == 360.0) c.fail(key + ".heading_deg must be below 360");
    c.range(leg.speed_kn, 0.0, 30.0, key + ".speed_kn", true);
    c.finite(leg.duration_s, key + ".duration_s");
    c.finite(leg.length_m, key + ".length_m");
    if ((leg.duration_s > 0.0) == (leg.length_m > 0.0) || leg.duration_s < 0.0 || leg.length_m < 0.0) {
      c.fail(key + " needs exactly one of duration_s, length_m, positive");
    }
  }
}

void check_axis(const std::vector<MotionComponent>& axis, double offset_deg, std::string_view name,
                Checker& c) {
  double total = std::abs(offset_deg);
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const std::string key = fmt::format("motion.{}[{}]", name, i + 1);
    c.range(axis[i].amplitude_deg, 0.0, kMaxAxisAmplitudeDeg, key + ".amplitude_deg");
    c.range(axis[i].period_s, 1.0, 3600.0, key + ".period_s");
    c.finite(axis[i].phase_deg, key + ".phase_deg");
    total += axis[i].amplitude_deg;
  }
  if (!(total < kMaxAxisAmplitudeDeg)) {
    c.fail(fmt::format("motion.{}: offset plus amplitudes ({} deg) must stay below {} deg", name, total,
                       kMaxAxisAmplitudeDeg));
  }
}

void check_motion(const MotionConfig& m, Checker& c) {
  c.finite(m.roll_offset_deg, "motion.roll_offset_deg");
  c.finite(m.pitch_offset_deg, "motion.pitch_offset_deg");
  check_axis(m.roll, m.roll_offset_deg, "roll", c);
  check_axis(m.pitch, m.pitch_offset_deg, "pitch", c);
  check_axis(m.yaw, 0.0, "yaw", c);
}

bool valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char ch : name) {
    const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
                    ch == '-' || ch == '_' || ch == '.';
    if (!ok) return false;
  }
  return true;
}

void check_antennas(const AntennaConfig& a, Checker& c) {
  c.range(a.sigma_m, 0.0, 1.0, "antennas.sigma_m", true);
  if (a.antennas.size() < 3) c.fail("antennas: at least three antennas are needed");
  std::set<std::string> names;
  for (std::size_t i = 0; i < a.antennas.size(); ++i) {
    const AntennaSpec& s = a.antennas[i];
    const std::string key = fmt::format("antennas.antenna[{}]", i + 1);
    if (!valid_name(s.name)) c.fail(key + ".name must be letters, digits, '-', '_' or '.'");
    if (!names.insert(s.name).second) c.fail(fmt::format("{}.name '{}' is used twice", key, s.name));
    if (!s.xyz_m.allFinite() || s.xyz_m.cwiseAbs().maxCoeff() > 1000.0) {
      c.fail(key + ".xyz_m must be finite and within 1000 m");
    }
  }
  if (!a.antennas.empty() && a.antennas.front().xyz_m != Eigen::Vector3d::Zero()) {
    c.fail("antennas.antenna[1].xyz_m must be [0, 0, 0]: antenna 1 is the body-frame origin");
  }
}

void check_gnss(const GnssErrorConfig& g, Checker& c) {
  c.non_negative(g.sigma_enu_m, "gnss_errors.sigma_enu_m");
  c.non_negative(g.multipath_sigma_enu_m, "gnss_errors.multipath_sigma_enu_m");
  c.non_negative(g.common_mode_sigma_enu_m, "gnss_errors.common_mode_sigma_enu_m");
  c.non_negative(g.float_sigma_enu_m, "gnss_errors.float_sigma_enu_m");
  c.range(g.correlation_ne, -1.0, 1.0, "gnss_errors.correlation.ne");
  c.range(g.correlation_eu, -1.0, 1.0, "gnss_errors.correlation.eu");
  c.range(g.correlation_un, -1.0, 1.0, "gnss_errors.correlation.un");
  if (c.ok()) {
    Eigen::Matrix3d rho;
    rho << 1.0, g.correlation_ne, g.correlation_eu,  //
        g.correlation_ne, 1.0, g.correlation_un,     //
        g.correlation_eu, g.correlation_un, 1.0;
    if (rho.llt().info() != Eigen::Success || rho.determinant() < 1e-9) {
      c.fail("gnss_errors.correlation: ne, eu, un do not form a positive-definite correlation matrix");
    }
  }
  c.range(g.multipath_correlation_time_s, 0.0, 1e6, "gnss_errors.multipath_correlation_time_s");
  c.range(g.common_mode_correlation_time_s, 0.0, 1e6, "gnss_errors.common_mode_correlation_time_s");
  c.range(g.float_fraction, 0.0, 1.0, "gnss_errors.float_fraction");
  if (g.float_fraction == 1.0) c.fail("gnss_errors.float_fraction must be below 1");
  c.range(g.missing_fraction, 0.0, 1.0, "gnss_errors.missing_fraction");
  if (g.missing_fraction == 1.0) c.fail("gnss_errors.missing_fraction must be below 1");
}

void check_triple(const AngleTriple& a, double lo, double hi, std::string_view key, Checker& c,
                  bool open_lo = false) {
  c.range(a.heading, lo, hi, fmt::format("{}.heading", key), open_lo);
  c.range(a.pitch, lo, hi, fmt::format("{}.pitch", key), open_lo);
  c.range(a.roll, lo, hi, fmt::format("{}.roll", key), open_lo);
}

void check_sensor(const SensorConfig& s, double duration_s, Checker& c) {
  c.range(s.rate_hz, 0.0, 1000.0, "sensor.rate_hz", true);
  const double interval_s = static_cast<double>(sensor_interval_ms(s)) * 1e-3;
  if (c.ok()) {
    c.range(s.first_stamp_offset_s, 0.0, interval_s, "sensor.first_stamp_offset_s");
    if (s.first_stamp_offset_s >= interval_s) c.fail("sensor.first_stamp_offset_s must be below the interval");
  }
  if (s.decimals < 0 || s.decimals > 6) c.fail(fmt::format("sensor.decimals = {} is outside [0, 6]", s.decimals));
  check_triple(s.bias_deg, -30.0, 30.0, "sensor.bias_deg", c);
  check_triple(s.noise_deg, 0.0, 10.0, "sensor.noise_deg", c);
  check_triple(s.misalignment_deg, -10.0, 10.0, "sensor.misalignment_deg", c);
  check_triple(s.nominal_arcsec, 0.0, 36000.0, "sensor.nominal_arcsec", c, true);
  c.range(s.latency_s, -1.0, 1.0, "sensor.latency_s");
  c.range(s.declared_latency_s, -1.0, 1.0, "sensor.declared_latency_s");
  c.range(s.scale_error, -0.1, 0.1, "sensor.scale_error");
  if (s.dropout_count < 0) c.fail("sensor.dropout_count must be >= 0");
  c.range(s.dropout_length_s, 0.0, 3600.0, "sensor.dropout_length_s");
  if (c.ok() && static_cast<double>(s.dropout_count) * s.dropout_length_s > 0.5 * duration_s) {
    c.fail("sensor: dropout_count * dropout_length_s must not exceed half the trial");
  }
  c.range(s.corrupted_fraction, 0.0, 0.5, "sensor.corrupted_fraction");
}

void check_rinex(const RinexConfig& r, Checker& c) {
  if (!r.enabled) return;
  if (r.navigation.empty()) c.fail("rinex.navigation must name a broadcast navigation file");
  if (r.signals.empty()) c.fail("rinex.signals must list at least one signal");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < r.signals.size(); ++i) {
    const std::string& s = r.signals[i];
    const bool letter_ok = s.size() == 3 && (s[0] == 'G' || s[0] == 'E');
    gnss::System sys = gnss::System::gps;
    const bool band_ok = letter_ok && gnss::system_from_letter(s[0], sys) && gnss::carrier_frequency_hz(sys, s[1]);
    const bool attribute_ok = s.size() == 3 && std::isupper(static_cast<unsigned char>(s[2])) != 0;
    if (!band_ok || !attribute_ok) {
      c.fail(fmt::format("rinex.signals[{}] = \"{}\" is not a GPS or Galileo signal (letter G or E, band, attribute: "
                         "\"G1C\")", i + 1, s));
    }
    if (!seen.insert(s).second) c.fail(fmt::format("rinex.signals[{}] = \"{}\" is listed twice", i + 1, s));
  }
  c.range(r.elevation_mask_deg, 1.0, 60.0, "rinex.elevation_mask_deg");  // 1 / sin(el) stays below 57
  c.range(r.code_sigma_m, 0.0, 10.0, "rinex.code_sigma_m");
  c.range(r.phase_sigma_m, 0.0, 0.05, "rinex.phase_sigma_m");
  c.range(r.code_multipath_m, 0.0, 10.0, "rinex.code_multipath_m");
  c.range(r.phase_multipath_m, 0.0, 0.05, "rinex.phase_multipath_m");
  c.range(r.multipath_correlation_time_s, 0.0, 86400.0, "rinex.multipath_correlation_time_s", true);
  c.range(r.clock_bias_max_s, 0.0, 1e-3, "rinex.clock_bias_max_s");
  c.range(r.clock_drift_max, 0.0, 1e-6, "rinex.clock_drift_max");
  if (r.slips_per_antenna < 0 || r.slips_per_antenna > 1000) {
    c.fail(fmt::format("rinex.slips_per_antenna = {} is outside [0, 1000]", r.slips_per_antenna));
  }
  c.range(r.slip_lli_fraction, 0.0, 1.0, "rinex.slip_lli_fraction");
}

}  // namespace

std::int64_t gnss_interval_ms(const TrialConfig& trial) {
  if (!(trial.gnss_rate_hz > 0.0)) return 0;
  const double ms = 1000.0 / trial.gnss_rate_hz;
  const double whole = std::round(ms);
  return std::abs(ms - whole) < 1e-9 && whole >= 1.0 ? static_cast<std::int64_t>(whole) : 0;
}

std::int64_t sensor_interval_ms(const SensorConfig& sensor) {
  if (!(sensor.rate_hz > 0.0)) return 0;
  const auto ms = static_cast<std::int64_t>(std::llround(1000.0 / sensor.rate_hz));
  return ms < 1 ? 1 : ms;
}

bool Scenario::IsValid(std::string* why) const {
  Checker c;
  check_trial(trial, c);
  check_route(route, c);
  check_motion(motion, c);
  check_antennas(antennas, c);
  check_gnss(gnss_errors, c);
  check_sensor(sensor, trial.duration_s, c);
  check_rinex(rinex, c);
  if (!c.ok() && why != nullptr) *why = c.why();
  return c.ok();
}

std::string_view to_string(SensorFormat f) {
  switch (f) {
    case SensorFormat::pashr: return "pashr";
    case SensorFormat::psxn: return "psxn";
    case SensorFormat::tss1: return "tss1";
    case SensorFormat::csv: return "csv";
  }
  return "?";
}

std::string_view to_string(RollDefinition r) { return r == RollDefinition::euler ? "euler" : "tss"; }

}  // namespace attcal::sim
