// SPDX-License-Identifier: MIT
#include "attcal/core/tally.hpp"

namespace attcal {

void RejectionTally::add(std::string_view reason, std::size_t where) {
  auto it = reasons_.find(reason);
  if (it == reasons_.end()) it = reasons_.emplace(std::string(reason), Reason{}).first;
  ++it->second.count;
  if (where != 0 && it->second.examples.size() < kExamplesPerReason) it->second.examples.push_back(where);
  ++total_;
}

void RejectionTally::merge(const RejectionTally& other) {
  for (const auto& [reason, r] : other.reasons_) {
    auto it = reasons_.find(reason);
    if (it == reasons_.end()) it = reasons_.emplace(reason, Reason{}).first;
    it->second.count += r.count;
    for (std::size_t e : r.examples) {
      if (it->second.examples.size() < kExamplesPerReason) it->second.examples.push_back(e);
    }
  }
  total_ += other.total_;
}

void RejectionTally::merge(const RejectionTally& other, std::span<const std::size_t> number_of) {
  for (const auto& [reason, r] : other.reasons_) {
    for (std::size_t e : r.examples) add(reason, e >= 1 && e <= number_of.size() ? number_of[e - 1] : 0);
    for (std::size_t i = r.examples.size(); i < r.count; ++i) add(reason);
  }
}

std::size_t RejectionTally::count(std::string_view reason) const {
  const auto it = reasons_.find(reason);
  return it == reasons_.end() ? 0 : it->second.count;
}

}  // namespace attcal
