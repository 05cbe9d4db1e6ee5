// SPDX-License-Identifier: MIT
#include "attcal/sim/survey_writer.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace attcal::sim {
namespace {

std::string sensor_log_format(SensorFormat f) {
  switch (f) {
    case SensorFormat::pashr:
    case SensorFormat::psxn: return "nmea";
    case SensorFormat::tss1: return "tss1";
    case SensorFormat::csv: return "csv";
  }
  return "nmea";
}

}  // namespace

std::string toml_float(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf and nan keep their spelling
  return s;
}

std::string format_survey(const Scenario& sc, const std::vector<AntennaOutcome>& antennas,
                          const std::string& sensor_file) {
  std::string s;
  s += fmt::format("# Survey of a simulated trial (attcal simulate, seed {}). Truth: truth.json, truth.csv.\n\n",
                   sc.trial.seed);
  s += "[antennas]\n";
  s += "frame = \"xstbd-yfwd-zup\"\n";
  s += fmt::format("sigma_m = {}\n", toml_float(sc.antennas.sigma_m));
  for (const AntennaOutcome& a : antennas) {
    s += "\n[[antennas.antenna]]\n";
    s += fmt::format("name = \"{}\"\n", a.name);
    s += fmt::format("xyz_m = [{}, {}, {}]\n", toml_float(a.survey_xyz_m.x()), toml_float(a.survey_xyz_m.y()),
                     toml_float(a.survey_xyz_m.z()));
    s += fmt::format("{} = \"{}\"\n", sc.rinex.enabled ? "observations" : "positions", a.file);
  }
  s += "\n[gnss]\n";
  if (sc.rinex.enabled) {
    s += "format = \"rinex\"\n";
    s += fmt::format("navigation = [\"{}\"]\n",
                     std::filesystem::absolute(sc.rinex.navigation).lexically_normal().string());
  } else {
    s += "format = \"rtklib-pos\"\n";
    s += "min_quality = \"fix\"\n";
    s += "max_time_offset_s = 0.005\n";
  }
  s += "\n[sensor]\n";
  s += fmt::format("file = \"{}\"\n", sensor_file);
  s += fmt::format("format = \"{}\"\n", sensor_log_format(sc.sensor.format));
  s += fmt::format("time_scale = \"{}\"\n", to_string(sc.sensor.time_scale));
  s += fmt::format("latency_s = {}\n", toml_float(sc.sensor.declared_latency_s));
  s += "max_gap_s = 0.2\n";
  if (sc.sensor.roll_definition == RollDefinition::tss) s += "roll_definition = \"tss\"\n";
  const AngleTriple& n = sc.sensor.nominal_arcsec;
  s += fmt::format("nominal_arcsec = {{ heading = {}, pitch = {}, roll = {} }}\n", toml_float(n.heading),
                   toml_float(n.pitch), toml_float(n.roll));
  s += "\n[output]\n";
  s += "dir = \"out\"\n";
  return s;
}

}  // namespace attcal::sim
