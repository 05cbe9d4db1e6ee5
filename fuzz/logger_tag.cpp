// SPDX-License-Identifier: MIT
// Logger time tags (src/io/logger_tag.hpp) on every line, for NMEA ('$') and TSS1 (':') records,
// on one reader as a log is read (its date cache carried from line to line). Checked: the record
// is the rest of the line from the first token starting with the marker (or the whole line); a
// tag is good or bad, not both; a tag's year is within the years a Time represents; and a fresh
// reader, without the cache, splits every line the same.
#include "fuzz_support.hpp"
#include "io/logger_tag.hpp"

namespace {

using namespace attcal;

void check_split(io::detail::LoggerTagReader& shared, std::string_view line, char marker, TimeScale scale) {
  const io::detail::TaggedLine t = shared.split(line, marker);
  fuzz::check(t.record.data() >= line.data() && t.record.data() + t.record.size() == line.data() + line.size(),
              "the record is the end of the line");
  fuzz::check(t.record.size() == line.size() || (!t.record.empty() && t.record.front() == marker),
              "the record starts with the marker");
  fuzz::check(!(t.has_tag && t.bad_tag), "a tag is good or bad");
  if (t.has_tag) {
    const int year = t.tag.calendar().year;
    // 23:59:60 on the last day of kMaxYear reads as the first second of the next year.
    fuzz::check(year >= Time::kMinYear && year <= Time::kMaxYear + 1, "a tag's year is one a Time represents");
    fuzz::check(t.tag.scale() == scale, "a tag is on the reader's scale");
  }
  io::detail::LoggerTagReader fresh(scale);
  const io::detail::TaggedLine f = fresh.split(line, marker);
  fuzz::check(f.record.data() == t.record.data() && f.record.size() == t.record.size() && f.has_tag == t.has_tag &&
                  f.bad_tag == t.bad_tag && (!f.has_tag || f.tag == t.tag),
              "the date cache does not change a split");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::detail::LoggerTagReader nmea(TimeScale::utc);
  io::detail::LoggerTagReader tss1(TimeScale::gpst);
  io::LineCursor cursor(fuzz::as_text(data, size));
  std::string_view line;
  while (cursor.next(line)) {
    check_split(nmea, line, '$', TimeScale::utc);
    check_split(tss1, line, ':', TimeScale::gpst);
  }
  return 0;
}
