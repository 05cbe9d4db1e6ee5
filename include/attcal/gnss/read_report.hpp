// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What a RINEX reader did not use, and why: each malformed record is skipped, counted under
/// its reason with its line number (core/tally.hpp), and described in a message
/// "file:line: what is wrong" (the first kMaxMessages of them). Nothing is dropped silently.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/core/tally.hpp"

namespace attcal::gnss {

struct ReadReport {
  static constexpr std::size_t kMaxMessages = 100;

  RejectionTally rejected;            ///< skipped records by reason, with their first lines
  std::vector<std::string> messages;  ///< "file:line: reason: detail", the first kMaxMessages
  /// Lines skipped while looking for the next record after a malformed one (their record is
  /// counted once in `rejected`).
  std::size_t skipped_lines = 0;

  /// Counts one skipped record.
  void add(const std::string& source, std::size_t line, std::string_view reason, std::string_view detail = {});
};

}  // namespace attcal::gnss
