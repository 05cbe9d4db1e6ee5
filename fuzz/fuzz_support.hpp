// SPDX-License-Identifier: MIT
#pragma once
// What every fuzz target shares: the fuzzer's bytes as text, a check that aborts (a finding) when
// a reader breaks a promise of its header, NMEA framing with a valid checksum, and the
// invariants of the position and sensor logs (position_record.hpp, sensor_log.hpp).
//
// A target feeds the bytes to the same parse_* function that the tool's read_* calls after
// reading the file (read_text_file), so the path under test is the tool's. InputError is a
// documented outcome for some inputs and is caught; any other exception, a sanitizer report, a
// failed check, a timeout or running out of memory is a finding.

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <string_view>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/position_record.hpp"
#include "attcal/io/sensor_log.hpp"
#include "attcal/io/text_file.hpp"

namespace attcal::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A broken promise: reported and aborted, so that libFuzzer keeps the input as a crash.
inline void check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

/// Runs f; InputError (the readers' documented refusal) is an accepted outcome.
template <class F>
void accepting_input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    check(!e.message().empty(), "an InputError says what is wrong");
  }
}

/// Lines as LineCursor counts them (the readers' own line numbering).
inline std::size_t count_lines(std::string_view text) {
  io::LineCursor cursor(text);
  std::string_view line;
  while (cursor.next(line)) {
  }
  return cursor.number();
}

/// "$" + body + "*HH" with the checksum of body: the fuzzer's fields get past the framing.
inline std::string nmea_line(std::string_view body) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const unsigned sum = io::nmea_checksum(body);
  std::string s;
  s.reserve(body.size() + 4);
  s += '$';
  s += body;
  s += '*';
  s += kHex[(sum >> 4) & 0xF];
  s += kHex[sum & 0xF];
  return s;
}

/// The input's lines, each a sentence "$" + address + "," + line + "*HH" (a '*', CR or LF inside
/// a line ends it there: the rest is not part of the sentence), joined by LF.
inline std::string nmea_log(std::string_view text, std::string_view address) {
  std::string out;
  io::LineCursor cursor(text);
  std::string_view line;
  while (cursor.next(line)) {
    line = line.substr(0, line.find_first_of("*\r"));
    std::string body(address);
    body += ',';
    body += line;
    out += nmea_line(body);
    out += '\n';
  }
  return out;
}

/// Every example line number of a tally lies in [1, lines] (0: no line).
inline void check_tally_lines(const RejectionTally& tally, std::size_t lines) {
  for (const auto& [reason, r] : tally.reasons()) {
    check(!reason.empty(), "a rejection has a reason");
    check(r.count >= r.examples.size(), "a reason counts at least its examples");
    for (std::size_t where : r.examples) check(where <= lines, "a rejection's line is in the text");
  }
}

/// position_record.hpp and position_log_builder.hpp: data_lines == records + rejected, every
/// record's line in the text, its ECEF radius within 100 km of the ellipsoid's radii, its
/// covariance finite, symmetric and with every eigenvalue >= sigma_floor_m^2 (less the
/// eigensolver's backward error, a few eps times the largest eigenvalue), and where it keeps the
/// coordinates it was read as, those in range and its ECEF point theirs.
inline void check_position_log(const io::PositionLog& log, std::string_view text, const io::PositionReadOptions& o) {
  const std::size_t lines = count_lines(text);
  check(log.data_lines == log.records.size() + log.rejected.total(), "data_lines == records + rejected");
  check(log.data_lines + log.auxiliary_lines <= lines, "data and auxiliary lines are lines of the text");
  check(log.variances_floored <= log.data_lines && log.covariances_repaired <= log.data_lines,
        "floored and repaired count data lines");
  check_tally_lines(log.rejected, lines);
  const double floor_m2 = o.sigma_floor_m * o.sigma_floor_m;
  constexpr double kMinRadius = 6'356'752.314 - 100'000.0, kMaxRadius = 6'378'137.0 + 100'000.0;
  for (const io::PositionRecord& r : log.records) {
    check(r.line >= 1 && r.line <= lines, "a record's line is in the text");
    check(r.ecef_m.allFinite(), "a record's position is finite");
    const double radius = r.ecef_m.norm();
    check(radius >= kMinRadius * (1 - 1e-12) && radius <= kMaxRadius * (1 + 1e-12),
          "a record's position is within 100 km of the ellipsoid");
    check(r.cov_ecef_m2.allFinite(), "a record's covariance is finite");
    check(r.cov_ecef_m2 == r.cov_ecef_m2.transpose(), "a record's covariance is symmetric");
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(r.cov_ecef_m2, Eigen::EigenvaluesOnly)
                                   .eigenvalues();
    const double tolerance = 64 * std::numeric_limits<double>::epsilon() * std::abs(ev.maxCoeff());
    check(ev.minCoeff() >= floor_m2 - tolerance, "a record's covariance eigenvalues are >= the floor");
    check(r.satellites >= -1, "a record's satellite count is -1 (unknown) or a count");
    if (r.geodetic) {
      check(std::abs(r.geodetic->lat_rad) <= 0.5 * kPi * (1 + 1e-15) && std::abs(r.geodetic->lon_rad) <= kPi * (1 + 1e-15),
            "a record's latitude and longitude are in range");
      check(r.ecef_m == geodesy::ecef_from_geodetic(*r.geodetic), "a record's position is that of its coordinates");
    }
  }
}

/// sensor_log.hpp: every line read (LineCursor's count), lines_read == lines_used + rejected,
/// each sample from a line of the text, with at least one angle, heading in [0, 2 pi), pitch and
/// roll within +-90 deg (the readers' range; the default convention changes no range).
inline void check_sensor_log(const io::SensorLog& log, std::string_view text) {
  const std::size_t lines = count_lines(text);
  check(log.lines_read == lines, "every line is read");
  check(log.lines_read == log.lines_used + log.rejected.total(), "lines_read == lines_used + rejected");
  check(log.samples.size() <= log.lines_used, "samples come from used lines");
  check(log.unchecked <= log.samples.size() && log.angles_voided <= log.samples.size(),
        "unchecked and voided count samples");
  check_tally_lines(log.rejected, lines);
  constexpr double kRightAngle = std::numbers::pi / 2 * (1 + 1e-15);
  for (const attitude::AttitudeSample& s : log.samples) {
    check(s.line >= 1 && s.line <= lines, "a sample's line is in the text");
    check(s.has_heading() || s.has_pitch() || s.has_roll(), "a sample has an angle");
    check(!s.has_heading() || (s.heading_rad >= 0.0 && s.heading_rad < 2 * std::numbers::pi),
          "heading in [0, 2 pi)");
    check(!s.has_pitch() || std::abs(s.pitch_rad) <= kRightAngle, "pitch within 90 deg");
    check(!s.has_roll() || std::abs(s.roll_rad) <= kRightAngle, "roll within 90 deg");
  }
}

/// Parses a sensor log with the given options and checks it.
inline void parse_and_check_sensor_log(std::string_view text, const io::SensorReadOptions& o) {
  accepting_input_error([&] { check_sensor_log(io::parse_sensor_log(text, "fuzz", o), text); });
}

}  // namespace attcal::fuzz
