// SPDX-License-Identifier: MIT
// process_baselines (baseline_filter.hpp): RINEX observation files read epoch by epoch, antenna
// 1's epochs paired with the others', single-point positions and clocks, each antenna's
// observations with their geometry, and the filter run over them, every epoch record accounted for.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/atmosphere.hpp"
#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/emission.hpp"
#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/gnss/rinex_obs_reader.hpp"
#include "attcal/gnss/signals.hpp"
#include "attcal/gnss/spp.hpp"

namespace attcal::gnss {

namespace {

bool signal_selected(const BaselineFilterOptions& o, const SignalId& s) {
  if (!o.systems[static_cast<std::size_t>(system_index(s.system))]) return false;
  if (o.signals.empty()) return true;
  return std::find(o.signals.begin(), o.signals.end(), to_string(s)) != o.signals.end();
}

// The next epoch with observations of a reader, counting the others; false at the end.
bool next_observations(RinexObsReader& reader, ObsEpoch& e, std::size_t& observation_epochs, std::size_t& events,
                       RejectionTally& unused) {
  while (reader.next(e)) {
    if (e.has_observations() && e.has_time) {
      ++observation_epochs;
      return true;
    }
    ++events;
    unused.add(kEventRecord, e.line);
  }
  return false;
}

// The pseudorange a RINEX 2 phase "Ln" pairs with [RNX 2.11 section 5.1: L1/L2 are the phases
// on L1/L2 without a tracking mode; C1 is the C/A code, P1/P2 the P(Y) codes, C2 the L2C code]:
// on band 1 C1, else P1 (the phase of a C/A receiver is C/A-tracked); on band 2 P2, else C2
// (a receiver with both tracks the L2 phase semi-codelessly, the P(Y) signal, as the GEONET
// Trimbles); on other bands Cn. The signal takes the code's attribute ('C' or 'P', ObsCode's
// reading of RINEX 2 codes): "L1" with C1 is G1C, "L2" with P2 is G2P. No code present: null.
struct Rinex2Code {
  const ObsValue* value = nullptr;
  char attribute = ' ';
};
Rinex2Code rinex2_code(const ObsHeader& header, const ObsEpoch& e, const SatelliteObservations& so, char band) {
  const std::string order = band == '1' ? "CP" : band == '2' ? "PC" : "C";
  for (const char kind : order) {
    const std::string text = kind == 'C' ? std::string{'C', band} : std::string{'P', band};
    const ObsValue* v = e.value(so, header.code_index(so.sat.system, text));
    if (v != nullptr && v->present()) return {v, kind};
  }
  return {};
}

// One antenna's observations at true reception instant `reception` and position `x` (ECEF, m),
// elevations above the local level of `up` (unit, ECEF). With `troposphere`, each carries the
// Saastamoinen delay (atmosphere.hpp) at the antenna's own latitude and height, for the
// elevation above its own local level: over 3 km the two ends' elevations differ by 0.03
// degrees, which at 15 degrees changes the 9 m slant delay by about 2 cm.
AntennaObservations antenna_observations(const ObsHeader& header, const ObsEpoch& e, const EphemerisStore& store,
                                         const BaselineFilterOptions& options, const Time& reception,
                                         const Eigen::Vector3d& x, const Eigen::Vector3d& up, bool troposphere) {
  AntennaObservations out;
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(x);
  const Eigen::Vector3d own_up = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad).row(2).transpose();
  for (const SatelliteObservations& so : e.satellites) {
    if (!options.systems[static_cast<std::size_t>(system_index(so.sat.system))]) continue;
    const auto& codes = header.codes_of(so.sat.system);
    std::optional<LightTime> lt;
    Ephemeris eph;
    bool tried = false;
    for (int ci = 0; ci < static_cast<int>(codes.size()); ++ci) {
      const ObsCode& code = codes[static_cast<std::size_t>(ci)];
      if (code.type != 'L') continue;
      SignalId sig{so.sat.system, code.band, code.attribute};
      if (code.attribute != ' ' && !signal_selected(options, sig)) continue;
      const ObsValue* phase = e.value(so, ci);
      if (phase == nullptr || !phase->present()) continue;
      // GLONASS's G1 and G2 carriers follow the satellite's frequency number k, in its ephemeris.
      std::optional<double> f = carrier_frequency_hz(so.sat.system, code.band);
      if (!f && so.sat.system != System::glonass) continue;
      if (!tried) {
        tried = true;
        eph = store.select(so.sat, code.band, reception);
        if (eph) lt = solve_light_time(eph, reception, x);
      }
      if (!lt) break;
      if (!f && eph.glonass != nullptr) f = carrier_frequency_hz(so.sat.system, code.band, eph.glonass->frequency_number);
      if (!f) continue;
      const Eigen::Vector3d unit = (lt->position_m - x) / lt->range_m;
      const double el = std::asin(std::clamp(unit.dot(up), -1.0, 1.0));
      if (el < options.elevation_mask_rad) break;
      UndifferencedObservation o;
      o.sat = so.sat;
      o.wavelength_m = constants::kSpeedOfLight / *f;
      const ObsValue* c = nullptr;
      const ObsValue* dop = nullptr;
      if (code.attribute != ' ') {  // RINEX 3: the code and Doppler of the same signal
        const std::string suffix{code.band, code.attribute};
        c = e.value(so, header.code_index(so.sat.system, "C" + suffix));
        dop = e.value(so, header.code_index(so.sat.system, "D" + suffix));
      } else {  // RINEX 2 "L1", "L2": rinex2_code() pairs the code, Dn the Doppler
        const Rinex2Code r2 = rinex2_code(header, e, so, code.band);
        c = r2.value;
        sig.attribute = r2.attribute;
        if (!signal_selected(options, sig)) continue;
        dop = e.value(so, header.code_index(so.sat.system, std::string{'D', code.band}));
      }
      if (c == nullptr || !c->present()) continue;  // a phase needs its code to start its ambiguity
      o.signal = sig;  // RINEX 2: with the attribute of the code it pairs with (G1C, G2P)
      o.code_m = c->value;
      o.doppler_hz = dop ? dop->value : std::numeric_limits<double>::quiet_NaN();
      o.phase_cycles = phase->value;
      o.lli = phase->lli;
      o.elevation_rad = el;
      o.range_m = lt->range_m;
      if (troposphere)
        o.delay_m = saastamoinen_delay_m(g.lat_rad, g.height_m, std::asin(std::clamp(unit.dot(own_up), -1.0, 1.0)));
      o.unit_ecef = unit;
      out.observations.push_back(o);
    }
  }
  return out;
}

}  // namespace

BaselineRun process_baselines(const std::vector<std::string>& obs, const std::vector<std::string>& nav_files,
                              const BaselineFilterOptions& options, const ObservationProgress& progress) {
  if (obs.size() < 2) throw InputError("baselines: at least two observation files are needed");
  if (nav_files.empty()) throw InputError("baselines: no navigation file");
  NavData nav = read_rinex_nav(nav_files[0]);
  for (std::size_t i = 1; i < nav_files.size(); ++i) merge_nav(nav, read_rinex_nav(nav_files[i]));
  const EphemerisStore store(nav);
  // The single-point solutions (antenna 1's position, every receiver's clock) from the systems
  // and above the mask the baselines use, as RTKLIB's navsys and elmask apply to both.
  SppOptions spp_options;
  spp_options.systems = options.systems;
  spp_options.elevation_mask_rad = options.elevation_mask_rad;
  const SinglePointPositioning spp(store, spp_options);
  const int n = static_cast<int>(obs.size());
  BaselineFilter filter(n, options);
  std::vector<RinexObsReader> readers;
  for (const auto& path : obs) readers.push_back(RinexObsReader::open(path));
  std::uint64_t bytes_total = 0;
  if (progress) {
    for (const auto& path : obs) {
      std::error_code ec;
      const auto size = std::filesystem::file_size(path, ec);
      bytes_total += ec ? 0 : size;
    }
  }
  const auto report_progress = [&] {
    if (!progress) return;
    std::uint64_t bytes_read = 0;
    for (const RinexObsReader& r : readers) bytes_read += r.bytes_read();
    progress(bytes_read, bytes_total);
  };

  BaselineRun run;
  auto& counts = run.counts;
  counts.observation_epochs.assign(obs.size(), 0);
  counts.event_epochs.assign(obs.size(), 0);
  counts.without_antenna1_partner.assign(obs.size() - 1, 0);
  counts.antenna1_without_partner.assign(obs.size() - 1, 0);
  counts.no_position.assign(obs.size() - 1, 0);
  counts.unused.assign(obs.size(), {});

  std::vector<ObsEpoch> epochs(obs.size());
  std::vector<bool> pending(obs.size(), false);
  for (int a = 1; a < n; ++a)
    pending[static_cast<std::size_t>(a)] = next_observations(readers[static_cast<std::size_t>(a)], epochs[static_cast<std::size_t>(a)],
                                                             counts.observation_epochs[static_cast<std::size_t>(a)],
                                                             counts.event_epochs[static_cast<std::size_t>(a)],
                                                             counts.unused[static_cast<std::size_t>(a)]);
  std::vector<std::optional<Eigen::Vector3d>> last_position(obs.size());
  std::size_t mean_count = 0;
  std::optional<bool> troposphere;  // decided at the first epoch with every position
  while (next_observations(readers[0], epochs[0], counts.observation_epochs[0], counts.event_epochs[0], counts.unused[0])) {
    const Time t1 = epochs[0].time;
    std::vector<bool> paired(obs.size(), false);
    for (int a = 1; a < n; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      while (pending[ua] && seconds_between(epochs[ua].time, t1) < -options.pairing_tolerance_s) {
        ++counts.without_antenna1_partner[ua - 1];
        counts.unused[ua].add(kNoAntenna1Partner, epochs[ua].line);
        pending[ua] = next_observations(readers[ua], epochs[ua], counts.observation_epochs[ua], counts.event_epochs[ua], counts.unused[ua]);
      }
      if (pending[ua] && std::abs(seconds_between(epochs[ua].time, t1)) <= options.pairing_tolerance_s) {
        paired[ua] = true;
      } else {
        ++counts.antenna1_without_partner[ua - 1];
      }
    }
    // Single-point solutions: antenna 1's position and every receiver's clock.
    std::vector<std::optional<SppSolution>> sol(obs.size());
    const SppSolution s1 = spp.solve(readers[0].header(), epochs[0], last_position[0]);
    if (s1.valid) {
      sol[0] = s1;
      last_position[0] = s1.position_ecef_m;
    }
    for (int a = 1; a < n; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      if (!paired[ua]) continue;
      const SppSolution sa = spp.solve(readers[ua].header(), epochs[ua], last_position[ua]);
      if (sa.valid) {
        sol[ua] = sa;
        last_position[ua] = sa.position_ecef_m;
      } else if (s1.valid) {
        ++counts.no_position[ua - 1];
        counts.unused[ua].add(kNoPosition, epochs[ua].line);
      }
    }
    if (!s1.valid) {
      ++counts.no_position_antenna1;
      counts.unused[0].add(kNoPosition, epochs[0].line);
      for (int a = 1; a < n; ++a)
        if (paired[static_cast<std::size_t>(a)])
          counts.unused[static_cast<std::size_t>(a)].add(kNoAntenna1Position, epochs[static_cast<std::size_t>(a)].line);
    } else {
      const Eigen::Vector3d x1 = s1.position_ecef_m;
      run.antenna1_mean_ecef_m += x1;
      ++mean_count;
      const geodesy::Geodetic g = geodesy::geodetic_from_ecef(x1);
      const Eigen::Vector3d up = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad).row(2).transpose();
      std::vector<AntennaObservations> ants(obs.size());
      std::vector<Eigen::Vector3d> initial(obs.size() - 1, Eigen::Vector3d::Zero());
      bool every_position = true;
      double longest = 0.0;
      for (int a = 1; a < n; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        if (last_position[ua]) initial[ua - 1] = *last_position[ua] - x1;
        every_position = every_position && sol[ua].has_value();
        longest = std::max(longest, initial[ua - 1].norm());
      }
      if (!troposphere && every_position) troposphere = longest >= options.atmosphere_min_length_m;
      run.troposphere = troposphere.value_or(false);
      ants[0] = antenna_observations(readers[0].header(), epochs[0], store, options, s1.time, x1, up, run.troposphere);
      for (int a = 1; a < n; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        if (!sol[ua]) continue;
        const Eigen::Vector3d b = filter.predicted_baseline(a).value_or(initial[ua - 1]);
        ants[ua] = antenna_observations(readers[ua].header(), epochs[ua], store, options, sol[ua]->time, x1 + b, up,
                                        run.troposphere);
      }
      BaselineEpoch& solved = run.epochs.emplace_back(filter.update(t1, ants, initial));
      solved.antenna1_ecef_m = x1;
      solved.lines.assign(obs.size(), 0);
      solved.lines[0] = epochs[0].line;
      for (int a = 1; a < n; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        if (solved.present[ua - 1]) {
          solved.lines[ua] = epochs[ua].line;
        } else if (sol[ua]) {
          counts.unused[ua].add(kNoUsableObservation, epochs[ua].line);
        }
      }
      ++counts.processed;
    }
    for (int a = 1; a < n; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      if (paired[ua])
        pending[ua] = next_observations(readers[ua], epochs[ua], counts.observation_epochs[ua], counts.event_epochs[ua], counts.unused[ua]);
    }
    report_progress();
  }
  for (int a = 1; a < n; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    while (pending[ua]) {
      ++counts.without_antenna1_partner[ua - 1];
      counts.unused[ua].add(kNoAntenna1Partner, epochs[ua].line);
      pending[ua] = next_observations(readers[ua], epochs[ua], counts.observation_epochs[ua], counts.event_epochs[ua], counts.unused[ua]);
    }
  }
  report_progress();  // the other antennas' epochs after antenna 1's last
  if (mean_count > 0) run.antenna1_mean_ecef_m /= static_cast<double>(mean_count);
  counts.slips = filter.slips();
  for (const RinexObsReader& r : readers) counts.reports.push_back(r.stats().report);
  return run;
}

}  // namespace attcal::gnss
