// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The logger's clock against the GNSS times logged with it: time sources that lie are detected
/// and reported, never trusted.
///
/// A ship's logger stamps every line with its own clock (the tag forms of FORMATS.md §4 and
/// shared/data/sensor-real/README.md). A GNSS receiver's $--ZDA (hhmmss.ss, day, month, year)
/// and $--RMC (hhmmss.ss in field 1, ddmmyy in field 9; years 80-99 are 19yy, 00-79 are 20yy)
/// on a tagged line say what time the receiver thought it was. For each such sentence
///     d = logger tag - sentence time   (seconds, both read as UTC; tags on GPST are converted)
/// is normally the small positive delay between the receiver's epoch and the line reaching the
/// logger: 0.11-0.12 s for the NBP1406 Seapath's ZDA, 1.08 s for the Trimble's RMC. Each
/// sentence is classified by d, with the tolerance kClockTolerance_s = 5 s (output and logging
/// delays stay below 2 s in every real log here):
///   consistent        |d| <= 5 s: logger and receiver agree; per sentence type the n, median,
///                     minimum and maximum of d are kept (the logger's lateness);
///   week rollover     |d - k W| <= 5 s, W = 1024 weeks = 619 315 200 s, k != 0: the receiver's
///                     10-bit GPS week number rolled over (the NBP1406 Trimble dates 2014-08-01
///                     as 1994-12-16, k = 1), reason "k x 1024 weeks early (GPS week-number
///                     rollover)";
///   whole days        |d - k 86 400 s| <= 5 s, k != 0, not a rollover: the date is wrong by k
///                     days, the time of day right (the Sikuliaq C-Nav's second ZDA of 00:00:00
///                     carries the previous day's date), reason "date k day(s) early" or "late";
///   disagrees         anything else, reason "disagrees with the logger by more than 5 s".
/// The last three are counted in `untrusted` with their lines. attcal dates no sample from these
/// sentences: sensor and reference samples take the logger's tags (or their own sentence's time
/// of day, dated from the tag); the check says whether that clock agrees with GNSS time and by
/// how much it is late.
///
/// Accounting: every line is read; lines_read == lines_compared + rejected.total(), where the
/// compared lines are the ZDA and RMC sentences with a valid tag and valid time fields and the
/// rejected ones are counted as "not a ZDA or RMC sentence", "no time tag", "bad time tag",
/// "blank line", the NMEA framing errors ("bad checksum", ...), "bad ZDA" and "bad RMC".

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/core/tally.hpp"
#include "attcal/time/time.hpp"

namespace attcal::io {

/// Largest |logger tag - sentence time| (after removing a whole number of 1024-week periods or
/// days) under which the two clocks are taken to agree, seconds.
inline constexpr double kClockTolerance_s = 5.0;
/// The GPS week-number rollover period, 1024 weeks, seconds.
inline constexpr double kGpsRollover_s = 1024.0 * 7.0 * 86400.0;

/// One sentence type's times against the logger.
struct ClockSentences {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  std::string type;             ///< "ZDA" or "RMC"
  std::size_t compared = 0;     ///< sentences with a valid tag and time
  std::size_t consistent = 0;   ///< of them, within kClockTolerance_s of the logger
  double median_s = kNaN;       ///< logger tag - sentence time over the consistent ones, s
  double min_s = kNaN;
  double max_s = kNaN;
};

struct LoggerClockCheck {
  std::string source;  ///< the file as given
  std::size_t lines_read = 0;
  std::size_t lines_compared = 0;
  RejectionTally rejected;  ///< every line not compared, by reason
  std::vector<ClockSentences> sentences;  ///< ZDA then RMC, those the file has
  /// Compared sentences whose time is not the logger's, by what is wrong with it; examples are
  /// their lines.
  RejectionTally untrusted;
};

/// Checks the logger-tagged NMEA text; `logger_scale` is the scale of the tags. `source` names it.
LoggerClockCheck check_logger_clock(std::string_view text, const std::string& source, TimeScale logger_scale);

/// Reads the file block by block (FileLines) and checks it. Throws InputError when it cannot be
/// read.
LoggerClockCheck read_logger_clock(const std::string& path, TimeScale logger_scale);

}  // namespace attcal::io
