// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// summary.json (design.md, a contract): the accounting of epochs and input lines, and later
/// the comparison. This module renders; the numbers come from the run.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "attcal/core/tally.hpp"

namespace attcal::report {

/// Where every GNSS epoch went: gnss == solved + rejected.total() for an attitude run;
/// gnss == compared + rejected.total() for a full run (solved epochs without a sensor value are
/// then counted under their alignment reason).
struct EpochAccount {
  std::size_t gnss = 0;
  std::size_t solved = 0;
  std::optional<std::size_t> compared;  ///< only in a run with a sensor
  RejectionTally rejected;
  RejectionTally excluded_antennas;     ///< solved epochs that lost an antenna to data snooping
  std::size_t global_test_failed = 0;
};

/// Where every line of one input file went: lines == used + rejected.total().
struct InputAccount {
  std::string role;  ///< "positions A1", "sensor"
  std::string file;
  std::size_t lines = 0;
  std::size_t used = 0;
  RejectionTally rejected;
  std::size_t variances_floored = 0;  ///< position files: records with a floored variance
  std::size_t unchecked = 0;          ///< sensor logs: sentences without checksum
};

/// {"reason": count, ...}
nlohmann::json counts_json(const RejectionTally& tally);
/// {"reason": {"count": n, "first": [line, ...]}, ...}
nlohmann::json detail_json(const RejectionTally& tally);

nlohmann::json epochs_json(const EpochAccount& account);
nlohmann::json input_json(const InputAccount& account);

/// A Markdown list item per reason, "  - n × reason (where 3, 17, ...)", `where` naming the
/// examples ("lines", "epochs").
std::string reasons_markdown(const RejectionTally& tally, const char* where);

/// The accounting as Markdown: where every epoch and every input line went, with the first line
/// numbers (or epoch numbers) of each reason.
std::string accounting_markdown(const EpochAccount& epochs, std::span<const InputAccount> inputs);

}  // namespace attcal::report
