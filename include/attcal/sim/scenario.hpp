// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A simulated sea trial, as read from a scenario file (docs/scenario.md; a commented example in
/// data/scenarios/paper.toml). Every field has a documented default; the defaults together are a
/// paper-like trial: the four antennas of the paper's Table 1 on a vessel at 5-12 knots off Kish
/// Island, an attitude sensor whose errors are the paper's Table 3.
///
/// Units and conventions are those of the file: degrees, knots, metres, seconds; attitude angles
/// in the marine convention (heading clockwise from true north, pitch bow up, roll starboard down
/// = port up); body-frame (BF) coordinates x starboard, y forward, z up, origin antenna 1.
/// Validation (IsValid) rejects values outside the documented ranges; nothing is silently
/// replaced.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/time/time.hpp"

namespace attcal::sim {

/// Heading, pitch and roll in degrees (marine convention), one value per angle.
struct AngleTriple {
  double heading = 0.0;
  double pitch = 0.0;
  double roll = 0.0;
  friend bool operator==(const AngleTriple&, const AngleTriple&) = default;
};

/// [trial]: when, where and how long, and the GNSS output rate.
struct TrialConfig {
  std::uint64_t seed = 1;  ///< seed of every random draw (random.hpp)
  /// Start of the trial (UTC, on a whole millisecond). GNSS epochs are on GPST from the same
  /// instant; the GPST - UTC offset comes from the leap-second table.
  Time start_utc = Time::from_calendar({2018, 11, 20, 6, 30, 0.0}, TimeScale::utc);
  double duration_s = 600.0;   ///< (0, 86400]
  double gnss_rate_hz = 1.0;   ///< [1, 20]; 1000 / rate must be a whole number of milliseconds
  double lat_deg = 26.53;      ///< latitude of antenna 1 at the start, degrees north, (-80, 80)
  double lon_deg = 53.98;      ///< longitude of antenna 1 at the start, degrees east
  double height_m = 0.0;       ///< ellipsoidal height of antenna 1 (constant, no heave), metres
  friend bool operator==(const TrialConfig&, const TrialConfig&) = default;
};

/// One leg of the route: a straight run at a constant course and speed.
struct RouteLeg {
  double heading_deg = 0.0;  ///< course over ground, degrees clockwise from true north, [0, 360)
  double speed_kn = 8.0;     ///< speed over ground, knots, (0, 30]
  double duration_s = 0.0;   ///< time on the leg (s); exactly one of duration_s, length_m is > 0
  double length_m = 0.0;     ///< length of the leg (m), run at speed_kn
  friend bool operator==(const RouteLeg&, const RouteLeg&) = default;
};

/// [route]: legs joined by turns. Between two legs the vessel turns the shorter way at
/// turn_rate_deg_s while its speed changes linearly from one leg's to the next; after the last
/// leg it holds that leg's course and speed until the trial ends.
struct RouteConfig {
  double turn_rate_deg_s = 1.5;  ///< (0, 3]
  std::vector<RouteLeg> legs = {
      {30.0, 8.0, 100.0, 0.0},
      {120.0, 10.0, 0.0, 600.0},
      {250.0, 6.0, 90.0, 0.0},
      {340.0, 11.0, 100.0, 0.0},
  };
  friend bool operator==(const RouteConfig&, const RouteConfig&) = default;
};

/// One sinusoid of sea-state motion: amplitude * sin(2 pi t / period + phase), t from the start.
struct MotionComponent {
  double amplitude_deg = 0.0;  ///< >= 0
  double period_s = 8.0;       ///< [1, 3600]
  double phase_deg = 0.0;
  friend bool operator==(const MotionComponent&, const MotionComponent&) = default;
};

/// [motion]: roll, pitch and yaw as sums of sinusoids about a static heel and trim. Yaw is added
/// to the route's course to give the heading. The sum of each axis's amplitudes plus its offset
/// must stay below 45 degrees.
struct MotionConfig {
  double roll_offset_deg = 0.0;   ///< static heel, + starboard down
  double pitch_offset_deg = 0.0;  ///< static trim, + bow up
  std::vector<MotionComponent> roll = {{2.5, 7.5, 0.0}, {0.8, 4.6, 35.0}, {1.2, 12.0, 80.0}};
  std::vector<MotionComponent> pitch = {{1.0, 6.2, 20.0}, {0.4, 4.1, 110.0}};
  std::vector<MotionComponent> yaw = {{0.6, 10.5, 50.0}, {0.3, 14.0, 200.0}};
  friend bool operator==(const MotionConfig&, const MotionConfig&) = default;
};

/// One antenna: a name (used for its file, gnss/NAME.pos) and its surveyed BF coordinates.
struct AntennaSpec {
  std::string name;       ///< letters, digits, '-', '_' and '.'
  Eigen::Vector3d xyz_m;  ///< BF (x starboard, y forward, z up), metres; the first is the origin
  friend bool operator==(const AntennaSpec&, const AntennaSpec&) = default;
};

/// [antennas]: the true BF coordinates, and what the survey file says of them.
struct AntennaConfig {
  double sigma_m = 0.005;     ///< survey precision written to survey.toml (1 sigma), (0, 1] m
  bool survey_error = false;  ///< when true, the coordinates written to survey.toml carry an
                              ///< error drawn with sigma_m (not on antenna 1, the origin)
  /// The paper's Table 1.
  std::vector<AntennaSpec> antennas = {
      {"A1", {0.0, 0.0, 0.0}},
      {"A2", {0.1993, 14.3875, -0.0024}},
      {"A3", {15.0519, 0.1483, -0.1075}},
      {"A4", {14.8971, 14.2538, 0.8699}},
  };
  friend bool operator==(const AntennaConfig&, const AntennaConfig&) = default;
};

/// [gnss_errors]: errors of each antenna's position, resolved east, north, up (metres, 1 sigma).
/// An antenna's error at an epoch is white + multipath (its own first-order Gauss-Markov process)
/// + common mode (one Gauss-Markov process shared by all antennas) + on float epochs a further
/// white error. The .pos sd columns report the white, multipath and float parts (what differs
/// between antennas); the common-mode part cancels in baselines and is not reported.
struct GnssErrorConfig {
  Eigen::Vector3d sigma_enu_m{0.002, 0.002, 0.004};  ///< white noise, >= 0
  /// Correlation coefficients of the white (and float) noise between axes, (-1, 1), forming a
  /// positive-definite matrix; named as RTKLIB's sdne, sdeu, sdun columns.
  double correlation_ne = -0.1;
  double correlation_eu = 0.2;
  double correlation_un = -0.3;
  Eigen::Vector3d multipath_sigma_enu_m{0.0015, 0.0015, 0.003};  ///< >= 0
  double multipath_correlation_time_s = 30.0;  ///< >= 0; 0 makes it white
  Eigen::Vector3d common_mode_sigma_enu_m{0.01, 0.01, 0.02};     ///< >= 0
  double common_mode_correlation_time_s = 600.0;  ///< >= 0; 0 makes it white
  double float_fraction = 0.01;  ///< probability of a float epoch (Q = 2) per antenna, [0, 1)
  Eigen::Vector3d float_sigma_enu_m{0.05, 0.05, 0.10};  ///< extra white noise on float epochs
  double missing_fraction = 0.005;  ///< probability of a missing epoch per antenna, [0, 1)
  friend bool operator==(const GnssErrorConfig&, const GnssErrorConfig&) = default;
};

/// The attitude sensor's output format (FORMATS.md).
enum class SensorFormat {
  pashr,  ///< $PASHR with its own UTC time of day (§2.1), file mru/mru.nmea
  psxn,   ///< $PSXN,23 behind a logger time tag "YYYY-MM-DDThh:mm:ss.ssssssZ " (§2.5, §4)
  tss1,   ///< TSS1 25-character string behind a logger time tag (§2.2), file mru/mru.tss
  csv,    ///< time_utc,heading_deg,pitch_deg,roll_deg (or time_gpst,...), file mru/mru.csv
};

/// How the sensor defines roll (FORMATS.md §5.2).
enum class RollDefinition {
  euler,  ///< Tate-Bryant, the library's (and the GNSS solution's) convention
  tss,    ///< roll_tss = asin(sin(roll) cos(pitch)), measured from the horizontal plane
};

/// [sensor]: the attitude sensor under test and its errors.
///
/// A reading stamped t shows the true attitude at t - latency_s, through the mounting
/// misalignment (the sensor frame S is BF rotated by R(misalignment): R_ll->S = R_mis R_ll->bf),
/// in the sensor's roll definition, with pitch and roll scaled by (1 + scale_error), plus bias,
/// plus white noise. Heading is wrapped to [0, 360).
struct SensorConfig {
  SensorFormat format = SensorFormat::psxn;
  double rate_hz = 33.333;  ///< (0, 1000]; interval 1 / rate rounded to the millisecond (0.030 s)
  double first_stamp_offset_s = 0.011;  ///< first stamp after the start, [0, interval)
  TimeScale time_scale = TimeScale::utc;  ///< scale of the stamps
  int decimals = 2;  ///< decimals of the angles in PASHR, PSXN and CSV, [0, 6] (TSS1: 0.01 deg)
  RollDefinition roll_definition = RollDefinition::euler;
  /// Table 3's means (sensor - GNSS): 17'48.84", 7'24.60", 51.12".
  AngleTriple bias_deg{0.2969, 0.1235, 0.0142};
  /// Table 3's standard deviations: 27'19.80", 1'25.32", 7'40.44". >= 0.
  AngleTriple noise_deg{0.4555, 0.0237, 0.1279};
  double latency_s = 0.0;  ///< [-1, 1]
  AngleTriple misalignment_deg{};  ///< each within +-10 degrees
  double scale_error = 0.0;        ///< on pitch and roll, (-0.1, 0.1)
  int dropout_count = 2;           ///< gaps with no output, >= 0
  double dropout_length_s = 1.5;   ///< length of each gap; count * length <= duration / 2
  double corrupted_fraction = 0.002;  ///< probability that a written line is corrupted, [0, 0.5]
  AngleTriple nominal_arcsec{360.0, 180.0, 180.0};  ///< for survey.toml, > 0
  double declared_latency_s = 0.0;  ///< the latency written to survey.toml (what is "known")
  friend bool operator==(const SensorConfig&, const SensorConfig&) = default;
};

/// [rinex]: raw GNSS instead of positions. With it, each antenna gets a RINEX 3.04 observation
/// file computed from a real broadcast navigation file (rinex_observation_model.hpp), and
/// survey.toml points at them ([gnss] format = "rinex"); without it, .pos positions as before.
/// Noise and multipath scale with elevation as sigma / sin(el); sigmas are at the zenith.
struct RinexConfig {
  bool enabled = false;  ///< the scenario has a [rinex] table
  /// Broadcast navigation file (RINEX 3, GPS/Galileo ephemerides and the GPS Klobuchar
  /// coefficients); relative paths are taken from the scenario file's folder. Required.
  std::string navigation;
  /// Signals written, as system letter + RINEX band + attribute; each gives C, L and D
  /// observations. G and E only; the systems written are those named here.
  std::vector<std::string> signals = {"G1C", "G2W", "E1C", "E7Q"};
  double elevation_mask_deg = 10.0;         ///< at each antenna's local level, [1, 60]
  double code_sigma_m = 0.3;                ///< white code noise at the zenith, [0, 10]
  double phase_sigma_m = 0.002;             ///< white phase noise at the zenith, [0, 0.05]
  double code_multipath_m = 0.5;            ///< Gauss-Markov code multipath at the zenith, [0, 10]
  double phase_multipath_m = 0.003;         ///< Gauss-Markov phase multipath at the zenith, [0, 0.05]
  double multipath_correlation_time_s = 60.0;  ///< (0, 86400]
  double clock_bias_max_s = 1e-3;   ///< each receiver's clock bias is uniform in +-this, [0, 1e-3]
  double clock_drift_max = 1e-8;    ///< each receiver's drift is uniform in +-this, s/s, [0, 1e-6]
  int slips_per_antenna = 3;        ///< cycle slips injected per antenna, [0, 1000]
  double slip_lli_fraction = 0.5;   ///< probability that a slip sets the LLI bit, [0, 1]
  friend bool operator==(const RinexConfig&, const RinexConfig&) = default;
};

struct Scenario {
  TrialConfig trial;
  RouteConfig route;
  MotionConfig motion;
  AntennaConfig antennas;
  GnssErrorConfig gnss_errors;
  SensorConfig sensor;
  RinexConfig rinex;

  /// True when every field is inside its documented range. Otherwise false, with the first
  /// problem, naming the key as in the scenario file, in *why (when why is not null).
  bool IsValid(std::string* why) const;

  friend bool operator==(const Scenario&, const Scenario&) = default;
};

/// Reads a scenario file (TOML, docs/scenario.md). Keys left out keep their defaults; a list
/// given (route legs, motion components, antennas) replaces the default list. Throws InputError
/// "path:line: ..." for malformed TOML, an unknown key or a value of the wrong type, and
/// "path:line: ..." for a value outside its range (IsValid; the line of the offending key, or
/// "path: ..." when the value is a default).
Scenario read_scenario(const std::string& path);

/// As read_scenario, from the file's text held in memory; `path` names it in errors.
Scenario parse_scenario(std::string_view text, const std::string& path);

/// "pashr", "psxn", "tss1", "csv".
std::string_view to_string(SensorFormat f);
/// "euler", "tss".
std::string_view to_string(RollDefinition r);

/// The GNSS interval (1 / gnss_rate_hz) in whole milliseconds, 0 when it is not a whole number.
std::int64_t gnss_interval_ms(const TrialConfig& trial);
/// The sensor interval (1 / rate_hz rounded to the millisecond), milliseconds.
std::int64_t sensor_interval_ms(const SensorConfig& sensor);

}  // namespace attcal::sim
