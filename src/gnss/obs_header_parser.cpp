// SPDX-License-Identifier: MIT
#include "obs_header_parser.hpp"

#include <algorithm>

#include "attcal/core/error.hpp"
#include "rinex_fields.hpp"

namespace attcal::gnss::detail {
namespace {

constexpr std::size_t kLabelColumn = 60;

std::string_view label_of(std::string_view line) { return trim(column(line, kLabelColumn, 20)); }

bool parse_calendar_fields(std::string_view line, CalendarTime& c, std::int64_t& second_ns) {
  return parse_int(column(line, 0, 6), c.year) == Field::ok && parse_int(column(line, 6, 6), c.month) == Field::ok &&
         parse_int(column(line, 12, 6), c.day) == Field::ok && parse_int(column(line, 18, 6), c.hour) == Field::ok &&
         parse_int(column(line, 24, 6), c.minute) == Field::ok && parse_seconds_ns(column(line, 30, 13), second_ns) &&
         c.year >= 1980 && c.year <= Time::kMaxYear && c.month >= 1 && c.month <= 12 && c.day >= 1 && c.day <= 31 &&
         c.hour >= 0 && c.hour <= 23 && c.minute >= 0 && c.minute <= 59;
}

bool parse_xyz(std::string_view line, Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    if (parse_fixed(column(line, static_cast<std::size_t>(14 * i), 14), v[i]) != Field::ok) return false;
  }
  return true;
}

}  // namespace

void ObsHeaderParser::first_line(std::string_view line, std::size_t number) {
  if (label_of(line) != "RINEX VERSION / TYPE") {
    throw InputError(source_, number, "not a RINEX file: the first line is not RINEX VERSION / TYPE");
  }
  double version = 0.0;
  if (parse_fixed(column(line, 0, 9), version) != Field::ok || version < 2.0 || version >= 4.0) {
    throw InputError(source_, number, "RINEX version '" + trimmed(column(line, 0, 9)) + "' is not 2.xx or 3.xx");
  }
  const std::string_view type = column(line, 20, 1);
  if (type != "O") {
    throw InputError(source_, number, "not an observation file (file type '" + std::string(type) + "')");
  }
  h_.version = version;
  const std::string_view sys = column(line, 40, 1);
  h_.system_letter = sys.empty() || sys == " " ? 'G' : sys[0];
  System s;
  if (h_.system_letter != 'M' && !system_from_letter(h_.system_letter, s)) {
    throw InputError(source_, number, "unknown satellite system '" + std::string(sys) + "'");
  }
  // RINEX 2: "GLO" for GLONASS-only files, GPS time otherwise (TIME OF FIRST OBS may say).
  h_.time_system = h_.system_letter == 'R' ? TimeSystem::glonass_utc : TimeSystem::gps;
}

void ObsHeaderParser::fail(std::size_t number, const std::string& what, ReadReport& report, bool in_data) const {
  if (in_data) {
    report.add(source_, number, "malformed header record in data", what);
  } else {
    report.add(source_, number, "malformed header record", what);
  }
}

void ObsHeaderParser::count_other(std::string_view label) {
  for (auto& [l, n] : h_.other_records) {
    if (l == label) {
      ++n;
      return;
    }
  }
  h_.other_records.emplace_back(std::string(label), 1);
}

// SYS / # / OBS TYPES: A1,2X,I3,13(1X,A3); continuation 6X,13(1X,A3).
bool ObsHeaderParser::obs_types_v3(std::string_view line, bool continuation) {
  if (!continuation) {
    if (!system_from_letter(column(line, 0, 1).empty() ? '?' : line[0], types_system_)) return false;
    if (parse_int(column(line, 3, 3), types_expected_) != Field::ok || types_expected_ < 1 || types_expected_ > 200) {
      return false;
    }
    h_.codes[static_cast<std::size_t>(system_index(types_system_))].clear();
  }
  auto& list = h_.codes[static_cast<std::size_t>(system_index(types_system_))];
  for (int i = 0; i < 13 && types_expected_ > 0; ++i, --types_expected_) {
    ObsCode code;
    if (!ObsCode::parse(trim(column(line, static_cast<std::size_t>(7 + 4 * i), 3)), code, true)) {
      return false;
    }
    list.push_back(std::move(code));
  }
  return true;
}

// # / TYPES OF OBSERV: I6,9(4X,A2); continuation 6X,9(4X,A2). One list for every system.
bool ObsHeaderParser::obs_types_v2(std::string_view line, bool continuation) {
  if (!continuation) {
    if (parse_int(column(line, 0, 6), types_expected_) != Field::ok || types_expected_ < 1 || types_expected_ > 99) {
      return false;
    }
    for (auto& l : h_.codes) l.clear();
  }
  for (int i = 0; i < 9 && types_expected_ > 0; ++i, --types_expected_) {
    ObsCode code;
    if (!ObsCode::parse(trim(column(line, static_cast<std::size_t>(10 + 6 * i), 2)), code, false) || code.text.size() != 2) {
      return false;
    }
    for (auto& l : h_.codes) l.push_back(code);
  }
  return true;
}

// GLONASS SLOT / FRQ #: I3,1X,8(A1,I2.2,1X,I2,1X); continuation 4X,8(...).
bool ObsHeaderParser::glonass_slots(std::string_view line, bool continuation) {
  if (!continuation) {
    if (parse_int(column(line, 0, 3), slots_expected_) != Field::ok || slots_expected_ < 0) return false;
  }
  for (int i = 0; i < 8 && slots_expected_ > 0; ++i, --slots_expected_) {
    const std::size_t at = static_cast<std::size_t>(4 + 7 * i);
    SatelliteId sat;
    int k = 0;
    if (!parse_satellite(column(line, at, 3), sat) || sat.system != System::glonass ||
        parse_int(column(line, at + 4, 2), k) != Field::ok || k < -7 || k > 6) {
      return false;
    }
    h_.glonass_frequency[static_cast<std::size_t>(sat.prn)] = k;
  }
  return true;
}

bool ObsHeaderParser::line(std::string_view line, std::size_t number, ReadReport& report, bool in_data) {
  const std::string_view label = label_of(line);
  const bool v3 = h_.version >= 3.0;
  const bool type_continuation = types_expected_ > 0;
  if (type_continuation && label != (v3 ? "SYS / # / OBS TYPES" : "# / TYPES OF OBSERV")) {
    const std::string what = "observation type list ends " + std::to_string(types_expected_) + " codes early";
    if (!in_data) throw InputError(source_, number, what);
    types_expected_ = 0;
    fail(number, what, report, in_data);
  }
  if (slots_expected_ > 0 && label != "GLONASS SLOT / FRQ #") slots_expected_ = 0;
  if (label == "END OF HEADER") return true;

  if (label == "COMMENT") {
    h_.comments.push_back(trimmed(column(line, 0, 60)));
  } else if (label == "SYS / # / OBS TYPES" || label == "# / TYPES OF OBSERV") {
    const bool ok = v3 ? label == "SYS / # / OBS TYPES" && obs_types_v3(line, type_continuation)
                       : label == "# / TYPES OF OBSERV" && obs_types_v2(line, type_continuation);
    if (!ok) {
      const std::string what = "malformed observation type list '" + trimmed(column(line, 0, 60)) + "'";
      if (!in_data) throw InputError(source_, number, what);
      types_expected_ = 0;
      fail(number, what, report, in_data);
    }
  } else if (label == "PGM / RUN BY / DATE") {
    h_.program = trimmed(column(line, 0, 20));
    h_.run_by = trimmed(column(line, 20, 20));
    h_.date = trimmed(column(line, 40, 20));
  } else if (label == "MARKER NAME") {
    h_.marker_name = trimmed(column(line, 0, 60));
  } else if (label == "MARKER NUMBER") {
    h_.marker_number = trimmed(column(line, 0, 20));
  } else if (label == "MARKER TYPE") {
    h_.marker_type = trimmed(column(line, 0, 20));
  } else if (label == "OBSERVER / AGENCY") {
    h_.observer = trimmed(column(line, 0, 20));
    h_.agency = trimmed(column(line, 20, 40));
  } else if (label == "REC # / TYPE / VERS") {
    h_.receiver_number = trimmed(column(line, 0, 20));
    h_.receiver_type = trimmed(column(line, 20, 20));
    h_.receiver_version = trimmed(column(line, 40, 20));
  } else if (label == "ANT # / TYPE") {
    h_.antenna_number = trimmed(column(line, 0, 20));
    h_.antenna_type = trimmed(column(line, 20, 20));
  } else if (label == "APPROX POSITION XYZ") {
    Eigen::Vector3d v;
    if (parse_xyz(line, v)) {
      h_.approx_position_ecef_m = v;
    } else {
      fail(number, "APPROX POSITION XYZ is not three numbers", report, in_data);
    }
  } else if (label == "ANTENNA: DELTA H/E/N") {
    Eigen::Vector3d v;
    if (parse_xyz(line, v)) {
      h_.antenna_delta_hen_m = v;
    } else {
      fail(number, "ANTENNA: DELTA H/E/N is not three numbers", report, in_data);
    }
  } else if (label == "INTERVAL") {
    double dt = 0.0;
    if (parse_fixed(column(line, 0, 10), dt) == Field::ok && dt >= 0.0) {
      h_.interval_s = dt;
    } else {
      fail(number, "INTERVAL is not a number of seconds", report, in_data);
    }
  } else if (label == "TIME OF FIRST OBS" || label == "TIME OF LAST OBS") {
    CalendarTime c;
    std::int64_t ns = 0;
    TimeSystem ts = h_.time_system;
    const std::string_view ts_text = trim(column(line, 48, 3));
    if (!parse_calendar_fields(line, c, ns) || (!ts_text.empty() && !parse_time_system(ts_text, ts))) {
      const std::string what = std::string(label) + " is malformed";
      // The time system of every epoch comes from TIME OF FIRST OBS.
      if (label == "TIME OF FIRST OBS" && !in_data) throw InputError(source_, number, what);
      fail(number, what, report, in_data);
    } else {
      if (label == "TIME OF FIRST OBS") h_.time_system = ts;
      c.second = 0.0;
      const Time t = gpst_from_calendar(c, ts);
      (label == "TIME OF FIRST OBS" ? h_.first_obs : h_.last_obs) = Time(t.ns() + ns, TimeScale::gpst);
    }
  } else if (label == "LEAP SECONDS") {
    int n = 0;
    if (parse_int(column(line, 0, 6), n) == Field::ok) {
      h_.leap_seconds = n;
    } else {
      fail(number, "LEAP SECONDS is not a number", report, in_data);
    }
  } else if (label == "SIGNAL STRENGTH UNIT") {
    h_.signal_strength_unit = trimmed(column(line, 0, 20));
  } else if (label == "GLONASS SLOT / FRQ #") {
    if (!glonass_slots(line, slots_expected_ > 0)) {
      slots_expected_ = 0;
      fail(number, "malformed GLONASS slot / frequency list", report, in_data);
    }
  } else if (label == "RINEX VERSION / TYPE") {
    fail(number, "RINEX VERSION / TYPE again", report, in_data);
  } else if (label.empty()) {
    fail(number, "header line without a label in columns 61-80", report, in_data);
  } else {
    count_other(label);
  }
  return false;
}

void ObsHeaderParser::finish(std::size_t number) const {
  const bool any = std::any_of(h_.codes.begin(), h_.codes.end(), [](const auto& l) { return !l.empty(); });
  if (!any) throw InputError(source_, number, "the header declares no observation types");
}

}  // namespace attcal::gnss::detail
