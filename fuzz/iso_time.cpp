// SPDX-License-Identifier: MIT
// The ISO time parser (time.hpp parse_iso: "YYYY-MM-DD[Thh:mm:ss[.fff...]][Z]", a space for 'T'),
// each line of the input on both scales. An accepted text is checked against its own digits:
// formatting the time with nine decimals writes the same date, hour, minute, second and the
// fraction's first nine digits (zeros where the text has fewer); a leap second (ss = 60) is the
// time of ss = 59 plus one second.
#include "fuzz_support.hpp"

namespace {

using namespace attcal;

void check_iso(std::string_view s, TimeScale scale) {
  Time t;
  if (!parse_iso(s, scale, t)) return;
  fuzz::check(t.scale() == scale, "a parsed time is on the given scale");
  std::string_view text = s;
  if (!text.empty() && (text.back() == 'Z' || text.back() == 'z')) text.remove_suffix(1);
  std::string expected(text.substr(0, 19));
  if (expected.size() == 10) expected += "T00:00:00";
  fuzz::check(expected.size() == 19, "an accepted time has a date and, if any, a whole time of day");
  expected[10] = 'T';
  std::string fraction(text.size() > 20 ? text.substr(20, 9) : std::string_view{});
  fraction.resize(9, '0');
  expected += "." + fraction;
  if (expected.compare(17, 2, "60") == 0) {
    std::string before = std::string(s);
    before[17] = '5', before[18] = '9';
    Time t59;
    fuzz::check(parse_iso(before, scale, t59), "ss = 59 is accepted where 60 is");
    fuzz::check(t.ns() == t59.ns() + Time::kNsPerSecond, "a leap second is the second after ss = 59");
    return;
  }
  fuzz::check(format_iso(t, 9) == expected, "the time is the text's date and time of day");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::LineCursor cursor(fuzz::as_text(data, size));
  std::string_view line;
  while (cursor.next(line)) {
    check_iso(line, TimeScale::utc);
    check_iso(line, TimeScale::gpst);
  }
  return 0;
}
