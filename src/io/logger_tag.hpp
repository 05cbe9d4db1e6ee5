// SPDX-License-Identifier: MIT
#pragma once
// Logger time tags in front of logged sentences (FORMATS.md §4; examples/logger_timetagged.txt;
// shared/data/sensor-real/README.md). A line is
//   [label ...] [tag] [label ...] record
// separated by spaces or tabs, where the record starts at the first token that begins with the
// format's marker ('$' NMEA, ':' TSS1) and runs to the end of the line (TSS1 keeps its inner
// spaces), and the tag is one of
//   YYYY-MM-DDThh:mm:ss[.f...][Z]            OpenRVDAS, NCEI: "2014-08-01T00:00:00.814000Z"
//   YYYY-MM-DD hh:mm:ss[.f...][Z]
//   YYYY/MM/DD hh:mm:ss[.f...]               UNOLS dsLog, WHOI: "MRU 2013/07/23 20:00:02.077 POSMV"
// with any number of decimals. Other tokens are labels (logger or instrument names, counters)
// and are ignored; a token that starts like a date ("dddd-" or "dddd/") but is not a valid tag
// makes the tag bad.

#include <cstdint>
#include <string_view>

#include "attcal/time/time.hpp"

namespace attcal::io::detail {

struct TaggedLine {
  std::string_view record;  ///< the sentence or record (the whole line when no marker is found)
  bool has_tag = false;
  Time tag;                 ///< the logger's time, on the reader's scale
  bool bad_tag = false;     ///< a date-like token that is not a valid time tag
};

class LoggerTagReader {
 public:
  /// Tags are read on `scale` (the sensor's stamps' scale).
  explicit LoggerTagReader(TimeScale scale) : scale_(scale) {}

  /// Splits a line (without line end) into its tag and its record starting with `marker`.
  TaggedLine split(std::string_view line, char marker);

 private:
  bool parse_tag(std::string_view date, std::string_view clock, TaggedLine& out);
  bool day_start(std::string_view date, std::int64_t& ns);

  TimeScale scale_;
  // Nanoseconds of the start of the last date seen: consecutive lines share their date.
  char cached_date_[10] = {};
  std::int64_t cached_day_ns_ = 0;
  bool cache_valid_ = false;
};

}  // namespace attcal::io::detail
