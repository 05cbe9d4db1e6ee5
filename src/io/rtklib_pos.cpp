// SPDX-License-Identifier: MIT
#include "attcal/io/rtklib_pos.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "line_fields.hpp"
#include "position_covariance.hpp"
#include "position_line_reader.hpp"
#include "position_log_builder.hpp"
#include "rtklib_pos_header.hpp"

namespace attcal::io {
namespace {

using detail::LineFields;
using detail::parse_field_double;
using detail::parse_field_int;
using detail::RtklibForm;
using detail::RtklibLayout;
using detail::RtklibTimeSystem;

constexpr std::int64_t kJstMinusUtcNs = 9 * 3600 * Time::kNsPerSecond;

// "i<sep>" at p: the integer, p moved past the separator (or to the end when sep is 0).
bool take_int(const char*& p, const char* end, char sep, int& out) {
  const auto [q, ec] = std::from_chars(p, end, out);
  if (ec != std::errc{} || q == p) return false;
  if (sep == 0) {
    p = q;
    return q == end;
  }
  if (q == end || *q != sep) return false;
  p = q + 1;
  return true;
}

// "yyyy/mm/dd" "hh:mm:ss.sss" on the scale's calendar.
bool parse_calendar(std::string_view date, std::string_view clock, TimeScale scale, Time& out) {
  namespace chr = std::chrono;
  CalendarTime c;
  const char* p = date.data();
  if (!take_int(p, date.data() + date.size(), '/', c.year) || !take_int(p, date.data() + date.size(), '/', c.month) ||
      !take_int(p, date.data() + date.size(), 0, c.day)) {
    return false;
  }
  p = clock.data();
  const char* const end = clock.data() + clock.size();
  if (!take_int(p, end, ':', c.hour) || !take_int(p, end, ':', c.minute)) return false;
  const auto [q, ec] = std::from_chars(p, end, c.second);
  if (ec != std::errc{} || q != end || q == p) return false;
  if (c.year < 1980 || c.year > 2200 || c.month < 1 || c.month > 12 || c.day < 1 || c.day > 31 || c.hour < 0 ||
      c.hour > 23 || c.minute < 0 || c.minute > 59 || !(c.second >= 0.0 && c.second < 60.0)) {
    return false;
  }
  if (c.day > 28 && !chr::year_month_day{chr::year{c.year} / chr::month{static_cast<unsigned>(c.month)} /
                                         chr::day{static_cast<unsigned>(c.day)}}
                         .ok()) {
    return false;
  }
  out = Time::from_calendar(c, scale);
  return true;
}

// The epoch of a data line, on GPST.
bool parse_epoch(std::string_view first, std::string_view second, RtklibTimeSystem system, Time& gpst) {
  const TimeScale scale = system == RtklibTimeSystem::gpst ? TimeScale::gpst : TimeScale::utc;
  Time t;
  if (first.find('/') != std::string_view::npos) {
    if (!parse_calendar(first, second, scale, t)) return false;
  } else {
    int week = 0;
    double tow = 0.0;
    if (!parse_field_int(first, week) || !parse_field_double(second, tow)) return false;
    if (week < 0 || week > 3000 || !(tow >= 0.0 && tow < 604800.0)) return false;
    t = Time(Time::from_gps_week_tow(week, tow).ns(), scale);
  }
  if (system == RtklibTimeSystem::jst) t = Time(t.ns() - kJstMinusUtcNs, TimeScale::utc);
  gpst = to_gpst(t);
  return true;
}

// "d m s" (sign on the degrees, -0 included) into degrees; false unless 0 <= m, s < 60.
bool parse_dms(const LineFields& f, std::size_t i, double& deg) {
  double d = 0.0, m = 0.0, s = 0.0;
  if (!parse_field_double(f[i], d) || !parse_field_double(f[i + 1], m) || !parse_field_double(f[i + 2], s)) return false;
  if (!(m >= 0.0 && m < 60.0 && s >= 0.0 && s < 60.0)) return false;
  const double magnitude = std::fabs(d) + m / 60.0 + s / 3600.0;
  deg = std::signbit(d) ? -magnitude : magnitude;
  return true;
}

// The e/n/u origin and the rotation from its ENU frame into ECEF.
struct EnuOrigin {
  Eigen::Vector3d ecef_m;
  Eigen::Matrix3d ecef_from_enu;
};

EnuOrigin make_origin(const Eigen::Vector3d& ecef_m) {
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(ecef_m);
  return {ecef_m, geodesy::enu_from_ecef(g.lat_rad, g.lon_rad).transpose()};
}

class RtklibPosReader final : public detail::PositionLineReader {
 public:
  RtklibPosReader(const std::string& source, const PositionReadOptions& options) : out_(source, options) {
    if (options.enu_origin_ecef_m) given_origin_ = make_origin(*options.enu_origin_ecef_m);
  }

  void reserve(std::size_t records) { out_.reserve(records); }

  void line(std::string_view line, std::size_t number) override {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return;
    any_text_ = true;
    if (line[first] == '%') {
      header_line(line.substr(first + 1), number);
    } else if (!layout_) {
      if (first_unlabelled_ == 0) first_unlabelled_ = number;
      out_.reject("data before the column-label line", number);
    } else {
      data_line(line, number);
    }
  }

  PositionLog end() override {
    if (!layout_) {
      // Named at the first line that needed the labels; a file of blank lines has none.
      if (first_unlabelled_ == 0 && !any_text_) throw InputError(out_.source(), 0, "empty file: no header and no positions");
      throw InputError(out_.source(), first_unlabelled_,
                       "no column-label header line ('%  GPST ...', '%  UTC ...' or '%  JST ...') before the data: "
                       "the layout and time system of the data cannot be told");
    }
    return out_.finish();
  }

  void take_records(std::vector<PositionRecord>& out) override { out_.take_records(out); }

 private:
  void header_line(std::string_view text, std::size_t number) {
    if (auto layout = detail::parse_rtklib_labels(text, out_.source(), number)) {
      layout_ = *layout;
      layout_line_ = number;
      if (layout_->form == RtklibForm::llh && geodetic_heights_) out_.mark_heights_above_geoid();
      return;
    }
    const std::string_view trimmed = LineFields::trim(text);
    if (trimmed.starts_with("ref pos")) {
      const std::size_t colon = trimmed.find(':');
      file_origin_.reset();
      if (colon != std::string_view::npos) {
        if (auto ref = detail::parse_rtklib_ref_pos(trimmed.substr(colon + 1))) file_origin_ = make_origin(*ref);
      }
    } else if (trimmed.starts_with("(") && trimmed.find("height=") != std::string_view::npos) {
      geodetic_heights_ = trimmed.find("/geodetic") != std::string_view::npos;
    }
  }

  const EnuOrigin& origin() const {
    if (given_origin_) return *given_origin_;
    if (file_origin_) return *file_origin_;
    throw InputError(out_.source(), layout_line_,
                     "e/n/u-baseline positions need their origin: the file has no usable '% ref pos' line "
                     "(moving-base output has none); give it as the e/n/u origin option");
  }

  void data_line(std::string_view line, std::size_t number) {
    const RtklibLayout& L = *layout_;
    fields_.split_runs(line);
    if (fields_.overflow() || fields_.size() != L.columns) return out_.reject("wrong column count", number);
    Time gpst;
    if (!parse_epoch(fields_[0], fields_[1], L.time_system, gpst)) return out_.reject("bad time", number);

    int q = 0;
    if (!parse_field_int(fields_[L.quality], q)) return out_.reject("unparsable number", number);
    if (q < 1 || q > 7) return out_.reject("quality out of range", number);
    int satellites = -1;
    if (L.satellites != RtklibLayout::kAbsent) {
      if (!parse_field_int(fields_[L.satellites], satellites)) return out_.reject("unparsable number", number);
      if (satellites < 0) return out_.reject("bad satellite count", number);
    }

    double pos[3];
    if (L.dms) {
      if (!parse_dms(fields_, L.position[0], pos[0]) || !parse_dms(fields_, L.position[1], pos[1]) ||
          !parse_field_double(fields_[L.position[2]], pos[2])) {
        return out_.reject("unparsable number", number);
      }
    } else {
      for (std::size_t k = 0; k < 3; ++k) {
        if (!parse_field_double(fields_[L.position[k]], pos[k])) return out_.reject("unparsable number", number);
      }
    }
    double sd[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < 6; ++k) {
      if (L.covariance[k] == RtklibLayout::kAbsent) continue;
      if (!parse_field_double(fields_[L.covariance[k]], sd[k])) return out_.reject("unparsable number", number);
    }
    Eigen::Matrix3d cov;
    using detail::signed_square;
    cov(0, 0) = signed_square(sd[0]);
    cov(1, 1) = signed_square(sd[1]);
    cov(2, 2) = signed_square(sd[2]);
    cov(0, 1) = cov(1, 0) = signed_square(sd[3]);
    cov(1, 2) = cov(2, 1) = signed_square(sd[4]);
    cov(0, 2) = cov(2, 0) = signed_square(sd[5]);
    const auto quality = static_cast<PositionQuality>(q);

    switch (L.form) {
      case RtklibForm::llh: {
        if (!(std::fabs(pos[0]) <= 90.0)) return out_.reject("latitude out of range", number);
        if (!(std::fabs(pos[1]) <= 180.0)) return out_.reject("longitude out of range", number);
        return out_.add_geodetic(gpst, {deg_to_rad(pos[0]), deg_to_rad(pos[1]), pos[2]}, cov, quality, satellites, number);
      }
      case RtklibForm::xyz:
        return out_.add_ecef(gpst, Eigen::Vector3d(pos[0], pos[1], pos[2]), cov, quality, satellites, number);
      case RtklibForm::enu: {
        const EnuOrigin& o = origin();
        const Eigen::Vector3d ecef = o.ecef_m + o.ecef_from_enu * Eigen::Vector3d(pos[0], pos[1], pos[2]);
        return out_.add(gpst, ecef, cov, o.ecef_from_enu, quality, satellites, number);
      }
    }
  }

  detail::PositionLogBuilder out_;
  std::optional<RtklibLayout> layout_;
  std::size_t layout_line_ = 0;
  std::size_t first_unlabelled_ = 0;  // first data line before any column labels; 0: none
  std::optional<EnuOrigin> given_origin_;
  std::optional<EnuOrigin> file_origin_;
  bool geodetic_heights_ = false;
  bool any_text_ = false;  // a line that is not blank
  LineFields fields_;
};

}  // namespace

PositionLog parse_rtklib_pos(std::string_view text, const std::string& source, const PositionReadOptions& options) {
  RtklibPosReader reader(source, options);
  reader.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  LineCursor lines(text);
  std::string_view line;
  while (lines.next(line)) reader.line(line, lines.number());
  return reader.end();
}

PositionLog read_rtklib_pos(const std::string& path, const PositionReadOptions& options) {
  return parse_rtklib_pos(read_text_file(path), path, options);
}

namespace detail {

std::unique_ptr<PositionLineReader> make_rtklib_pos_reader(const std::string& source,
                                                           const PositionReadOptions& options) {
  return std::make_unique<RtklibPosReader>(source, options);
}

}  // namespace detail

}  // namespace attcal::io
