// SPDX-License-Identifier: MIT
#include "attcal/gnss/obs_summary.hpp"

#include <algorithm>
#include <map>

namespace attcal::gnss {

ObsSummary summarize_observations(RinexObsReader& reader) {
  ObsSummary s;
  std::map<std::int64_t, std::size_t> spacing;  // ns -> count
  std::vector<Time> times;
  ObsEpoch e;
  bool first_epoch = true;
  while (reader.next(e)) {
    if (e.flag == EpochFlag::cycle_slip) s.slip_records += e.satellites.size();
    if (!e.has_observations()) continue;
    if (s.last) ++spacing[e.time.ns() - s.last->ns()];
    if (!s.first) s.first = e.time;
    s.last = e.time;
    times.push_back(e.time);
    const std::size_t n = e.satellites.size();
    s.min_satellites = first_epoch ? n : std::min(s.min_satellites, n);
    s.max_satellites = std::max(s.max_satellites, n);
    first_epoch = false;
    const ObsHeader& h = reader.header();
    for (const SatelliteObservations& so : e.satellites) {
      SystemSummary& sys = s.systems[static_cast<std::size_t>(system_index(so.sat.system))];
      sys.satellites.insert(so.sat.prn);
      ++sys.records;
      const auto& codes = h.codes_of(so.sat.system);
      if (sys.signals.size() < codes.size()) {
        for (std::size_t k = sys.signals.size(); k < codes.size(); ++k) sys.signals.push_back({codes[k].text, 0, 0});
      }
      for (std::uint32_t k = 0; k < so.count && k < sys.signals.size(); ++k) {
        const ObsValue& v = e.values[so.first + k];
        if (!v.present()) continue;
        ++sys.signals[k].values;
        if (codes[k].type == 'L' && (v.lli & 1) != 0) {
          ++sys.signals[k].lli_slips;
          ++s.lli_slips;
        }
      }
    }
  }
  s.header = reader.header();
  s.stats = reader.stats();
  s.interval_from_header = s.header.interval_s > 0.0;
  if (s.interval_from_header) {
    s.interval_s = s.header.interval_s;
  } else if (!spacing.empty()) {
    const auto most = std::max_element(spacing.begin(), spacing.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    s.interval_s = static_cast<double>(most->first) * 1e-9;
  }
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (s.interval_s > 0.0 && seconds_between(times[i], times[i - 1]) > 1.5 * s.interval_s) {
      s.gaps.push_back({times[i - 1], times[i]});
    }
  }
  return s;
}

}  // namespace attcal::gnss
