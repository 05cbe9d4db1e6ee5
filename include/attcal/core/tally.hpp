// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Accounting of what was not used: every rejected input line or epoch is counted under its
/// reason, with the first few line numbers (or epoch indices) kept for the report. Nothing is
/// dropped silently.

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace attcal {

class RejectionTally {
 public:
  /// How many locations are kept per reason for the report.
  static constexpr std::size_t kExamplesPerReason = 10;

  struct Reason {
    std::size_t count = 0;
    std::vector<std::size_t> examples;  ///< first line numbers (1-based), or epoch indices
  };

  /// Counts one rejection; `where` is a 1-based line number, or 0 when there is none.
  void add(std::string_view reason, std::size_t where = 0);
  /// Adds every count of another tally.
  void merge(const RejectionTally& other);
  /// merge(), with each example e of `other` (1-based) turned into number_of[e - 1]: an
  /// index into a subset renumbered as the whole's epoch number or line. Examples beyond
  /// number_of are counted without a location.
  void merge(const RejectionTally& other, std::span<const std::size_t> number_of);

  std::size_t total() const { return total_; }
  std::size_t count(std::string_view reason) const;
  const std::map<std::string, Reason, std::less<>>& reasons() const { return reasons_; }

 private:
  std::map<std::string, Reason, std::less<>> reasons_;
  std::size_t total_ = 0;
};

}  // namespace attcal
