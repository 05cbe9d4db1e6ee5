// SPDX-License-Identifier: MIT
#include "attcal/gnss/rinex_nav_reader.hpp"

#include <chrono>
#include <cmath>

#include "attcal/core/error.hpp"
#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/time_systems.hpp"
#include "line_source.hpp"
#include "rinex_fields.hpp"

namespace attcal::gnss {
namespace {

using detail::column;
using detail::Field;
using detail::is_blank;
using detail::LineSource;
using detail::parse_fortran_double;
using detail::parse_int;
using detail::trim;
using detail::trimmed;

constexpr std::int64_t kNsPerWeek = 7 * Time::kNsPerDay;
constexpr std::size_t kMaxValues = 3 + 4 * 7;
// A Keplerian record's week (GPS, Galileo, QZSS and NavIC weeks since 1980, BeiDou's since 2006)
// goes up to 9999 (the year 2171); its time of ephemeris lies in the week, s.
constexpr double kMaxWeek = 9999.0;
constexpr double kSecondsPerWeek = 604800.0;
// Orbits of navigation satellites lie between these radii (MEO 25 500 km to GEO 42 164 km; a
// record outside holds no real orbit), m; their eccentricities are small (QZSS's 0.075 the
// largest).
constexpr double kMinOrbitRadiusM = 1.0e7;
constexpr double kMaxOrbitRadiusM = 5.0e7;
constexpr double kMaxEccentricity = 0.5;

std::string_view label_of(std::string_view line) { return trim(column(line, 60, 20)); }

// The file's kind of records: RINEX 2 files hold one system; RINEX 3 files say, or are mixed.
struct FileKind {
  double version = 0.0;
  char system = 'M';  // G R E C J S I, or M
};

// A whole record: its satellite, epoch and the values of its lines in order (line 0 has 3).
struct Record {
  SatelliteId sat;
  Time toc;  // GPST
  std::array<double, kMaxValues> v{};
  std::size_t line = 0;
};

int orbit_lines(System s, double version) {
  switch (s) {
    case System::glonass: return version >= 3.05 ? 4 : 3;
    case System::sbas: return 3;
    default: return 7;
  }
}

TimeSystem time_system_of(System s) {
  switch (s) {
    case System::glonass: return TimeSystem::glonass_utc;
    case System::galileo: return TimeSystem::galileo;
    case System::beidou: return TimeSystem::beidou;
    case System::qzss: return TimeSystem::qzss;
    case System::navic: return TimeSystem::navic;
    default: return TimeSystem::gps;
  }
}

bool valid_date(int y, int mo, int d, int h, int mi) {
  namespace chr = std::chrono;
  if (y < 1980 || y > Time::kMaxYear || mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59) {
    return false;
  }
  return chr::year_month_day{chr::year{y} / chr::month{static_cast<unsigned>(mo)} / chr::day{static_cast<unsigned>(d)}}.ok();
}

// The GPST instant of a week-relative time, moved by whole weeks to within half a week of a
// reference (toc): writers disagree on the week of a toe near the week's end.
Time near(Time t, const Time& reference) {
  std::int64_t d = t.ns() - reference.ns();
  while (d > kNsPerWeek / 2) {
    t = Time(t.ns() - kNsPerWeek, TimeScale::gpst);
    d -= kNsPerWeek;
  }
  while (d < -kNsPerWeek / 2) {
    t = Time(t.ns() + kNsPerWeek, TimeScale::gpst);
    d += kNsPerWeek;
  }
  return t;
}

KeplerEphemeris kepler_from(const Record& r) {
  const auto& v = r.v;
  KeplerEphemeris k;
  k.sat = r.sat;
  k.toc = r.toc;
  k.af0 = v[0];
  k.af1 = v[1];
  k.af2 = v[2];
  k.iode = v[3];
  k.crs = v[4];
  k.delta_n = v[5];
  k.m0 = v[6];
  k.cuc = v[7];
  k.e = v[8];
  k.cus = v[9];
  k.sqrt_a = v[10];
  k.toe_seconds = v[11];
  k.cic = v[12];
  k.omega0 = v[13];
  k.cis = v[14];
  k.i0 = v[15];
  k.crc = v[16];
  k.omega = v[17];
  k.omega_dot = v[18];
  k.idot = v[19];
  k.week = static_cast<int>(std::lround(v[21]));
  k.accuracy_m = v[23];
  k.health = static_cast<int>(std::lround(v[24]));
  k.group_delay_s = {v[25], 0.0};
  k.transmission_seconds = v[27];
  switch (r.sat.system) {
    case System::galileo:
      k.galileo_data_sources = static_cast<int>(std::lround(v[20]));
      k.group_delay_s = {v[25], v[26]};
      k.fit_interval_h = constants::kGalileoFitHours;
      break;
    case System::beidou:
      k.group_delay_s = {v[25], v[26]};
      k.iodc = v[28];  // AODC
      k.fit_interval_h = constants::kBeidouFitHours;
      break;
    case System::qzss:
      k.iodc = v[26];
      // A flag (0: 2 h, 1: longer) in RINEX 3.04; some writers give hours.
      k.fit_interval_h = v[28] > 1.0 ? v[28] : (v[28] == 1.0 ? 2.0 * constants::kQzssDefaultFitHours
                                                             : constants::kQzssDefaultFitHours);
      break;
    default:  // GPS, NavIC
      k.iodc = v[26];
      k.fit_interval_h = v[28] > 0.0 ? v[28] : constants::kGpsDefaultFitHours;
      break;
  }
  const Time toe = r.sat.system == System::beidou ? gpst_from_bdt_week(k.week, k.toe_seconds)
                                                   : gpst_from_gps_week(k.week, k.toe_seconds);
  k.toe = near(toe, r.toc);
  k.line = r.line;
  return k;
}

GlonassEphemeris glonass_from(const Record& r) {
  const auto& v = r.v;
  GlonassEphemeris g;
  g.sat = r.sat;
  g.toe = r.toc;
  g.minus_tau_n = v[0];
  g.gamma_n = v[1];
  g.frame_time_s = v[2];
  g.position_m = Eigen::Vector3d(v[3], v[7], v[11]) * 1e3;  // km in the file
  g.velocity_mps = Eigen::Vector3d(v[4], v[8], v[12]) * 1e3;
  g.acceleration_mps2 = Eigen::Vector3d(v[5], v[9], v[13]) * 1e3;
  g.health = static_cast<int>(std::lround(v[6]));
  g.frequency_number = static_cast<int>(std::lround(v[10]));
  g.age_days = v[14];
  g.line = r.line;
  return g;
}

class NavParser {
 public:
  NavParser(LineSource& lines, const std::string& source) : lines_(lines), source_(source) {}

  NavData run() {
    out_.sources.push_back(source_);
    read_header();
    std::string_view line;
    while (next(line)) {
      if (is_blank(line)) continue;  // blank lines between records carry nothing
      if (!is_record_start(line)) {
        reject(lines_.number(), "line outside a record", "expected a record's epoch line");
        skip_to_record();
        continue;
      }
      read_record(line);
    }
    return std::move(out_);
  }

 private:
  bool v3() const { return kind_.version >= 3.0; }

  bool next(std::string_view& line) {
    if (!lines_.next(line)) return false;
    out_.lines = lines_.number();
    return true;
  }

  void reject(std::size_t line, std::string_view reason, std::string_view detail) {
    out_.report.add(source_, line, reason, detail);
  }

  bool is_record_start(std::string_view line) const {
    return v3() ? !line.empty() && line[0] != ' ' : !is_blank(column(line, 0, 2));
  }

  void skip_to_record() {
    std::string_view line;
    while (next(line)) {
      if (is_record_start(line)) {
        lines_.repeat();
        return;
      }
      if (!is_blank(line)) ++out_.report.skipped_lines;
    }
  }

  void read_header() {
    std::string_view line;
    if (!next(line)) throw InputError(source_, 0, "empty file: no RINEX header");
    if (label_of(line) != "RINEX VERSION / TYPE") {
      throw InputError(source_, 1, "not a RINEX file: the first line is not RINEX VERSION / TYPE");
    }
    double version = 0.0;
    if (detail::parse_fixed(column(line, 0, 9), version) != Field::ok || version < 2.0 || version >= 4.0) {
      throw InputError(source_, 1, "RINEX version '" + trimmed(column(line, 0, 9)) + "' is not 2.xx or 3.xx");
    }
    kind_.version = version;
    const std::string_view type = column(line, 20, 1);
    if (version >= 3.0) {
      if (type != "N") throw InputError(source_, 1, "not a navigation file (file type '" + std::string(type) + "')");
      const std::string_view sys = column(line, 40, 1);
      kind_.system = sys.empty() || sys == " " ? 'M' : sys[0];
    } else if (type == "N") {
      kind_.system = 'G';
    } else if (type == "G") {
      kind_.system = 'R';
    } else if (type == "H") {
      kind_.system = 'S';
    } else {
      throw InputError(source_, 1, "not a navigation file (file type '" + std::string(type) + "')");
    }
    while (true) {
      if (!next(line)) throw InputError(source_, lines_.number(), "the file ends before END OF HEADER");
      const std::string_view label = label_of(line);
      if (label == "END OF HEADER") return;
      header_record(line, label);
    }
  }

  bool four_values(std::string_view line, std::size_t from, std::size_t width, std::array<double, 4>& out) {
    for (std::size_t i = 0; i < 4; ++i) {
      out[i] = 0.0;
      if (parse_fortran_double(column(line, from + width * i, width), out[i]) == Field::bad) return false;
    }
    return true;
  }

  void header_record(std::string_view line, std::string_view label) {
    const std::size_t n = lines_.number();
    std::array<double, 4> c{};
    if (label == "IONOSPHERIC CORR") {
      const std::string type = trimmed(column(line, 0, 4));
      if (!four_values(line, 5, 12, c)) {
        reject(n, "malformed header record", "IONOSPHERIC CORR values");
        return;
      }
      auto set = [&](std::optional<KlobucharCoefficients>& k, bool alpha) {
        if (!k) k.emplace();
        (alpha ? k->alpha : k->beta) = c;
      };
      if (type == "GPSA") set(out_.gps_klobuchar, true);
      else if (type == "GPSB") set(out_.gps_klobuchar, false);
      else if (type == "QZSA") set(out_.qzss_klobuchar, true);
      else if (type == "QZSB") set(out_.qzss_klobuchar, false);
      else if (type == "BDSA") set(out_.beidou_klobuchar, true);
      else if (type == "BDSB") set(out_.beidou_klobuchar, false);
      else if (type == "GAL") out_.galileo_nequick = std::array<double, 3>{c[0], c[1], c[2]};
      else count_other("IONOSPHERIC CORR " + type);
    } else if (label == "ION ALPHA" || label == "ION BETA") {
      if (!four_values(line, 2, 12, c)) {
        reject(n, "malformed header record", std::string(label) + " values");
        return;
      }
      if (!out_.gps_klobuchar) out_.gps_klobuchar.emplace();
      (label == "ION ALPHA" ? out_.gps_klobuchar->alpha : out_.gps_klobuchar->beta) = c;
    } else if (label == "TIME SYSTEM CORR" || label == "DELTA-UTC: A0,A1,T,W") {
      TimeSystemCorrection t;
      const bool v3_layout = label == "TIME SYSTEM CORR";
      t.type = v3_layout ? trimmed(column(line, 0, 4)) : "GPUT";
      const bool ok = v3_layout ? parse_fortran_double(column(line, 5, 17), t.a0) == Field::ok &&
                                      parse_fortran_double(column(line, 22, 16), t.a1) == Field::ok &&
                                      parse_int(column(line, 38, 7), t.reference_seconds) == Field::ok &&
                                      parse_int(column(line, 45, 5), t.reference_week) == Field::ok
                                : parse_fortran_double(column(line, 3, 19), t.a0) == Field::ok &&
                                      parse_fortran_double(column(line, 22, 19), t.a1) == Field::ok &&
                                      parse_int(column(line, 41, 9), t.reference_seconds) == Field::ok &&
                                      parse_int(column(line, 50, 9), t.reference_week) == Field::ok;
      if (!ok) {
        reject(n, "malformed header record", std::string(label));
        return;
      }
      out_.time_corrections.push_back(t);
    } else if (label == "LEAP SECONDS") {
      int leap = 0;
      if (parse_int(column(line, 0, 6), leap) != Field::ok) {
        reject(n, "malformed header record", "LEAP SECONDS");
        return;
      }
      out_.leap_seconds = leap;
    } else if (label.empty()) {
      reject(n, "malformed header record", "header line without a label in columns 61-80");
    } else {
      count_other(label);
    }
  }

  void count_other(std::string_view label) {
    for (auto& [l, k] : out_.other_records) {
      if (l == label) {
        ++k;
        return;
      }
    }
    out_.other_records.emplace_back(std::string(label), 1);
  }

  // The epoch line of a record: satellite, epoch (on the system's time), three values.
  bool epoch_line(std::string_view line, Record& r, std::string& what) {
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    std::int64_t sec_ns = 0;
    std::size_t values_at = 0;
    if (v3()) {
      if (!parse_satellite(column(line, 0, 3), r.sat)) {
        what = "satellite '" + std::string(column(line, 0, 3)) + "'";
        return false;
      }
      int s = 0;
      if (parse_int(column(line, 4, 4), y) != Field::ok || parse_int(column(line, 9, 2), mo) != Field::ok ||
          parse_int(column(line, 12, 2), d) != Field::ok || parse_int(column(line, 15, 2), h) != Field::ok ||
          parse_int(column(line, 18, 2), mi) != Field::ok || parse_int(column(line, 21, 2), s) != Field::ok || s < 0 ||
          s > 60) {
        what = "epoch '" + trimmed(column(line, 4, 19)) + "'";
        return false;
      }
      sec_ns = s * Time::kNsPerSecond;
      values_at = 23;
    } else {
      int prn = 0;
      if (parse_int(column(line, 0, 2), prn) != Field::ok || prn < 1 || prn > kMaxPrn) {
        what = "satellite number '" + std::string(column(line, 0, 2)) + "'";
        return false;
      }
      System s = System::gps;
      system_from_letter(kind_.system, s);
      r.sat = {s, s == System::sbas && prn > 100 ? prn - 100 : prn};
      int yy = 0;
      if (parse_int(column(line, 3, 2), yy) != Field::ok || parse_int(column(line, 6, 2), mo) != Field::ok ||
          parse_int(column(line, 9, 2), d) != Field::ok || parse_int(column(line, 12, 2), h) != Field::ok ||
          parse_int(column(line, 15, 2), mi) != Field::ok || !detail::parse_seconds_ns(column(line, 17, 5), sec_ns)) {
        what = "epoch '" + trimmed(column(line, 3, 19)) + "'";
        return false;
      }
      y = yy >= 80 ? 1900 + yy : 2000 + yy;
      values_at = 22;
    }
    if (!valid_date(y, mo, d, h, mi)) {
      what = "epoch " + std::to_string(y) + "-" + std::to_string(mo) + "-" + std::to_string(d) + " is not a date";
      return false;
    }
    const Time t = gpst_from_calendar(CalendarTime{y, mo, d, h, mi, 0.0}, time_system_of(r.sat.system));
    r.toc = Time(t.ns() + sec_ns, TimeScale::gpst);
    for (std::size_t i = 0; i < 3; ++i) {
      if (parse_fortran_double(column(line, values_at + 19 * i, 19), r.v[i]) == Field::bad) {
        what = "value '" + trimmed(column(line, values_at + 19 * i, 19)) + "'";
        return false;
      }
    }
    return true;
  }

  void read_record(std::string_view first) {
    Record r;
    r.line = lines_.number();
    std::string what;
    if (v3() && !first.empty()) {
      System s;
      if (!system_from_letter(first[0], s)) {
        reject(r.line, "unknown satellite system", "record of system '" + std::string(1, first[0]) + "'");
        skip_to_record();
        return;
      }
    }
    if (!epoch_line(first, r, what)) {
      reject(r.line, "malformed navigation record", what);
      skip_to_record();
      return;
    }
    const int n = orbit_lines(r.sat.system, kind_.version);
    const std::size_t offset = v3() ? 4 : 3;
    std::string_view line;
    for (int k = 0; k < n; ++k) {
      if (!next(line)) {
        reject(r.line, "truncated last record", to_string(r.sat) + ": the file ends inside the record");
        return;
      }
      if (is_record_start(line)) {
        reject(r.line, "malformed navigation record",
               to_string(r.sat) + ": " + std::to_string(k) + " broadcast-orbit lines, " + std::to_string(n) + " expected");
        lines_.repeat();
        return;
      }
      for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t idx = 3 + 4 * static_cast<std::size_t>(k) + i;
        double x = 0.0;
        if (parse_fortran_double(column(line, offset + 19 * i, 19), x) == Field::bad) {
          reject(lines_.number(), "malformed navigation record",
                 to_string(r.sat) + ": value '" + trimmed(column(line, offset + 19 * i, 19)) + "'");
          skip_to_record();
          return;
        }
        if (idx < kMaxValues) r.v[idx] = x;
      }
    }
    // Week (field 21) and time of ephemeris (field 11) outside their ranges are no ephemeris:
    // they would overflow the time, or walk it week by week to the epoch line's.
    if (r.sat.system != System::glonass && r.sat.system != System::sbas &&
        !(r.v[21] >= 0.0 && r.v[21] <= kMaxWeek && r.v[11] >= 0.0 && r.v[11] <= kSecondsPerWeek)) {
      reject(r.line, "malformed navigation record",
             to_string(r.sat) + ": week " + std::to_string(r.v[21]) + ", time of ephemeris " + std::to_string(r.v[11]) + " s");
      return;
    }
    switch (r.sat.system) {
      case System::glonass: {
        const GlonassEphemeris g = glonass_from(r);
        const double radius = g.position_m.norm();
        if (!(radius > kMinOrbitRadiusM && radius < kMaxOrbitRadiusM)) {
          reject(r.line, "implausible ephemeris", to_string(r.sat) + ": orbit radius " + std::to_string(radius) + " m");
          return;
        }
        out_.glonass.push_back(g);
        break;
      }
      case System::sbas: ++out_.sbas_records; break;
      default: {
        const KeplerEphemeris k = kepler_from(r);
        const double a = k.sqrt_a * k.sqrt_a;
        if (!(a > kMinOrbitRadiusM && a < kMaxOrbitRadiusM) || !(k.e >= 0.0 && k.e < kMaxEccentricity)) {
          reject(r.line, "implausible ephemeris",
                 to_string(r.sat) + ": semi-major axis " + std::to_string(a) + " m, eccentricity " + std::to_string(k.e));
          return;
        }
        out_.kepler.push_back(k);
        break;
      }
    }
  }

  LineSource& lines_;
  const std::string& source_;
  FileKind kind_;
  NavData out_;
};

}  // namespace

NavData parse_rinex_nav(std::string_view text, const std::string& source) {
  LineSource lines(text);
  return NavParser(lines, source).run();
}

NavData read_rinex_nav(const std::string& path) {
  const auto lines = LineSource::open_file(path);
  return NavParser(*lines, path).run();
}

void merge_nav(NavData& into, NavData&& more) {
  into.sources.insert(into.sources.end(), more.sources.begin(), more.sources.end());
  if (!into.gps_klobuchar) into.gps_klobuchar = more.gps_klobuchar;
  if (!into.qzss_klobuchar) into.qzss_klobuchar = more.qzss_klobuchar;
  if (!into.beidou_klobuchar) into.beidou_klobuchar = more.beidou_klobuchar;
  if (!into.galileo_nequick) into.galileo_nequick = more.galileo_nequick;
  if (!into.leap_seconds) into.leap_seconds = more.leap_seconds;
  into.time_corrections.insert(into.time_corrections.end(), more.time_corrections.begin(), more.time_corrections.end());
  into.kepler.insert(into.kepler.end(), more.kepler.begin(), more.kepler.end());
  into.glonass.insert(into.glonass.end(), more.glonass.begin(), more.glonass.end());
  into.sbas_records += more.sbas_records;
  into.lines += more.lines;
  into.report.rejected.merge(more.report.rejected);
  for (auto& m : more.report.messages) {
    if (into.report.messages.size() < ReadReport::kMaxMessages) into.report.messages.push_back(std::move(m));
  }
  into.report.skipped_lines += more.report.skipped_lines;
  for (auto& [label, n] : more.other_records) {
    bool found = false;
    for (auto& [l, k] : into.other_records) {
      if (l == label) {
        k += n;
        found = true;
      }
    }
    if (!found) into.other_records.emplace_back(label, n);
  }
}

}  // namespace attcal::gnss
