// SPDX-License-Identifier: MIT
#include "attcal/trial/epoch_assembly.hpp"

#include <algorithm>
#include <cmath>

#include "epoch_grouping.hpp"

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
  detail::EpochGrouping<const io::PositionRecord*> grouping(logs.size(), max_time_offset_s);
  const auto close = [&](std::int64_t open_ns, const std::vector<const io::PositionRecord*>& slots,
                         const std::vector<bool>& filled) {
    GnssEpoch& epoch = out.epochs.emplace_back();
    epoch.antenna.assign(logs.size(), nullptr);
    for (std::size_t a = 0; a < logs.size(); ++a) {
      if (filled[a]) epoch.antenna[a] = slots[a];
    }
    epoch.time = epoch.antenna[0] != nullptr ? epoch.antenna[0]->time : Time(open_ns, TimeScale::gpst);
  };
  for (const Entry& e : entries) grouping.add(e.antenna, e.ns, e.record->line, e.record, close);
  grouping.finish(close);
  out.duplicates = std::move(grouping.duplicates());
  return out;
}

}  // namespace attcal::trial
