// SPDX-License-Identifier: MIT
// attcal gnss-info OBS [NAV...]: what a RINEX observation file holds (receiver, antenna,
// systems, signals, interval, span, epochs, gaps, slips flagged, what was rejected) and, for each
// navigation file, its ephemerides.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/gnss/obs_summary.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "command.hpp"

namespace attcal::cli {
namespace {

using namespace attcal::gnss;

void print_report(const ReadReport& r) {
  if (r.rejected.total() == 0) {
    std::printf("  rejected: none\n");
    return;
  }
  for (const auto& [reason, n] : r.rejected.reasons()) std::printf("  rejected: %zu %s\n", n.count, reason.c_str());
  for (const std::string& m : r.messages) std::printf("    %s\n", m.c_str());
  if (r.skipped_lines > 0) std::printf("  lines skipped with rejected records: %zu\n", r.skipped_lines);
}

void print_observations(const std::string& path, const ObsSummary& s) {
  const ObsHeader& h = s.header;
  std::printf("%s: RINEX %.2f observations, system %c, time system %s\n", path.c_str(), h.version, h.system_letter,
              std::string(to_string(h.time_system)).c_str());
  std::printf("  marker: %s %s\n", h.marker_name.c_str(), h.marker_number.c_str());
  std::printf("  receiver: %s %s (number %s)\n", h.receiver_type.c_str(), h.receiver_version.c_str(), h.receiver_number.c_str());
  std::printf("  antenna: %s (number %s), delta H/E/N %.4f %.4f %.4f m\n", h.antenna_type.c_str(), h.antenna_number.c_str(),
              h.antenna_delta_hen_m.x(), h.antenna_delta_hen_m.y(), h.antenna_delta_hen_m.z());
  if (h.approx_position_ecef_m) {
    std::printf("  approximate position (ECEF): %.4f %.4f %.4f m\n", h.approx_position_ecef_m->x(),
                h.approx_position_ecef_m->y(), h.approx_position_ecef_m->z());
  }
  if (s.first && s.last) {
    std::printf("  span: %s to %s GPST (%.1f s)\n", format_iso(*s.first, 3).c_str(), format_iso(*s.last, 3).c_str(),
                seconds_between(*s.last, *s.first));
  }
  std::printf("  interval: %.3f s (%s)\n", s.interval_s, s.interval_from_header ? "header" : "most frequent spacing");
  std::printf("  epochs: %zu with observations (%zu after a power failure), %zu events, %zu cycle-slip records\n",
              s.stats.observation_epochs, s.stats.power_failure_epochs, s.stats.event_epochs, s.stats.cycle_slip_epochs);
  std::printf("  satellites per epoch: %zu to %zu\n", s.min_satellites, s.max_satellites);
  std::printf("  gaps: %zu\n", s.gaps.size());
  for (const Gap& g : s.gaps) {
    std::printf("    %s to %s (%.3f s)\n", format_iso(g.from, 3).c_str(), format_iso(g.to, 3).c_str(),
                seconds_between(g.to, g.from));
  }
  std::printf("  slips flagged: %zu phase values with loss of lock (LLI bit 0), %zu satellite records of flag-6 epochs\n",
              s.lli_slips, s.slip_records);
  for (int i = 0; i < kSystemCount; ++i) {
    const SystemSummary& sys = s.systems[static_cast<std::size_t>(i)];
    if (sys.records == 0) continue;
    const System system = static_cast<System>(i);
    std::string sats;
    for (int prn : sys.satellites) sats += " " + to_string(SatelliteId{system, prn});
    std::printf("  %s: %zu satellites, %zu records:%s\n", std::string(system_name(system)).c_str(), sys.satellites.size(),
                sys.records, sats.c_str());
    std::string signals;
    for (const SignalSummary& sig : sys.signals) {
      signals += " " + sig.code + " " + std::to_string(sig.values);
      if (sig.lli_slips > 0) signals += " (" + std::to_string(sig.lli_slips) + " LLI)";
    }
    std::printf("    signals (values):%s\n", signals.c_str());
  }
  std::printf("  lines: %zu\n", s.stats.lines);
  print_report(s.stats.report);
  if (s.stats.truncated_last_epoch) std::printf("  the last epoch is truncated and was dropped\n");
}

void print_navigation(const std::string& path, const NavData& nav, const ObsSummary& obs) {
  std::array<std::size_t, kSystemCount> per_system{};
  for (const auto& k : nav.kepler) ++per_system[static_cast<std::size_t>(system_index(k.sat.system))];
  per_system[static_cast<std::size_t>(system_index(System::glonass))] += nav.glonass.size();
  std::printf("%s: ", path.c_str());
  bool any = false;
  for (int i = 0; i < kSystemCount; ++i) {
    if (per_system[static_cast<std::size_t>(i)] == 0) continue;
    std::printf("%s%s %zu", any ? ", " : "", std::string(system_name(static_cast<System>(i))).c_str(),
                per_system[static_cast<std::size_t>(i)]);
    any = true;
  }
  std::printf("%s ephemerides%s\n", any ? "" : "no", nav.sbas_records > 0 ? (", " + std::to_string(nav.sbas_records) + " SBAS records not used").c_str() : "");
  std::printf("  Klobuchar coefficients: %s; lines: %zu\n", nav.gps_klobuchar ? "GPS" : "none", nav.lines);
  print_report(nav.report);
  // Observed satellites without an ephemeris in these files.
  const EphemerisStore store(nav);
  std::string missing;
  for (int i = 0; i < kSystemCount; ++i) {
    const System system = static_cast<System>(i);
    if (system == System::sbas) continue;
    for (int prn : obs.systems[static_cast<std::size_t>(i)].satellites) {
      const SatelliteId sat{system, prn};
      bool found = false;
      if (system == System::glonass) {
        for (const auto& g : nav.glonass) found = found || g.sat == sat;
      } else {
        for (const auto& k : nav.kepler) found = found || k.sat == sat;
      }
      if (!found) missing += " " + to_string(sat);
    }
  }
  std::printf("  observed satellites without an ephemeris:%s\n", missing.empty() ? " none" : missing.c_str());
}

}  // namespace

Runner add_gnss_info_command(CLI::App& app) {
  struct Options {
    std::string obs;
    std::vector<std::string> nav;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("gnss-info",
                                     "What a RINEX observation file holds: receiver, antenna, systems, signals, "
                                     "interval, span, epochs, gaps, slips flagged, rejected records; and the "
                                     "ephemerides of navigation files.");
  sub->add_option("obs", o->obs, "RINEX observation file (2.1x or 3.0x)")->required();
  sub->add_option("nav", o->nav, "RINEX navigation files");
  return [o]() {
    RinexObsReader reader = RinexObsReader::open(o->obs);
    const ObsSummary s = summarize_observations(reader);
    print_observations(o->obs, s);
    for (const std::string& path : o->nav) print_navigation(path, read_rinex_nav(path), s);
    return kExitOk;
  };
}

}  // namespace attcal::cli
