// SPDX-License-Identifier: MIT
#pragma once
// The state of a RINEX observation reader: the line source, the header, the counts. The epoch
// layouts of RINEX 3 (rinex3_epochs.cpp) and RINEX 2 (rinex2_epochs.cpp) are read by
// next_v3() and next_v2(); what they share is here.

#include <memory>
#include <string>
#include <string_view>

#include "attcal/gnss/rinex_obs_reader.hpp"
#include "line_source.hpp"
#include "obs_header_parser.hpp"

namespace attcal::gnss::detail {

class ObsReaderImpl {
 public:
  ObsReaderImpl(std::unique_ptr<LineSource> lines, std::string source);

  bool next(ObsEpoch& epoch) { return header_.version >= 3.0 ? next_v3(epoch) : next_v2(epoch); }
  /// Bytes of the text read so far.
  std::uint64_t bytes_read() const { return lines_->bytes_consumed(); }

  ObsHeader header_;
  std::string source_;
  ObsReadStats stats_;

 private:
  bool next_v3(ObsEpoch& epoch);
  bool next_v2(ObsEpoch& epoch);
  bool read_line(std::string_view& line);
  void reject(std::size_t line, std::string_view reason, std::string_view detail = {}) {
    stats_.report.add(source_, line, reason, detail);
  }
  /// Reads the n header records that follow an event epoch into it, updating the header.
  /// False when the file ends first (the epoch is then dropped as truncated).
  bool read_event_records(ObsEpoch& epoch, int n);
  /// Reads the 16-column observation fields of a record (from column `from` of `line`) into
  /// values[first + k0 ...], at most `count` of them; false (with *what set) when one is bad.
  bool read_fields(std::string_view line, std::size_t from, std::size_t count, ObsValue* out, std::string& what) const;
  /// The epoch is complete: counts it.
  void deliver(const ObsEpoch& epoch);
  /// The file ended inside the epoch that began at `line`.
  void truncated(std::size_t line);

  std::unique_ptr<LineSource> lines_;
  ObsHeaderParser parser_;
};

/// Calendar fields of an epoch line into a GPST time on the header's time system; false when
/// they are not a valid date and time.
bool epoch_time(int year, int month, int day, int hour, int minute, std::int64_t second_ns, TimeSystem ts, Time& out);

}  // namespace attcal::gnss::detail
