// SPDX-License-Identifier: MIT
// RINEX 2 epochs [RNX 2.11 section 7.1, Table A2]:
//   epoch line  1X,I2.2,4(1X,I2),F11.7,2X,I1,I3,12(A1,I2),F12.9
//               year (2 digits: 80-99 are 19xx), month, day, hour, minute, second, flag, number
//               of satellites (or of special records), satellites, receiver clock offset (s)
//   continued   32X,12(A1,I2) while more than 12 satellites
//   records     per satellite, in the order of the list: 5(F14.3,I1,I1) per line, as many
//               lines as the header's types need
#include "obs_reader_impl.hpp"
#include "rinex_fields.hpp"

namespace attcal::gnss::detail {
namespace {

constexpr std::size_t kSatsPerLine = 12;
constexpr std::size_t kObsPerLine = 5;

struct EpochLine {
  bool has_time = false;
  Time time;
  int flag = 0;
  int count = 0;
  double clock_s = std::numeric_limits<double>::quiet_NaN();
};

bool parse_epoch_line(std::string_view line, TimeSystem ts, EpochLine& e, std::string& what) {
  if (line.size() < 32) {
    what = "shorter than the 32 columns of an epoch line";
    return false;
  }
  if (line[0] != ' ' || line[3] != ' ' || line[6] != ' ' || line[9] != ' ' || line[12] != ' ') {
    what = "not in the epoch line's columns";
    return false;
  }
  if (parse_int(column(line, 28, 1), e.flag) != Field::ok || e.flag < 0 || e.flag > 6) {
    what = "epoch flag '" + std::string(column(line, 28, 1)) + "' is not 0..6";
    return false;
  }
  if (parse_int(column(line, 29, 3), e.count) != Field::ok || e.count < 0) {
    what = "number of satellites '" + trimmed(column(line, 29, 3)) + "' is not a number";
    return false;
  }
  const std::string_view date = column(line, 0, 26);
  if (is_blank(date) && e.flag >= 2 && e.flag <= 5) {
    e.has_time = false;
  } else {
    int yy = 0, mo = 0, d = 0, h = 0, mi = 0;
    std::int64_t ns = 0;
    if (parse_int(column(line, 1, 2), yy) != Field::ok || yy < 0 || yy > 99 ||
        parse_int(column(line, 4, 2), mo) != Field::ok || parse_int(column(line, 7, 2), d) != Field::ok ||
        parse_int(column(line, 10, 2), h) != Field::ok || parse_int(column(line, 13, 2), mi) != Field::ok ||
        !parse_seconds_ns(column(line, 15, 11), ns) ||
        !epoch_time(yy >= 80 ? 1900 + yy : 2000 + yy, mo, d, h, mi, ns, ts, e.time)) {
      what = "date and time '" + trimmed(date) + "' are not valid";
      return false;
    }
    e.has_time = true;
  }
  if (e.flag <= 1 || e.flag == 6) {
    double c = 0.0;
    const std::string_view clock = column(line, 68, 12);
    switch (parse_fixed(clock, c)) {
      case Field::ok: e.clock_s = c; break;
      case Field::blank: break;
      case Field::bad: what = "receiver clock offset '" + trimmed(clock) + "' is not a number"; return false;
    }
  }
  return true;
}

}  // namespace

bool ObsReaderImpl::next_v2(ObsEpoch& epoch) {
  std::string_view line;
  std::string what;
  std::vector<SatelliteId> sats;
  std::vector<bool> sat_ok;
  const std::size_t ntypes = header_.codes[0].size();  // one list for every system
  const std::size_t lines_per_sat = (ntypes + kObsPerLine - 1) / kObsPerLine;
  while (read_line(line)) {
    const std::size_t number = lines_->number();
    if (is_blank(line)) {
      reject(number, "blank line");
      continue;
    }
    EpochLine e;
    if (!parse_epoch_line(line, header_.time_system, e, what)) {
      reject(number, "malformed epoch line", what);
      // Skip to the next line that reads as an epoch line with a time.
      while (read_line(line)) {
        EpochLine probe;
        std::string ignored;
        if (parse_epoch_line(line, header_.time_system, probe, ignored) && probe.has_time) {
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

    // The satellite list, continued on further lines.
    sats.assign(static_cast<std::size_t>(e.count), SatelliteId{});
    sat_ok.assign(sats.size(), true);
    std::string_view list_line = line;
    for (std::size_t i = 0; i < sats.size(); ++i) {
      if (i > 0 && i % kSatsPerLine == 0) {
        if (!read_line(list_line)) {
          truncated(number);
          return false;
        }
      }
      const std::string_view id = column(list_line, 32 + 3 * (i % kSatsPerLine), 3);
      if (!parse_satellite(id, sats[i], true)) {
        reject(lines_->number(), "malformed satellite record", "satellite '" + std::string(id) + "' in the epoch's list");
        sat_ok[i] = false;
      }
    }
    // The records: lines_per_sat lines each.
    for (std::size_t i = 0; i < sats.size(); ++i) {
      const std::size_t first = epoch.values.size();
      epoch.values.resize(first + ntypes);
      std::size_t record_line = 0;
      bool ok = sat_ok[i];
      for (std::size_t k = 0; k < lines_per_sat; ++k) {
        if (!read_line(line)) {
          truncated(number);
          return false;
        }
        if (k == 0) record_line = lines_->number();
        if (!ok) continue;
        const std::size_t n = std::min(kObsPerLine, ntypes - k * kObsPerLine);
        if (line.size() > 16 * n && !is_blank(line.substr(16 * n))) {
          reject(lines_->number(), "malformed observation",
                 to_string(sats[i]) + ": more fields than the observation types");
          ok = false;
        } else if (!read_fields(line, 0, n, epoch.values.data() + first + k * kObsPerLine, what)) {
          reject(lines_->number(), "malformed observation", to_string(sats[i]) + ": " + what);
          ok = false;
        }
      }
      if (!ok) {
        epoch.values.resize(first);
        continue;
      }
      epoch.satellites.push_back({sats[i], static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(ntypes), record_line});
    }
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
