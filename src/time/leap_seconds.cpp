// SPDX-License-Identifier: MIT
#include "attcal/time/leap_seconds.hpp"

#include <charconv>
#include <string>

#include "attcal/core/error.hpp"
#include "leap_seconds_data.hpp"

namespace attcal {

LeapSecondTable LeapSecondTable::parse(std::string_view text, const std::string& source) {
  LeapSecondTable table;
  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) continue;
    line = line.substr(first);
    const auto gap = line.find_first_of(" \t");
    if (gap == std::string_view::npos) throw InputError(source, line_no, "expected \"YYYY-MM-DD seconds\"");
    Time date;
    if (!parse_iso(line.substr(0, gap), TimeScale::utc, date)) {
      throw InputError(source, line_no, "bad date '" + std::string(line.substr(0, gap)) + "'");
    }
    std::string_view rest = line.substr(gap);
    rest.remove_prefix(std::min(rest.find_first_not_of(" \t"), rest.size()));
    while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
    int seconds = 0;
    auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), seconds);
    if (ec != std::errc{} || p != rest.data() + rest.size()) {
      throw InputError(source, line_no, "bad leap-second count '" + std::string(rest) + "'");
    }
    if (!table.entries_.empty() && !earlier(table.entries_.back().utc_effective, date)) {
      throw InputError(source, line_no, "dates must increase");
    }
    table.entries_.push_back({date, seconds});
  }
  if (table.entries_.empty()) throw InputError(source, 0, "no leap-second entries");
  return table;
}

const LeapSecondTable& LeapSecondTable::builtin() {
  static const LeapSecondTable table = parse(detail::kLeapSecondsText, "data/leap_seconds.txt");
  return table;
}

int LeapSecondTable::gpst_minus_utc_s(const Time& t) const {
  int value = 0;
  for (const Entry& e : entries_) {
    const std::int64_t effective_ns =
        t.scale() == TimeScale::utc ? e.utc_effective.ns()
                                    : e.utc_effective.ns() + e.gpst_minus_utc_s * Time::kNsPerSecond;
    if (t.ns() < effective_ns) break;
    value = e.gpst_minus_utc_s;
  }
  return value;
}

Time to_gpst(const Time& t, const LeapSecondTable& table) {
  if (t.scale() == TimeScale::gpst) return t;
  return Time(t.ns() + table.gpst_minus_utc_s(t) * Time::kNsPerSecond, TimeScale::gpst);
}

Time to_utc(const Time& t, const LeapSecondTable& table) {
  if (t.scale() == TimeScale::utc) return t;
  return Time(t.ns() - table.gpst_minus_utc_s(t) * Time::kNsPerSecond, TimeScale::utc);
}

}  // namespace attcal
