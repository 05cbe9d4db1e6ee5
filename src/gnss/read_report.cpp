// SPDX-License-Identifier: MIT
#include "attcal/gnss/read_report.hpp"

namespace attcal::gnss {

void ReadReport::add(const std::string& source, std::size_t line, std::string_view reason, std::string_view detail) {
  rejected.add(reason, line);
  if (messages.size() < kMaxMessages) {
    std::string m = source + ":" + std::to_string(line) + ": " + std::string(reason);
    if (!detail.empty()) m += ": " + std::string(detail);
    messages.push_back(std::move(m));
  }
}

}  // namespace attcal::gnss
