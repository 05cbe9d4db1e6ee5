// SPDX-License-Identifier: MIT
#include "attcal/io/nmea_positions.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "line_fields.hpp"
#include "position_line_reader.hpp"
#include "position_log_builder.hpp"

namespace attcal::io {
namespace {

constexpr std::int64_t kHalfDayNs = Time::kNsPerDay / 2;

std::int64_t to_ns(double seconds) { return std::llround(seconds * 1e9); }

// Days since 1980-01-06 of a UTC calendar date; nullopt when not a date.
std::optional<std::int64_t> day_number(int year, int month, int day) {
  namespace chr = std::chrono;
  if (year < Time::kMinYear || year > Time::kMaxYear || month < 1 || month > 12 || day < 1 || day > 31) {
    return std::nullopt;
  }
  if (!chr::year_month_day{chr::year{year} / chr::month{static_cast<unsigned>(month)} / chr::day{static_cast<unsigned>(day)}}
           .ok()) {
    return std::nullopt;
  }
  CalendarTime c;
  c.year = year;
  c.month = month;
  c.day = day;
  return Time::from_calendar(c, TimeScale::utc).day_number();
}

struct Fix {  // a GGA whose fields parsed
  std::size_t line;
  std::int64_t time_of_day_ns;
  double lat_deg, lon_deg, height_m;
  PositionQuality quality;
  int satellites;
};

struct ErrorStatistics {  // a GST whose fields parsed
  std::size_t line;
  std::int64_t time_of_day_ns;
  Eigen::Matrix3d cov_enu_m2;
};

struct DateMark {  // a ZDA whose fields parsed
  std::size_t fixes_before;  // fixes that precede it in the file
  std::int64_t day;
  std::int64_t time_of_day_ns;
};

// GGA quality 1..6 (0, 7 and 8 are rejected before).
PositionQuality quality_of_gga(int q) {
  switch (q) {
    case 4: return PositionQuality::fixed;
    case 5: return PositionQuality::floating;
    case 2: return PositionQuality::dgps;
    case 6: return PositionQuality::dead_reckoning;
    default: return PositionQuality::single;  // 1 GPS/SPS, 3 PPS
  }
}

// An optional numeric field: absent when empty; false when present but malformed.
bool optional_number(std::string_view field, std::optional<double>& out) {
  out.reset();
  if (field.empty()) return true;
  out = parse_nmea_number(field);
  return out.has_value();
}

// Fixes are dated from ZDA sentences anywhere in the file, so they are held until its end.
class NmeaPositionReader final : public detail::PositionLineReader {
 public:
  NmeaPositionReader(const std::string& source, const PositionReadOptions& options) : out_(source, options) {}

  void line(std::string_view line, std::size_t number) override {
    if (detail::is_blank_line(line)) return;
    sentence_line(detail::LineFields::trim(line), number);
  }

  void take_records(std::vector<PositionRecord>& out) override { out_.take_records(out); }

  PositionLog end() override {
    const std::vector<std::int64_t> days = date_fixes();
    out_.reserve(fixes_.size());
    for (std::size_t i = 0; i < fixes_.size(); ++i) emit(fixes_[i], days[i]);
    return out_.finish();
  }

 private:
  void sentence_line(std::string_view line, std::size_t number) {
    const NmeaFrameError frame = NmeaSentence::parse(line, s_);
    if (frame != NmeaFrameError::none) return out_.reject(to_string(frame), number);
    const std::string_view type = s_.type();
    if (type == "GGA") {
      gga_lines_.push_back(number);
      return gga(number);
    }
    if (type == "GST") return gst(number);
    if (type == "ZDA") return zda(number);
    out_.reject("not a GGA/GST/ZDA sentence", number);
  }

  void gga(std::size_t number) {
    if (s_.size() < 12) return out_.reject("truncated sentence", number);
    int q = 0;
    if (!detail::parse_field_int(s_.field(6), q) || q < 0 || q > 8) return out_.reject("quality out of range", number);
    if (q == 0) return out_.reject("invalid fix", number);
    if (q == 7 || q == 8) return out_.reject("not a measured fix", number);
    const auto tod = parse_nmea_time_of_day(s_.field(1));
    if (!tod) return out_.reject("bad time", number);
    const auto lat = parse_nmea_latitude(s_.field(2), s_.field(3));
    if (!lat) return out_.reject("bad latitude", number);
    const auto lon = parse_nmea_longitude(s_.field(4), s_.field(5));
    if (!lon) return out_.reject("bad longitude", number);
    int satellites = -1;
    if (!s_.field(7).empty() && (!detail::parse_field_int(s_.field(7), satellites) || satellites < 0)) {
      return out_.reject("bad satellite count", number);
    }
    const auto altitude = parse_nmea_number(s_.field(9));
    if (!altitude || !(s_.field(10).empty() || s_.field(10) == "M")) return out_.reject("bad altitude", number);
    std::optional<double> separation;
    if (!optional_number(s_.field(11), separation) || !(s_.field(12).empty() || s_.field(12) == "M")) {
      return out_.reject("bad geoid separation", number);
    }
    if (!separation) out_.mark_heights_above_geoid();
    fixes_.push_back({number, to_ns(*tod), *lat, *lon, *altitude + separation.value_or(0.0),
                      quality_of_gga(q), satellites});
  }

  void gst(std::size_t number) {
    if (s_.size() < 9) return out_.reject("truncated sentence", number);
    const auto tod = parse_nmea_time_of_day(s_.field(1));
    if (!tod) return out_.reject("bad time", number);
    std::optional<double> v[6];  // semi-major, semi-minor, orientation, sd lat, sd lon, sd alt
    for (std::size_t k = 0; k < 6; ++k) {
      if (!optional_number(s_.field(3 + k), v[k]) || (k != 2 && v[k] && *v[k] < 0.0)) {
        return out_.reject("bad GST", number);
      }
    }
    const auto& [major, minor, orientation, sd_lat, sd_lon, sd_alt] = v;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    if (major && minor && orientation) {
      const double t = deg_to_rad(*orientation);
      const Eigen::Vector2d u(std::sin(t), std::cos(t)), w(std::cos(t), -std::sin(t));
      cov.topLeftCorner<2, 2>() = *major * *major * u * u.transpose() + *minor * *minor * w * w.transpose();
    } else if (sd_lat && sd_lon) {
      cov(0, 0) = *sd_lon * *sd_lon;
      cov(1, 1) = *sd_lat * *sd_lat;
    } else {
      return out_.reject("incomplete GST", number);
    }
    if (!sd_alt) return out_.reject("incomplete GST", number);
    cov(2, 2) = *sd_alt * *sd_alt;
    out_.count_auxiliary_line();
    statistics_.push_back({number, to_ns(*tod), cov});
  }

  void zda(std::size_t number) {
    int day = 0, month = 0, year = 0;
    const auto tod = parse_nmea_time_of_day(s_.field(1));
    if (!tod || !detail::parse_field_int(s_.field(2), day) || !detail::parse_field_int(s_.field(3), month) ||
        !detail::parse_field_int(s_.field(4), year)) {
      return out_.reject("bad ZDA", number);
    }
    const auto days = day_number(year, month, day);
    if (!days) return out_.reject("bad ZDA", number);
    out_.count_auxiliary_line();
    dates_.push_back({fixes_.size(), *days, to_ns(*tod)});
  }

  // The UTC day (since 1980-01-06) of each fix.
  std::vector<std::int64_t> date_fixes() const {
    std::vector<std::int64_t> days(fixes_.size());
    if (fixes_.empty()) return days;
    std::int64_t day = 0, last_tod = 0;
    std::size_t next_date = 0, i = 0;
    if (!dates_.empty()) {
      // Before the first ZDA: the day that puts the fix within 12 h of it.
      const DateMark& first = dates_.front();
      for (; i < first.fixes_before; ++i) {
        const std::int64_t ahead = fixes_[i].time_of_day_ns - first.time_of_day_ns;
        days[i] = first.day - (ahead > kHalfDayNs ? 1 : 0) + (ahead < -kHalfDayNs ? 1 : 0);
      }
    } else if (out_.options().has_date) {
      const PositionReadOptions& o = out_.options();
      day = *day_number(o.year, o.month, o.day);  // checked by the builder
      last_tod = fixes_.front().time_of_day_ns;
    } else {
      throw InputError(out_.source(), 0,
                       "NMEA times of day need a date: the file has no valid $--ZDA sentence and no date was "
                       "given (the UTC date of its first fix)");
    }
    for (; i < fixes_.size(); ++i) {
      while (next_date < dates_.size() && dates_[next_date].fixes_before <= i) {
        day = dates_[next_date].day;
        last_tod = dates_[next_date].time_of_day_ns;
        ++next_date;
      }
      const std::int64_t tod = fixes_[i].time_of_day_ns;
      if (last_tod - tod > kHalfDayNs) ++day;
      last_tod = tod;
      days[i] = day;
    }
    return days;
  }

  // The GST of a fix: same time of day, between the GGA lines around it, nearest to it.
  const ErrorStatistics* statistics_for(const Fix& fix) const {
    const auto here = std::lower_bound(gga_lines_.begin(), gga_lines_.end(), fix.line);
    const std::size_t after_previous = here == gga_lines_.begin() ? 0 : *(here - 1);
    const std::size_t before_next = here + 1 == gga_lines_.end() ? static_cast<std::size_t>(-1) : *(here + 1);
    auto it = std::lower_bound(statistics_.begin(), statistics_.end(), after_previous,
                               [](const ErrorStatistics& s, std::size_t line) { return s.line <= line; });
    const ErrorStatistics* best = nullptr;
    std::size_t best_distance = 0;
    for (; it != statistics_.end() && it->line < before_next; ++it) {
      if (it->time_of_day_ns != fix.time_of_day_ns) continue;
      const std::size_t distance = it->line > fix.line ? it->line - fix.line : fix.line - it->line;
      if (!best || distance < best_distance) {
        best = &*it;
        best_distance = distance;
      }
    }
    return best;
  }

  void emit(const Fix& fix, std::int64_t day) {
    const ErrorStatistics* stats = statistics_for(fix);
    if (!stats) return out_.reject("no GST for this fix", fix.line);
    const Time gpst = to_gpst(Time(day * Time::kNsPerDay + fix.time_of_day_ns, TimeScale::utc));
    out_.add_geodetic(gpst, {deg_to_rad(fix.lat_deg), deg_to_rad(fix.lon_deg), fix.height_m}, stats->cov_enu_m2,
                      fix.quality, fix.satellites, fix.line);
  }

  detail::PositionLogBuilder out_;
  NmeaSentence s_;
  std::vector<Fix> fixes_;
  std::vector<ErrorStatistics> statistics_;
  std::vector<DateMark> dates_;
  std::vector<std::size_t> gga_lines_;  // every framed GGA, parsed or not
};

}  // namespace

PositionLog parse_nmea_positions(std::string_view text, const std::string& source, const PositionReadOptions& options) {
  NmeaPositionReader reader(source, options);
  LineCursor lines(text);
  std::string_view line;
  while (lines.next(line)) reader.line(line, lines.number());
  return reader.end();
}

PositionLog read_nmea_positions(const std::string& path, const PositionReadOptions& options) {
  return parse_nmea_positions(read_text_file(path), path, options);
}

namespace detail {

std::unique_ptr<PositionLineReader> make_nmea_positions_reader(const std::string& source,
                                                               const PositionReadOptions& options) {
  return std::make_unique<NmeaPositionReader>(source, options);
}

}  // namespace detail

}  // namespace attcal::io
