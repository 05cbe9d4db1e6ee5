// SPDX-License-Identifier: MIT
#include "attcal/io/position_csv.hpp"

#include <array>
#include <cmath>
#include <optional>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "line_fields.hpp"
#include "position_line_reader.hpp"
#include "position_log_builder.hpp"

namespace attcal::io {
namespace {

constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);

// Every column the format knows, and the group each belongs to.
enum Column : std::size_t {
  time_gpst, time_utc,
  lat_deg, lon_deg, height_m,
  x_m, y_m, z_m,
  sd_e_m, sd_n_m, sd_u_m,
  sd_x_m, sd_y_m, sd_z_m,
  quality, satellites,
  kColumnCount
};

constexpr std::array<std::string_view, kColumnCount> kNames = {
    "time_gpst", "time_utc", "lat_deg", "lon_deg", "height_m", "x_m",     "y_m",        "z_m",
    "sd_e_m",    "sd_n_m",   "sd_u_m",  "sd_x_m",  "sd_y_m",   "sd_z_m",  "quality",    "satellites"};

struct CsvLayout {
  std::array<std::size_t, kColumnCount> field;  // field index of each column, kAbsent if none
  std::size_t columns = 0;
  bool has(Column c) const { return field[c] != kAbsent; }
};

// How many of the three columns from `first` are present: 0 or 3 is a whole group.
std::size_t group_count(const CsvLayout& l, Column first) {
  return static_cast<std::size_t>(l.has(first)) + l.has(static_cast<Column>(first + 1)) + l.has(static_cast<Column>(first + 2));
}

// A header cell for a message: bytes outside printable ASCII as \xNN, at most 32 of the cell's
// bytes (a binary file's first line must not fill the terminal with junk).
std::string printable(std::string_view cell) {
  constexpr std::size_t kMaxShown = 32;
  constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < cell.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(cell[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    }
  }
  if (cell.size() > kMaxShown) out += "...";
  return out;
}

CsvLayout parse_header(const detail::LineFields& names, const std::string& source, std::size_t line,
                       const PositionReadOptions& options) {
  CsvLayout l;
  l.field.fill(kAbsent);
  l.columns = names.size();
  if (names.overflow()) throw InputError(source, line, "too many columns");
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::size_t c = 0;
    while (c < kColumnCount && kNames[c] != names[i]) ++c;
    if (c == kColumnCount) throw InputError(source, line, "unknown column '" + printable(names[i]) + "'");
    if (l.field[c] != kAbsent) throw InputError(source, line, "column '" + printable(names[i]) + "' appears twice");
    l.field[c] = i;
  }
  if (l.has(time_gpst) == l.has(time_utc)) throw InputError(source, line, "expected one time column: time_gpst or time_utc");
  for (Column first : {lat_deg, x_m, sd_e_m, sd_x_m}) {
    const std::size_t n = group_count(l, first);
    if (n != 0 && n != 3) {
      throw InputError(source, line, "incomplete column group: " + std::string(kNames[first]) + "," +
                                         std::string(kNames[first + 1]) + "," + std::string(kNames[first + 2]));
    }
  }
  const bool llh = group_count(l, lat_deg) == 3, xyz = group_count(l, x_m) == 3;
  if (llh == xyz) throw InputError(source, line, "expected one position group: lat_deg,lon_deg,height_m or x_m,y_m,z_m");
  const bool sd_enu = group_count(l, sd_e_m) == 3, sd_ecef = group_count(l, sd_x_m) == 3;
  if (sd_enu && sd_ecef) throw InputError(source, line, "expected at most one sd group: sd_e_m,... or sd_x_m,...");
  if (!sd_enu && !sd_ecef && !(options.assumed_sigma_m > 0.0)) {
    throw InputError(source, line, "no sd columns (sd_e_m,sd_n_m,sd_u_m or sd_x_m,sd_y_m,sd_z_m) and no assumed sigma given");
  }
  return l;
}

std::optional<PositionQuality> parse_quality(std::string_view text) {
  int n = 0;
  if (detail::parse_field_int(text, n)) {
    if (n < 1 || n > 7) return std::nullopt;
    return static_cast<PositionQuality>(n);
  }
  for (int q = 1; q <= 7; ++q) {
    if (to_string(static_cast<PositionQuality>(q)) == text) return static_cast<PositionQuality>(q);
  }
  return std::nullopt;
}

class CsvReader final : public detail::PositionLineReader {
 public:
  CsvReader(const std::string& source, const PositionReadOptions& options) : out_(source, options) {}

  void line(std::string_view line, std::size_t number) override {
    if (number == 1 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);  // a UTF-8 byte-order mark
    const std::string_view trimmed = detail::LineFields::trim(line);
    if (trimmed.empty() || trimmed == "\r" || trimmed.front() == '#') return;
    fields_.split_commas(trimmed);
    if (!layout_) {
      layout_ = parse_header(fields_, out_.source(), number, out_.options());
    } else {
      data_line(number);
    }
  }

  void take_records(std::vector<PositionRecord>& out) override { out_.take_records(out); }

  PositionLog end() override {
    if (!layout_) throw InputError(out_.source(), 0, "no header line naming the columns");
    return out_.finish();
  }

 private:
  bool number(Column c, double& v) const { return detail::parse_field_double(fields_[layout_->field[c]], v); }

  void data_line(std::size_t line) {
    const CsvLayout& l = *layout_;
    if (fields_.overflow() || fields_.size() != l.columns) return out_.reject("wrong column count", line);

    const bool utc = l.has(time_utc);
    const std::string_view time_text = fields_[l.field[utc ? time_utc : time_gpst]];
    Time t;
    if ((!utc && !time_text.empty() && (time_text.back() == 'Z' || time_text.back() == 'z')) ||
        time_text.size() < 19 || !parse_iso(time_text, utc ? TimeScale::utc : TimeScale::gpst, t)) {
      return out_.reject("bad time", line);
    }
    const Time gpst = to_gpst(t);

    const bool llh = l.has(lat_deg);
    double p[3];
    for (std::size_t k = 0; k < 3; ++k) {
      if (!number(static_cast<Column>((llh ? lat_deg : x_m) + k), p[k])) return out_.reject("unparsable number", line);
    }
    if (llh) {
      if (!(std::fabs(p[0]) <= 90.0)) return out_.reject("latitude out of range", line);
      if (!(std::fabs(p[1]) <= 180.0)) return out_.reject("longitude out of range", line);
    }

    const bool sd_enu = l.has(sd_e_m), sd_ecef = l.has(sd_x_m);
    double sd[3] = {out_.options().assumed_sigma_m, out_.options().assumed_sigma_m, out_.options().assumed_sigma_m};
    if (sd_enu || sd_ecef) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (!number(static_cast<Column>((sd_enu ? sd_e_m : sd_x_m) + k), sd[k])) return out_.reject("unparsable number", line);
        if (sd[k] < 0.0) return out_.reject("negative sd", line);
      }
    }
    const Eigen::Matrix3d cov = Eigen::Vector3d(sd[0] * sd[0], sd[1] * sd[1], sd[2] * sd[2]).asDiagonal();

    PositionQuality q = PositionQuality::fixed;
    if (l.has(quality)) {
      const auto parsed = parse_quality(fields_[l.field[quality]]);
      if (!parsed) return out_.reject("bad quality", line);
      q = *parsed;
    }
    int n = -1;
    if (l.has(satellites) && !fields_[l.field[satellites]].empty() &&
        (!detail::parse_field_int(fields_[l.field[satellites]], n) || n < 0)) {
      return out_.reject("bad satellite count", line);
    }

    if (llh) {
      const geodesy::Geodetic g{deg_to_rad(p[0]), deg_to_rad(p[1]), p[2]};
      if (sd_enu) return out_.add_geodetic(gpst, g, cov, q, n, line);
      return out_.add_ecef(gpst, geodesy::ecef_from_geodetic(g), cov, q, n, line, g);
    }
    const Eigen::Vector3d ecef(p[0], p[1], p[2]);
    if (!sd_enu) return out_.add_ecef(gpst, ecef, cov, q, n, line);
    const geodesy::Geodetic g = geodesy::geodetic_from_ecef(ecef);
    out_.add(gpst, ecef, cov, geodesy::enu_from_ecef(g.lat_rad, g.lon_rad).transpose(), q, n, line);
  }

  detail::PositionLogBuilder out_;
  std::optional<CsvLayout> layout_;
  detail::LineFields fields_;
};

}  // namespace

PositionLog parse_position_csv(std::string_view text, const std::string& source, const PositionReadOptions& options) {
  CsvReader reader(source, options);
  LineCursor lines(text);
  std::string_view line;
  while (lines.next(line)) reader.line(line, lines.number());
  return reader.end();
}

PositionLog read_position_csv(const std::string& path, const PositionReadOptions& options) {
  return parse_position_csv(read_text_file(path), path, options);
}

namespace detail {

std::unique_ptr<PositionLineReader> make_position_csv_reader(const std::string& source,
                                                             const PositionReadOptions& options) {
  return std::make_unique<CsvReader>(source, options);
}

}  // namespace detail

}  // namespace attcal::io
