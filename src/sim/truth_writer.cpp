// SPDX-License-Identifier: MIT
#include "attcal/sim/truth_writer.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "attcal/core/angle.hpp"
#include "attcal/sim/antenna_errors.hpp"
#include "attcal/sim/route.hpp"

namespace attcal::sim {
namespace {

using Json = nlohmann::ordered_json;

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json triple(const AngleTriple& a) { return {{"heading", a.heading}, {"pitch", a.pitch}, {"roll", a.roll}}; }
Json sd3(const Eigen::Matrix3d& cov) { return vec3(cov.diagonal().cwiseSqrt()); }

Json components(const std::vector<MotionComponent>& list) {
  Json a = Json::array();
  for (const MotionComponent& c : list) {
    a.push_back({{"amplitude_deg", c.amplitude_deg}, {"period_s", c.period_s}, {"phase_deg", c.phase_deg}});
  }
  return a;
}

Json trial_json(const Scenario& sc, const Timeline& tl, const SimulationSummary& s) {
  return {{"seed", sc.trial.seed},
          {"start_utc", format_iso(tl.start_utc(), 3) + "Z"},
          {"start_gpst", format_iso(tl.start_gpst(), 3)},
          {"gpst_minus_utc_s", s.gpst_minus_utc_s},
          {"duration_s", sc.trial.duration_s},
          {"gnss_rate_hz", sc.trial.gnss_rate_hz},
          {"gnss_epochs", s.gnss_epochs},
          {"first_epoch_gpst", format_iso(s.first_epoch_gpst, 3)},
          {"last_epoch_gpst", format_iso(s.last_epoch_gpst, 3)},
          {"place", {{"lat_deg", sc.trial.lat_deg}, {"lon_deg", sc.trial.lon_deg}, {"height_m", sc.trial.height_m}}}};
}

Json route_json(const RouteConfig& r) {
  Json legs = Json::array();
  for (const RouteLeg& l : r.legs) {
    legs.push_back({{"heading_deg", l.heading_deg},
                    {"speed_kn", l.speed_kn},
                    {"duration_s", l.duration_s > 0.0 ? l.duration_s : l.length_m / (l.speed_kn * kMetresPerSecondPerKnot)},
                    {"length_m", l.length_m}});
  }
  return {{"turn_rate_deg_s", r.turn_rate_deg_s}, {"plan_end_s", Route(r).plan_end_s()}, {"legs", legs}};
}

Json antennas_json(const AntennaConfig& a, const SimulationSummary& s) {
  Json list = Json::array();
  for (const AntennaOutcome& o : s.antennas) {
    list.push_back({{"name", o.name},
                    {"file", o.file},
                    {"xyz_m", vec3(o.true_xyz_m)},
                    {"survey_xyz_m", vec3(o.survey_xyz_m)},
                    {"survey_error_m", vec3(o.survey_xyz_m - o.true_xyz_m)},
                    {"epochs", {{"written", o.written}, {"fix", o.fixed}, {"float", o.float_epochs}, {"missing", o.missing}}}});
  }
  return {{"sigma_m", a.sigma_m}, {"survey_error", a.survey_error}, {"antenna", list}};
}

Json gnss_json(const GnssErrorConfig& g, const Scenario& sc, double interval_s) {
  const GnssErrorModel model(g, 1, interval_s, sc.trial.seed);
  return {{"sigma_enu_m", vec3(g.sigma_enu_m)},
          {"correlation", {{"ne", g.correlation_ne}, {"eu", g.correlation_eu}, {"un", g.correlation_un}}},
          {"multipath", {{"sigma_enu_m", vec3(g.multipath_sigma_enu_m)}, {"correlation_time_s", g.multipath_correlation_time_s}}},
          {"common_mode", {{"sigma_enu_m", vec3(g.common_mode_sigma_enu_m)}, {"correlation_time_s", g.common_mode_correlation_time_s}}},
          {"float_fraction", g.float_fraction},
          {"float_sigma_enu_m", vec3(g.float_sigma_enu_m)},
          {"missing_fraction", g.missing_fraction},
          {"reported_sd_enu_m", {{"fix", sd3(model.fix_covariance())}, {"float", sd3(model.float_covariance())}}}};
}

Json sensor_json(const SensorConfig& c, const Timeline& tl, const SimulationSummary& s) {
  const SensorOutcome& o = s.sensor;
  Json gaps = Json::array();
  for (const Dropout& d : o.dropouts) gaps.push_back({{"start_s", d.start_s}, {"end_s", d.end_s}});
  return {{"format", to_string(c.format)},
          {"file", o.file},
          {"time_scale", to_string(c.time_scale)},
          {"rate_hz", c.rate_hz},
          {"interval_s", tl.sensor_interval_s()},
          {"first_stamp_offset_s", tl.sensor_offset_s(0)},
          {"decimals", c.decimals},
          {"roll_definition", to_string(c.roll_definition)},
          {"bias_deg", triple(c.bias_deg)},
          {"noise_deg", triple(c.noise_deg)},
          {"latency_s", c.latency_s},
          {"misalignment_deg", triple(c.misalignment_deg)},
          {"scale_error", c.scale_error},
          {"declared_latency_s", c.declared_latency_s},
          {"nominal_arcsec", triple(c.nominal_arcsec)},
          {"lines",
           {{"stamps", o.stamps},
            {"written", o.written},
            {"in_dropouts", o.in_dropouts},
            {"corrupted",
             {{"total", o.corrupted()}, {"bad_checksum", o.bad_checksum}, {"garbled", o.garbled}, {"truncated", o.truncated}}}}},
          {"dropouts", gaps}};
}

Json rinex_json(const RinexConfig& r, const SimulationSummary& s) {
  Json antennas = Json::array();
  for (std::size_t i = 0; i < s.antennas.size(); ++i) {
    antennas.push_back({{"name", s.antennas[i].name},
                        {"clock_bias_s", s.rinex.clock_bias_s[i]},
                        {"clock_drift", s.rinex.clock_drift[i]},
                        {"observations", s.rinex.observations[i]}});
  }
  Json slips = Json::array();
  for (const SlipOutcome& x : s.rinex.slips) {
    slips.push_back({{"antenna", x.antenna}, {"time_gpst", format_iso(x.time, 3)}, {"satellite", x.satellite},
                     {"signal", x.signal}, {"cycles", x.cycles}, {"lli", x.lli}});
  }
  return {{"navigation", s.rinex.navigation},
          {"signals", r.signals},
          {"elevation_mask_deg", r.elevation_mask_deg},
          {"code_sigma_m", r.code_sigma_m},
          {"phase_sigma_m", r.phase_sigma_m},
          {"code_multipath_m", r.code_multipath_m},
          {"phase_multipath_m", r.phase_multipath_m},
          {"multipath_correlation_time_s", r.multipath_correlation_time_s},
          {"antennas", antennas},
          {"slips", slips}};
}

}  // namespace

std::string truth_csv_header(const std::vector<AntennaSpec>& antennas) {
  std::string s = "time_gpst,heading_deg,pitch_deg,roll_deg,course_deg,speed_kn,lat_deg,lon_deg,height_m";
  for (const AntennaSpec& a : antennas) s += ",q_" + a.name;
  return s + "\n";
}

std::string format_truth_row(const EpochTruth& t, const std::vector<int>& quality) {
  std::string s = fmt::format("{},{:.9f},{:.9f},{:.9f},{:.9f},{:.6f},{:.10f},{:.10f},{:.5f}", format_iso(t.time_gpst, 3),
                              rad_to_deg(t.attitude.heading_rad), rad_to_deg(t.attitude.pitch_rad),
                              rad_to_deg(t.attitude.roll_rad), rad_to_deg(t.course_rad),
                              t.speed_mps / kMetresPerSecondPerKnot, rad_to_deg(t.antenna1.lat_rad),
                              rad_to_deg(t.antenna1.lon_rad), t.antenna1.height_m);
  for (int q : quality) s += fmt::format(",{}", q);
  return s + "\n";
}

std::string format_truth_json(const Scenario& sc, const Timeline& tl, const SimulationSummary& s) {
  Json j;
  j["generator"] = "attcal simulate";
  j["conventions"] =
      "angles marine (heading clockwise from true north, pitch bow up, roll starboard down); BF x starboard, "
      "y forward, z up, origin antenna 1; ENU at each antenna";
  j["trial"] = trial_json(sc, tl, s);
  j["route"] = route_json(sc.route);
  j["motion"] = {{"roll_offset_deg", sc.motion.roll_offset_deg},
                 {"pitch_offset_deg", sc.motion.pitch_offset_deg},
                 {"roll", components(sc.motion.roll)},
                 {"pitch", components(sc.motion.pitch)},
                 {"yaw", components(sc.motion.yaw)}};
  j["antennas"] = antennas_json(sc.antennas, s);
  j["gnss_errors"] = gnss_json(sc.gnss_errors, sc, tl.gnss_interval_s());
  j["sensor"] = sensor_json(sc.sensor, tl, s);
  if (s.rinex.written) j["rinex"] = rinex_json(sc.rinex, s);
  j["files"] = s.files;
  return j.dump(2) + "\n";
}

}  // namespace attcal::sim
