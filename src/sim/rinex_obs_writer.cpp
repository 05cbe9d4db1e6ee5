// SPDX-License-Identifier: MIT
#include "attcal/sim/rinex_obs_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace attcal::sim {
namespace {

/// A header record: 60 columns of content, then the label (columns 61-80).
std::string record(const std::string& content, const std::string& label) {
  return fmt::format("{:<60.60}{:<20}\n", content, label);
}

/// Calendar fields of a GPST time with seconds rounded to 1e-7 s.
struct Fields {
  int year, month, day, hour, minute;
  double second;
};
Fields fields(const Time& t) {
  const CalendarTime c = t.calendar();
  return {c.year, c.month, c.day, c.hour, c.minute, std::round(c.second * 1e7) / 1e7};
}

std::vector<gnss::System> systems_of(const std::vector<SimulatedSignal>& signals) {
  std::vector<gnss::System> out;
  for (const SimulatedSignal& s : signals) {
    if (std::find(out.begin(), out.end(), s.id.system) == out.end()) out.push_back(s.id.system);
  }
  return out;
}

}  // namespace

std::string format_rinex_obs_header(const RinexObsHeaderInfo& info) {
  const Fields f = fields(info.first_obs);
  std::string s;
  s += record(fmt::format("{:9.2f}{:11}{:<20}{:<20}", 3.04, "", "OBSERVATION DATA", "M"), "RINEX VERSION / TYPE");
  s += record(fmt::format("{:<20}{:<20}{:04}{:02}{:02} {:02}{:02}{:02} GPS", "attcal simulate", "attcal", f.year,
                          f.month, f.day, f.hour, f.minute, static_cast<int>(f.second)),
              "PGM / RUN BY / DATE");
  s += record(info.marker, "MARKER NAME");
  s += record("NON_GEODETIC", "MARKER TYPE");
  s += record(fmt::format("{:<20}{:<40}", "SIMULATED", "attcal"), "OBSERVER / AGENCY");
  s += record(fmt::format("{:<20}{:<20}{:<20}", "0", "SIMULATED", "0"), "REC # / TYPE / VERS");
  s += record(fmt::format("{:<20}{:<20}", "0", "SIMULATED"), "ANT # / TYPE");
  s += record(fmt::format("{:14.4f}{:14.4f}{:14.4f}", info.approx_ecef_m.x(), info.approx_ecef_m.y(),
                          info.approx_ecef_m.z()),
              "APPROX POSITION XYZ");
  s += record(fmt::format("{:14.4f}{:14.4f}{:14.4f}", 0.0, 0.0, 0.0), "ANTENNA: DELTA H/E/N");
  for (const gnss::System sys : systems_of(info.signals)) {
    std::vector<std::string> types;
    for (const SimulatedSignal& sig : info.signals) {
      if (sig.id.system != sys) continue;
      for (const char t : {'C', 'L', 'D'}) types.push_back(std::string{t, sig.id.band, sig.id.attribute});
    }
    // A1, 2X, I3, 13(1X, A3); continuation lines 6X, 13(1X, A3).
    for (std::size_t i = 0; i < types.size(); i += 13) {
      std::string line = i == 0 ? fmt::format("{}  {:3}", gnss::system_letter(sys), types.size()) : std::string(6, ' ');
      for (std::size_t j = i; j < std::min(types.size(), i + 13); ++j) line += " " + types[j];
      s += record(line, "SYS / # / OBS TYPES");
    }
  }
  s += record(fmt::format("{:10.3f}", info.interval_s), "INTERVAL");
  s += record(fmt::format("{:6}{:6}{:6}{:6}{:6}{:13.7f}{:5}{:3}", f.year, f.month, f.day, f.hour, f.minute, f.second,
                          "", "GPS"),
              "TIME OF FIRST OBS");
  s += record("", "END OF HEADER");
  return s;
}

std::string format_rinex_obs_epoch(const Time& tag, const std::vector<SimulatedSatellite>& satellites,
                                   const std::vector<SimulatedSignal>& signals) {
  const Fields f = fields(tag);
  std::string s = fmt::format("> {:4} {:02} {:02} {:02} {:02}{:11.7f}  0{:3}\n", f.year, f.month, f.day, f.hour,
                              f.minute, f.second, satellites.size());
  for (const SimulatedSatellite& sat : satellites) {
    s += gnss::to_string(sat.sat);
    for (std::size_t i = 0; i < signals.size(); ++i) {
      if (signals[i].id.system != sat.sat.system) continue;
      const std::optional<SimulatedValue>& v = sat.values[i];
      if (!v) {
        s += std::string(48, ' ');
        continue;
      }
      s += fmt::format("{:14.3f}  {:14.3f}{}{:14.3f}  ", v->code_m, v->phase_cycles, v->lli ? "1 " : "  ",
                       v->doppler_hz);
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    s += '\n';
  }
  return s;
}

}  // namespace attcal::sim
