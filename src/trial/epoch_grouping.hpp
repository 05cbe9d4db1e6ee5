// SPDX-License-Identifier: MIT
#pragma once
// The rule of epoch assembly (epoch_assembly.hpp), for records fed one at a time in time order
// (ties: antenna order, then file order): an epoch opens at the earliest unassigned record and
// takes every antenna's record within max_time_offset_s of it; a second record of the same
// antenna inside one epoch is counted as a duplicate. The whole-log assembly (assemble_epochs)
// and the streamed run share it; Slot is what an epoch keeps of a record (a pointer or a copy).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "attcal/core/tally.hpp"

namespace attcal::trial::detail {

inline constexpr std::string_view kDuplicateEpoch = "duplicate epoch";

template <typename Slot>
class EpochGrouping {
 public:
  EpochGrouping(std::size_t antennas, double max_time_offset_s)
      : window_ns_(static_cast<std::int64_t>(std::llround(max_time_offset_s * 1e9))),
        slots_(antennas),
        filled_(antennas, false),
        duplicates_(antennas) {}

  /// The next record (antenna index, time in ns, source line); when it lies beyond the open
  /// epoch, that epoch is first handed to close(open_ns, slots, filled).
  template <typename Close>
  void add(std::size_t antenna, std::int64_t ns, std::size_t line, Slot slot, Close&& close) {
    if (open_ && ns - open_ns_ > window_ns_) flush(close);
    if (!open_) {
      open_ = true;
      open_ns_ = ns;
    }
    if (filled_[antenna]) {
      duplicates_[antenna].add(kDuplicateEpoch, line);
    } else {
      slots_[antenna] = std::move(slot);
      filled_[antenna] = true;
    }
  }

  /// After the last record: closes the open epoch, if any.
  template <typename Close>
  void finish(Close&& close) {
    if (open_) flush(close);
  }

  /// Per antenna: its records that fell into an epoch it already had a record in.
  std::vector<RejectionTally>& duplicates() { return duplicates_; }

 private:
  template <typename Close>
  void flush(Close& close) {
    close(open_ns_, slots_, filled_);
    filled_.assign(filled_.size(), false);
    open_ = false;
  }

  std::int64_t window_ns_;
  bool open_ = false;
  std::int64_t open_ns_ = 0;
  std::vector<Slot> slots_;
  std::vector<bool> filled_;
  std::vector<RejectionTally> duplicates_;
};

}  // namespace attcal::trial::detail
