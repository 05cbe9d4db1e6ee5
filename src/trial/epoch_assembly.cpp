// SPDX-License-Identifier: MIT
#include "attcal/trial/epoch_assembly.hpp"

#include <algorithm>
#include <cmath>

namespace attcal::trial {

AssembledEpochs assemble_epochs(std::span<const io::PositionLog> logs, double max_time_offset_s) {
  struct Entry {
    std::int64_t ns;
    std::size_t antenna;
    const io::PositionRecord* record;
  };
  std::vector<Entry> entries;
  std::size_t total = 0;
  for (const io::PositionLog& log : logs) total += log.records.size();
  entries.reserve(total);
  for (std::size_t a = 0; a < logs.size(); ++a) {
    for (const io::PositionRecord& r : logs[a].records) entries.push_back({r.time.ns(), a, &r});
  }
  // Stable: equal times keep antenna and file order, so "first" is well defined.
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) { return x.ns < y.ns; });

  AssembledEpochs out;
  out.duplicates.resize(logs.size());
  const auto window_ns = static_cast<std::int64_t>(std::llround(max_time_offset_s * 1e9));
  for (std::size_t i = 0; i < entries.size();) {
    GnssEpoch epoch;
    epoch.antenna.assign(logs.size(), nullptr);
    const std::int64_t open_ns = entries[i].ns;
    for (; i < entries.size() && entries[i].ns - open_ns <= window_ns; ++i) {
      const Entry& e = entries[i];
      if (epoch.antenna[e.antenna] != nullptr) {
        out.duplicates[e.antenna].add("duplicate epoch", e.record->line);
      } else {
        epoch.antenna[e.antenna] = e.record;
      }
    }
    epoch.time = epoch.antenna[0] != nullptr ? epoch.antenna[0]->time : Time(open_ns, TimeScale::gpst);
    out.epochs.push_back(std::move(epoch));
  }
  return out;
}

}  // namespace attcal::trial
