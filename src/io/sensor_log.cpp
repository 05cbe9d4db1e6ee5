// SPDX-License-Identifier: MIT
#include "attcal/io/sensor_log.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "sensor_line.hpp"

namespace attcal::io {
namespace {

using detail::OwnTime;
using detail::RecordKind;
using detail::SensorRecord;
using detail::TaggedLine;

constexpr std::int64_t kHalfDayNs = Time::kNsPerDay / 2;

// Gives each sample its time per TimeSource; dates time-of-day sentences (sensor_log.hpp).
class SampleClock {
 public:
  SampleClock(const SensorReadOptions& o, const std::string& source)
      : source_(o.time_source), scale_(o.time_scale), has_date_(o.has_date), reference_(o.date_reference) {
    if (!has_date_) return;
    const bool in_range = o.year >= Time::kMinYear && o.year <= Time::kMaxYear && o.month >= 1 && o.month <= 12 &&
                          o.day >= 1 && o.day <= 31;
    const Time t =
        Time::from_calendar({in_range ? o.year : 2000, in_range ? o.month : 1, in_range ? o.day : 1, 0, 0, 0.0}, scale_);
    const CalendarTime back = t.calendar();
    if (!in_range || back.year != o.year || back.month != o.month || back.day != o.day) {
      throw InputError(source, 0, "invalid sensor date " + std::to_string(o.year) + "-" + std::to_string(o.month) +
                                      "-" + std::to_string(o.day));
    }
    day_ = t.day_number();
  }

  // Nanoseconds of the time of day on the day that puts it within 12 h of `near`.
  static std::int64_t nearest_day(std::int64_t time_of_day_ns, const Time& near) {
    std::int64_t ns = near.day_number() * Time::kNsPerDay + time_of_day_ns;
    const std::int64_t d = ns - near.ns();
    if (d > kHalfDayNs) ns -= Time::kNsPerDay;
    if (d < -kHalfDayNs) ns += Time::kNsPerDay;
    return ns;
  }

  // The sample's time, or the reason there is none.
  std::string_view resolve(const SensorRecord& r, const TaggedLine& tagged, Time& out) {
    if (r.own_time == OwnTime::full) {  // the CSV: its own time is the only one
      out = r.time;
      return {};
    }
    const bool own = r.own_time == OwnTime::time_of_day;
    if (source_ == TimeSource::logger || (source_ == TimeSource::automatic && !own)) {
      if (!tagged.has_tag) return "no time";
      out = tagged.tag;
      return {};
    }
    if (!own) return "no time";
    if (tagged.has_tag) {
      // The day that puts the time of day within 12 h of the tag: a tag just after midnight
      // dates a sentence of 23:59:59.9 to the day before.
      out = Time(nearest_day(r.time_of_day_ns, tagged.tag), scale_);
      return {};
    }
    if (!has_date_ && !started_) {
      if (!reference_) return "no date";
      const Time near = scale_ == TimeScale::utc ? to_utc(*reference_) : to_gpst(*reference_);
      day_ = nearest_day(r.time_of_day_ns, near) / Time::kNsPerDay;
    }
    if (started_ && r.time_of_day_ns < last_time_of_day_ns_ - kHalfDayNs) ++day_;  // midnight
    started_ = true;
    last_time_of_day_ns_ = r.time_of_day_ns;
    out = Time(day_ * Time::kNsPerDay + r.time_of_day_ns, scale_);
    return {};
  }

 private:
  TimeSource source_;
  TimeScale scale_;
  bool has_date_;
  std::optional<Time> reference_;
  std::int64_t day_ = 0;  // day number of untagged time-of-day sentences
  std::int64_t last_time_of_day_ns_ = 0;
  bool started_ = false;
};

// The latest $PSXN,20, and whether a sample has used it yet (it counts as used once one has).
struct QualityState {
  bool heading_void = false;
  bool roll_pitch_void = false;
  std::size_t line = 0;
  bool used = true;

  void replace(const SensorRecord& r, std::size_t line_number, SensorLog& log) {
    finish(log);
    heading_void = r.heading_void;
    roll_pitch_void = r.roll_pitch_void;
    line = line_number;
    used = false;
  }
  // Sets NaN the angles the flags say are invalid; true when it removed any.
  bool void_angles(AttitudeAngles& a) const {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    bool voided = false;
    if (heading_void && !std::isnan(a.heading_rad)) {
      a.heading_rad = kNaN;
      voided = true;
    }
    if (roll_pitch_void && (!std::isnan(a.pitch_rad) || !std::isnan(a.roll_rad))) {
      a.pitch_rad = a.roll_rad = kNaN;
      voided = true;
    }
    return voided;
  }
  void use(SensorLog& log) {
    if (used) return;
    used = true;
    ++log.lines_used;
  }
  void finish(SensorLog& log) {
    if (!used) log.rejected.add("quality without attitude", line);
    used = true;
  }
};

// A sensor log fed line by line: the whole-text parser and SensorStream share it.
class SensorLogParser {
 public:
  SensorLogParser(const std::string& source, const SensorReadOptions& options)
      : log_(new_log(source, options)), options_(options), decoder_(options, log_.source), clock_(options, log_.source) {}
  SensorLogParser(const SensorLogParser&) = delete;  // the decoder holds a reference to log_.source
  SensorLogParser& operator=(const SensorLogParser&) = delete;

  void line(std::string_view line, std::size_t n) {
    ++log_.lines_read;
    decoder_.decode(line, n, tagged_, r_);
    if (!r_.reject.empty()) {
      log_.rejected.add(r_.reject, n);
      return;
    }
    if (r_.kind == RecordKind::layout) {
      ++log_.lines_used;
      return;
    }
    if (r_.kind == RecordKind::quality) {
      quality_.replace(r_, n, log_);
      return;
    }
    attitude::AttitudeSample s;
    if (const std::string_view why = clock_.resolve(r_, tagged_, s.time); !why.empty()) {
      log_.rejected.add(why, n);
      return;
    }
    AttitudeAngles reading{deg_to_rad(r_.heading_deg), deg_to_rad(r_.pitch_deg), deg_to_rad(r_.roll_deg)};
    const bool voided = r_.takes_quality && quality_.void_angles(reading);
    const AttitudeAngles marine = apply_sensor_convention(reading, options_.convention);
    if (!std::isnan(reading.roll_rad) && std::isnan(marine.roll_rad)) {
      log_.rejected.add("TSS roll not convertible", n);
      return;
    }
    if (std::isnan(marine.heading_rad) && std::isnan(marine.pitch_rad) && std::isnan(marine.roll_rad)) {
      log_.rejected.add("voided by quality", n);
      return;
    }
    s.heading_rad = marine.heading_rad;
    s.pitch_rad = marine.pitch_rad;
    s.roll_rad = marine.roll_rad;
    s.line = n;
    log_.samples.push_back(s);
    ++log_.lines_used;
    if (!r_.checksum_present) ++log_.unchecked;
    if (voided) ++log_.angles_voided;
    if (r_.takes_quality) quality_.use(log_);
  }

  std::vector<attitude::AttitudeSample>& samples() { return log_.samples; }

  // After the last line: the log, moved out.
  SensorLog end() {
    quality_.finish(log_);
    return std::move(log_);
  }

 private:
  static SensorLog new_log(const std::string& source, const SensorReadOptions& options) {
    SensorLog log;
    log.source = source;
    log.format = options.format;
    return log;
  }

  SensorLog log_;
  SensorReadOptions options_;
  detail::SensorLineDecoder decoder_;
  SampleClock clock_;
  QualityState quality_;
  TaggedLine tagged_;
  SensorRecord r_;
};

}  // namespace

SensorLog parse_sensor_log(std::string_view text, const std::string& source, const SensorReadOptions& options) {
  SensorLogParser parser(source, options);
  LineCursor cursor(text);
  std::string_view line;
  while (cursor.next(line)) parser.line(line, cursor.number());
  return parser.end();
}

SensorLog read_sensor_log(const std::string& path, const SensorReadOptions& options) {
  return parse_sensor_log(read_text_file(path), path, options);
}

struct SensorStream::Impl {
  Impl(const std::string& path, const SensorReadOptions& options) : lines(path), parser(path, options) {}

  FileLines lines;  // opened first: "cannot open" before any complaint about the options
  SensorLogParser parser;
  std::optional<SensorLog> log;  // once the file has ended
};

SensorStream::SensorStream(const std::string& path, const SensorReadOptions& options)
    : impl_(std::make_unique<Impl>(path, options)) {}

SensorStream::~SensorStream() = default;
SensorStream::SensorStream(SensorStream&&) noexcept = default;
SensorStream& SensorStream::operator=(SensorStream&&) noexcept = default;

bool SensorStream::read(std::vector<attitude::AttitudeSample>& out, std::size_t lines) {
  if (impl_->log) return false;
  std::string_view line;
  std::size_t i = 0;
  for (; i < lines && impl_->lines.next(line); ++i) impl_->parser.line(line, impl_->lines.number());
  std::vector<attitude::AttitudeSample>& samples = impl_->parser.samples();
  out.insert(out.end(), samples.begin(), samples.end());
  samples.clear();
  if (i < lines) impl_->log = impl_->parser.end();
  return true;
}

std::uint64_t SensorStream::bytes_consumed() const { return impl_->lines.bytes_consumed(); }

SensorLog SensorStream::finish() {
  std::vector<attitude::AttitudeSample> rest;
  while (read(rest)) rest.clear();
  return std::move(*impl_->log);
}

}  // namespace attcal::io
