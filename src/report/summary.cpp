// SPDX-License-Identifier: MIT
#include "attcal/report/summary.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>

namespace attcal::report {

nlohmann::json counts_json(const RejectionTally& tally) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [reason, r] : tally.reasons()) j[reason] = r.count;
  return j;
}

nlohmann::json detail_json(const RejectionTally& tally) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [reason, r] : tally.reasons()) j[reason] = {{"count", r.count}, {"first", r.examples}};
  return j;
}

nlohmann::json epochs_json(const EpochAccount& a) {
  nlohmann::json j = {{"gnss", a.gnss}, {"solved", a.solved}};
  if (a.compared) j["compared"] = *a.compared;
  j["rejected"] = counts_json(a.rejected);
  j["rejected_first"] = detail_json(a.rejected);
  j["excluded_antennas"] = counts_json(a.excluded_antennas);
  j["global_test_failed"] = a.global_test_failed;
  return j;
}

nlohmann::json input_json(const InputAccount& a) {
  nlohmann::json j = {{"role", a.role}, {"file", a.file}, {"read", a.lines}, {"used", a.used},
                      {"rejected", counts_json(a.rejected)}, {"rejected_first", detail_json(a.rejected)}};
  if (a.variances_floored > 0) j["variances_floored"] = a.variances_floored;
  if (a.unchecked > 0) j["unchecked"] = a.unchecked;
  return j;
}

namespace {

void reasons_markdown(const RejectionTally& tally, const char* where, fmt::memory_buffer& out) {
  for (const auto& [reason, r] : tally.reasons()) {
    fmt::format_to(std::back_inserter(out), "  - {} × {}", r.count, reason);
    if (!r.examples.empty()) {
      fmt::format_to(std::back_inserter(out), " ({} {}{})", where, fmt::join(r.examples, ", "),
                     r.count > r.examples.size() ? ", ..." : "");
    }
    fmt::format_to(std::back_inserter(out), "\n");
  }
}

}  // namespace

std::string reasons_markdown(const RejectionTally& tally, const char* where) {
  fmt::memory_buffer out;
  reasons_markdown(tally, where, out);
  return fmt::to_string(out);
}

std::string accounting_markdown(const EpochAccount& e, std::span<const InputAccount> inputs) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## Accounting\n\n");
  fmt::format_to(o, "- GNSS epochs: {}; attitude solved: {}", e.gnss, e.solved);
  if (e.compared) fmt::format_to(o, "; compared with the sensor: {}", *e.compared);
  fmt::format_to(o, "; without a result: {}\n", e.rejected.total());
  reasons_markdown(e.rejected, "epochs", out);
  if (e.excluded_antennas.total() > 0) {
    fmt::format_to(o, "- solved after excluding an antenna rejected by data snooping: {}\n", e.excluded_antennas.total());
    reasons_markdown(e.excluded_antennas, "epochs", out);
  }
  if (e.global_test_failed > 0) {
    fmt::format_to(o, "- solved epochs failing the global chi-square test: {}\n", e.global_test_failed);
  }
  for (const InputAccount& a : inputs) {
    fmt::format_to(o, "- {} `{}`: {} lines read, {} used, {} rejected\n", a.role, a.file, a.lines, a.used,
                   a.rejected.total());
    reasons_markdown(a.rejected, "lines", out);
    if (a.variances_floored > 0) fmt::format_to(o, "  - {} records with a variance raised to the floor\n", a.variances_floored);
    if (a.unchecked > 0) fmt::format_to(o, "  - {} sentences without a checksum (accepted)\n", a.unchecked);
  }
  fmt::format_to(o, "\n");
  return fmt::to_string(out);
}

}  // namespace attcal::report
