// SPDX-License-Identifier: MIT
#include "attcal/gnss/observation.hpp"

namespace attcal::gnss {
namespace {

bool is_band(char c) { return c >= '0' && c <= '9'; }
bool is_attribute(char c) { return c >= 'A' && c <= 'Z'; }

}  // namespace

bool ObsCode::parse(std::string_view text, ObsCode& out, bool rinex3) {
  if (rinex3 && text.size() == 2 && text[0] == 'X' && is_band(text[1])) {  // channel numbers "X1 "
    out = {std::string(text), 'X', text[1], ' '};
    return true;
  }
  if (rinex3) {  // "tna"
    if (text.size() != 3) return false;
    const char t = text[0];
    if ((t != 'C' && t != 'L' && t != 'D' && t != 'S' && t != 'X') || !is_band(text[1]) || !is_attribute(text[2])) {
      return false;
    }
    out = {std::string(text), t, text[1], text[2]};
    return true;
  }
  if (text.size() == 2) {  // RINEX 2 "tn"
    const char t = text[0];
    if (!is_band(text[1])) return false;
    switch (t) {
      case 'C': out = {std::string(text), 'C', text[1], 'C'}; return true;
      case 'P': out = {std::string(text), 'C', text[1], 'P'}; return true;
      case 'L':
      case 'D':
      case 'S':
      case 'T': out = {std::string(text), t, text[1], ' '}; return true;
      default: return false;
    }
  }
  return false;
}

int ObsHeader::code_index(System s, std::string_view code) const {
  const auto& list = codes_of(s);
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].text == code) return static_cast<int>(i);
  }
  return -1;
}

void ObsEpoch::clear() {
  time = Time();
  has_time = true;
  flag = EpochFlag::ok;
  receiver_clock_offset_s = std::numeric_limits<double>::quiet_NaN();
  satellites.clear();
  values.clear();
  header_records.clear();
  line = 0;
}

}  // namespace attcal::gnss
