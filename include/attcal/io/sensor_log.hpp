// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Attitude-sensor logs (FORMATS.md §2, §4): NMEA ($PASHR, $PSXN, $PRDID, $--HDT, detected per
/// line), TSS1 and the attcal sensor CSV (docs/formats/sensor-csv.md), each line optionally
/// preceded by a logger time tag. The result is one series of AttitudeSample in the marine
/// convention (heading clockwise from true north in [0, 2 pi), pitch bow up, roll starboard
/// down = port up, Tate-Bryant; radians), on the scale of the sensor's stamps.
///
/// Per-format mapping into the marine convention (the readers' own headers cite the sources):
///   $PASHR    time of day UTC, heading true, roll and pitch as given: POS MV states its roll in
///             the vessel frame (x fwd, y stbd, z down; -5 deg = port edge lower), i.e. + =
///             starboard down. Trimble and NovAtel do not state a sign; the same mapping is
///             used and SensorConvention::flip_roll is the override.
///   $PSXN,23  roll + port up = starboard down, pitch + bow up, heading true: as given.
///   $PRDID    pitch, roll, heading in that order; roll + port up, pitch + bow up: as given.
///   $--HDT    heading true only.
///   TSS1      roll + port up, pitch + bow up, 0.01 deg; no heading.
///   "Port up" and "starboard down" name the same rotation (FORMATS.md §5.1, design.md), so
///   none of these formats changes a sign. Heave is not read.
///
/// Time of each sample (TimeSource): the sentence's own time ($PASHR time of day, CSV time) or
/// the logger's tag. Time-of-day sentences take their date from the logger tag of the same line
/// (the day that puts the time within 12 h of the tag) or, untagged, from the options' date
/// or, without one, from the day that puts the first such sentence within 12 h of the options'
/// date reference (the trial's first GNSS epoch), in both cases with midnight rollover (a step
/// back of more than 12 h starts the next day).
///
/// Accounting: every line of the file is either used (it produced or contributed to a sample) or
/// counted under a rejection reason: lines_read == lines_used + rejected.total(). A $PSXN,20 is
/// used once a $PSXN,23 sample has taken its quality ("quality without attitude" otherwise); the
/// CSV header is used. iXblue $PHTRO/$PHOCT are counted as "unsupported attitude sentence".

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/attitude/sample.hpp"
#include "attcal/core/tally.hpp"
#include "attcal/io/sensor_convention.hpp"
#include "attcal/time/time.hpp"

namespace attcal::io {

enum class SensorFormat {
  nmea,  ///< $PASHR, $PSXN, $PRDID, $--HDT, detected per line
  tss1,  ///< TSS1 fixed-width records (FORMATS.md §2.2)
  csv,   ///< docs/formats/sensor-csv.md
};

/// Which stamp gives a sample its time. CSV rows always carry their own time, which is used.
enum class TimeSource {
  automatic,  ///< the sentence's own time where it has one, else the logger's tag
  sentence,   ///< only the sentence's own time; sentences without one are rejected "no time"
  logger,     ///< only the logger's tag; untagged lines are rejected "no time"
};

struct SensorReadOptions {
  SensorFormat format = SensorFormat::nmea;
  /// Scale of the sensor's stamps (sentence times and logger tags). The CSV names its own
  /// scale in its time column's name and ignores this.
  TimeScale time_scale = TimeScale::utc;
  TimeSource time_source = TimeSource::automatic;
  /// Date for time-of-day sentences ($PASHR) on lines without a logger tag.
  bool has_date = false;
  int year = 0, month = 0, day = 0;
  /// Without a date: a time within 12 h of the log's first untagged time-of-day sentence (on
  /// any scale; taken to time_scale), from which that sentence takes its day.
  std::optional<Time> date_reference;
  SensorConvention convention;
};

struct SensorLog {
  std::string source;  ///< file name as given
  SensorFormat format = SensorFormat::nmea;
  std::vector<attitude::AttitudeSample> samples;  ///< in file order
  std::size_t lines_read = 0;  ///< every line of the file, blank included
  std::size_t lines_used = 0;  ///< lines that produced (or contributed to) a sample
  /// Every other line under its reason ("bad checksum", "truncated", "heading out of range",
  /// "invalid attitude frame", "not an attitude sentence", "no time", "blank line", ...).
  RejectionTally rejected;
  std::size_t unchecked = 0;  ///< used sentences that carried no checksum
  /// Samples of which a quality flag voided some angles (set NaN): $PSXN,20 quality 2.
  std::size_t angles_voided = 0;
};

/// Parses a sensor log held in memory. `source` names it in the result and in errors. Bad lines
/// are counted, never thrown; throws InputError only for an invalid date in the options and for
/// a CSV without a usable header.
SensorLog parse_sensor_log(std::string_view text, const std::string& source, const SensorReadOptions& options);

/// Reads and parses a sensor log file. Throws InputError when it cannot be read.
SensorLog read_sensor_log(const std::string& path, const SensorReadOptions& options);

/// A sensor log file read incrementally, block by block (FileLines): the samples of
/// read_sensor_log handed out as they are read, in file order, with the same accounting and
/// errors. Memory is one block of the file and the samples not yet taken.
class SensorStream {
 public:
  /// Opens `path`. Throws InputError when it cannot be opened or the options' date is invalid.
  SensorStream(const std::string& path, const SensorReadOptions& options);
  ~SensorStream();
  SensorStream(SensorStream&&) noexcept;
  SensorStream& operator=(SensorStream&&) noexcept;

  /// Reads up to `lines` more lines and appends their samples to `out`. Returns false once the
  /// file has ended and every sample has been handed out. Throws InputError for a CSV without a
  /// usable header, as read_sensor_log does.
  bool read(std::vector<attitude::AttitudeSample>& out, std::size_t lines = 4096);

  /// The file's log without its samples (they were handed out), after reading what is left.
  SensorLog finish();

  /// Bytes of the file read so far.
  std::uint64_t bytes_consumed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace attcal::io
