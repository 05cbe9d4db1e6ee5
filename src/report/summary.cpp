// SPDX-License-Identifier: MIT
#include "attcal/report/summary.hpp"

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

}  // namespace attcal::report
