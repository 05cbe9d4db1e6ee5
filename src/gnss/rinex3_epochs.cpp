// SPDX-License-Identifier: MIT
// RINEX 3 epochs [RNX 3.04 section 5.3, Table A3]:
//   epoch line  A1,1X,I4,4(1X,I2.2),F11.7,2X,I1,I3,6X,F15.12
//               ">", year, month, day, hour, minute, second, flag, number of satellites (or of
//               special records), receiver clock offset (s, optional)
//   record      A1,I2.2, then per observation type F14.3,I1,I1 (value, LLI, SSI)
#include "obs_reader_impl.hpp"
#include "rinex_fields.hpp"

namespace attcal::gnss::detail {
namespace {

struct EpochLine {
  bool has_time = false;
  Time time;
  int flag = 0;
  int count = 0;
  double clock_s = std::numeric_limits<double>::quiet_NaN();
};

// False with `what` set when the line is not a valid epoch line.
bool parse_epoch_line(std::string_view line, TimeSystem ts, EpochLine& e, std::string& what) {
  if (line.size() < 35) {
    what = "shorter than the 35 columns of an epoch line";
    return false;
  }
  if (parse_int(column(line, 31, 1), e.flag) != Field::ok || e.flag < 0 || e.flag > 6) {
    what = "epoch flag '" + std::string(column(line, 31, 1)) + "' is not 0..6";
    return false;
  }
  if (parse_int(column(line, 32, 3), e.count) != Field::ok || e.count < 0) {
    what = "number of satellites '" + trimmed(column(line, 32, 3)) + "' is not a number";
    return false;
  }
  const std::string_view date = column(line, 2, 27);
  if (is_blank(date) && e.flag >= 2 && e.flag <= 5) {
    e.has_time = false;  // events may leave the epoch blank
  } else {
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    std::int64_t ns = 0;
    if (parse_int(column(line, 2, 4), y) != Field::ok || parse_int(column(line, 7, 2), mo) != Field::ok ||
        parse_int(column(line, 10, 2), d) != Field::ok || parse_int(column(line, 13, 2), h) != Field::ok ||
        parse_int(column(line, 16, 2), mi) != Field::ok || !parse_seconds_ns(column(line, 18, 11), ns) ||
        !epoch_time(y, mo, d, h, mi, ns, ts, e.time)) {
      what = "date and time '" + trimmed(date) + "' are not valid";
      return false;
    }
    e.has_time = true;
  }
  const std::string_view clock = column(line, 41, 15);
  double c = 0.0;
  switch (parse_fixed(clock, c)) {
    case Field::ok: e.clock_s = c; break;
    case Field::blank: break;
    case Field::bad: what = "receiver clock offset '" + trimmed(clock) + "' is not a number"; return false;
  }
  return true;
}

}  // namespace

bool ObsReaderImpl::next_v3(ObsEpoch& epoch) {
  std::string_view line;
  std::string what;
  while (read_line(line)) {
    const std::size_t number = lines_->number();
    if (is_blank(line)) {
      reject(number, "blank line");
      continue;
    }
    if (line[0] != '>') {
      reject(number, "line outside an epoch", "expected an epoch line beginning with '>'");
      // Skip to the next epoch line: the rest of this block is one problem.
      while (read_line(line)) {
        if (!line.empty() && line[0] == '>') {
          lines_->repeat();
          break;
        }
        ++stats_.report.skipped_lines;
      }
      continue;
    }
    EpochLine e;
    if (!parse_epoch_line(line, header_.time_system, e, what)) {
      reject(number, "malformed epoch line", what);
      while (read_line(line)) {
        if (!line.empty() && line[0] == '>') {
          lines_->repeat();
          break;
        }
        ++stats_.report.skipped_lines;
      }
      continue;
    }
    epoch.clear();
    epoch.line = number;
    epoch.has_time = e.has_time;
    epoch.time = e.time;
    epoch.flag = static_cast<EpochFlag>(e.flag);
    epoch.receiver_clock_offset_s = e.clock_s;

    if (e.flag >= 2 && e.flag <= 5) {
      if (!read_event_records(epoch, e.count) || (e.count > 0 && lines_->unterminated())) {
        truncated(number);
        return false;
      }
      deliver(epoch);
      return true;
    }

    bool complete = true;
    for (int i = 0; i < e.count; ++i) {
      if (!read_line(line)) {
        truncated(number);
        return false;
      }
      const std::size_t record_line = lines_->number();
      if (!line.empty() && line[0] == '>') {
        reject(number, "missing satellite records",
               "the epoch line announces " + std::to_string(e.count) + " satellites, " + std::to_string(i) +
                   " records follow; the epoch is dropped");
        lines_->repeat();
        complete = false;
        break;
      }
      SatelliteId sat;
      if (!parse_satellite(column(line, 0, 3), sat)) {
        reject(record_line, "malformed satellite record", "satellite '" + std::string(column(line, 0, 3)) + "'");
        continue;
      }
      const std::size_t ntypes = header_.codes_of(sat.system).size();
      if (ntypes == 0) {
        reject(record_line, "malformed satellite record",
               to_string(sat) + ": the header declares no observation types for its system");
        continue;
      }
      if (line.size() > 3 + 16 * ntypes && !is_blank(line.substr(3 + 16 * ntypes))) {
        reject(record_line, "malformed satellite record",
               to_string(sat) + ": more fields than the " + std::to_string(ntypes) + " observation types");
        continue;
      }
      const std::size_t first = epoch.values.size();
      epoch.values.resize(first + ntypes);
      if (!read_fields(line, 3, ntypes, epoch.values.data() + first, what)) {
        epoch.values.resize(first);
        reject(record_line, "malformed observation", to_string(sat) + ": " + what);
        continue;
      }
      epoch.satellites.push_back({sat, static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(ntypes), record_line});
    }
    if (!complete) continue;
    if (lines_->unterminated()) {  // the last line may be cut: the epoch is not known whole
      truncated(number);
      return false;
    }
    deliver(epoch);
    return true;
  }
  return false;
}

}  // namespace attcal::gnss::detail
