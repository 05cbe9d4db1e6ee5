// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The survey file (TOML), read and validated in one place into a plain struct. design.md is
/// the contract; docs/survey-file.md the reference, its key tables rendered from the definitions
/// the parser validates against (survey_schema.hpp). Relative paths are relative to the file and
/// are resolved here. Unknown keys and wrong types are errors naming the file and line.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "attcal/io/position_record.hpp"
#include "attcal/time/time.hpp"

namespace attcal::io {

struct SurveyAntenna {
  std::string name;
  /// Surveyed coordinates in the paper's BF frame (x starboard, y forward, z up), metres,
  /// whatever frame the file states (converted here).
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();
  std::string positions;     ///< resolved path of the antenna's position file (gnss.format != rinex)
  std::string observations;  ///< resolved path of its RINEX observation file (gnss.format == rinex)
  std::size_t line = 0;   ///< line of the antenna's table in the survey file

  bool operator==(const SurveyAntenna&) const = default;
};

/// What the antennas' GNSS files are: positions (RTKLIB .pos, NMEA, CSV), or raw RINEX
/// observations from which the carrier-phase baselines are computed (trial/raw_gnss.hpp).
enum class GnssFormat { rtklib_pos, nmea, csv, rinex };

/// How the per-antenna position covariances combine into the baselines' covariance.
enum class BaselineCovariance {
  correlated,   ///< C(l_i, l_j) = C_1 + [i = j] C_i: rigorous (method.md item 6)
  independent,  ///< C(l_i, l_j) = [i = j] (C_1 + C_i): the paper's block-diagonal model
};

struct GnssSection {
  GnssFormat format = GnssFormat::rtklib_pos;
  /// Worst accepted solution: fixed only, or fixed and float.
  PositionQuality min_quality = PositionQuality::fixed;
  /// Antennas' epochs closer than this are one epoch, seconds.
  double max_time_offset_s = 0.005;
  BaselineCovariance covariance = BaselineCovariance::correlated;
  /// Variance floor for solutions that print 0 (RTKLIB), metres.
  double sigma_floor_m = 0.001;
  /// UTC date for NMEA files without ZDA.
  std::optional<CalendarTime> date;

  // format = rinex only: the carrier-phase baselines (gnss/baseline_filter.hpp).
  std::vector<std::string> navigation;  ///< resolved paths of the broadcast navigation files
  double elevation_mask_deg = 15.0;     ///< [0, 90), degrees
  std::string systems = "GRECJ";        ///< RINEX system letters, of G R E C J I
  std::vector<std::string> signals;     ///< RINEX signal codes with the system letter ("G1C"); empty: all
  bool kinematic = true;                ///< the antennas move (false: a static pair at the dock)
  /// With kinematic: seconds from the first epoch during which the antennas stand still (a
  /// static start at the dock), [0, 86400].
  double static_start_s = 0.0;
  double ratio_threshold = 3.0;         ///< LAMBDA's ratio test, [1, 1000]
  /// ambiguity_mode "fix-and-hold": accepted integers fed back to the float filter (false:
  /// "continuous"; gnss/baseline_filter.hpp).
  bool hold_ambiguities = true;
  /// Fixed candidates are tested against the surveyed [antennas] (gnss/rigid_body_check.hpp).
  bool rigid_body = true;
  std::size_t line = 0;  ///< line of the [gnss] table, 0 when the file has none

  bool operator==(const GnssSection&) const = default;
};

struct AdjustmentSection {
  double significance = 0.05;          ///< global chi-square test
  double outlier_significance = 0.001; ///< data snooping, per antenna
  int max_iterations = 10;
  /// Re-solve without an antenna that data snooping rejects (n >= 4).
  bool exclude_outliers = true;
  /// Largest accepted predicted sd of any angle, degrees: weaker epochs are rejected
  /// (attitude::GaussHelmertOptions::max_angle_sd_rad).
  double max_angle_sd_deg = 1.0;

  bool operator==(const AdjustmentSection&) const = default;
};

enum class SensorLogFormat { nmea, tss1, csv };
enum class SensorRoll { euler, tss };
enum class SensorTimeSource { automatic, sentence, logger };

struct SensorSection {
  std::string file;  ///< resolved path
  SensorLogFormat format = SensorLogFormat::nmea;
  TimeScale time_scale = TimeScale::utc;
  SensorTimeSource time_source = SensorTimeSource::automatic;
  double latency_s = 0.0;  ///< known latency, subtracted from the sensor's stamps
  double max_gap_s = 0.2;  ///< no interpolation across larger gaps
  /// Manufacturer's accuracy (1 sigma? RMS as specified), arc seconds.
  double nominal_heading_arcsec = 360.0;
  double nominal_pitch_arcsec = 180.0;
  double nominal_roll_arcsec = 180.0;
  bool flip_heading = false, flip_pitch = false, flip_roll = false;
  double heading_offset_deg = 0.0;  ///< added to the sensor's heading
  SensorRoll roll_definition = SensorRoll::euler;
  std::optional<CalendarTime> date;  ///< UTC date for time-of-day sentences without a logger tag

  bool operator==(const SensorSection&) const = default;
};

/// [reference]: another attitude source (an INS, a second gyrocompass) the sensor is compared
/// with instead of GNSS antennas (trial/reference_run.hpp). `source` holds the keys [reference]
/// shares with [sensor]; its max_gap_s and nominal accuracies are not keys of [reference] and
/// keep their defaults, unused: the sensor is interpolated at the reference's samples across
/// gaps up to [sensor] max_gap_s, and the verdict is against [sensor]'s nominal accuracy.
struct ReferenceSection {
  SensorSection source;
  /// Logger-tagged NMEA files (resolved paths) whose $--ZDA and $--RMC times check the logger's
  /// clock (io/logger_clock.hpp); the sensor's and the reference's own files are checked always.
  std::vector<std::string> clock_files;

  bool operator==(const ReferenceSection&) const = default;
};

/// [plan]: the inputs of `attcal plan` (covariance analysis of a trial before it is run). The
/// defaults are documented in docs/survey-file.md.
struct PlanSection {
  /// Standard deviation of each antenna's GNSS position in east, north, up (metres, LL frame),
  /// independent between antennas and between axes; the baselines then correlate through
  /// antenna 1 (or not, with [gnss] covariance = "independent"). Required, each in (0, 1].
  Eigen::Vector3d gnss_sigma_enu_m = Eigen::Vector3d::Zero();
  double heading_step_deg = 15.0;     ///< step of the heading table, degrees, in (0, 90]
  double pitch_amplitude_deg = 5.0;   ///< pitch amplitude of the sea, degrees, [0, 45]
  double roll_amplitude_deg = 10.0;   ///< roll amplitude of the sea, degrees, [0, 45]
  double duration_s = 3600.0;         ///< trial length compared with the sensor, seconds, (0, 1e6]
  double rate_hz = 1.0;               ///< GNSS epoch rate (comparisons are made at GNSS epochs), Hz, (0, 100]
  /// Correlation time of the sensor-minus-GNSS differences (first-order Gauss-Markov), seconds,
  /// [0, 1e5]; 0: white errors.
  double correlation_time_s = 0.0;
  double confidence = 0.95;           ///< two-sided confidence of the resolvable bias, (0, 1)
  /// White noise of the attitude sensor (1 sigma, arc seconds, >= 0); 0: only GNSS noise.
  double sensor_noise_heading_arcsec = 0.0;
  double sensor_noise_pitch_arcsec = 0.0;
  double sensor_noise_roll_arcsec = 0.0;
  std::size_t line = 0;  ///< line of the [plan] table in the survey file

  bool operator==(const PlanSection&) const = default;
};

/// [soundings]: the sounding the sensor's errors are propagated to (calibration/
/// sounding_uncertainty.hpp). Optional; the defaults apply without it.
struct SoundingsSection {
  double depth_m = 20.0;         ///< depth below the transducer, metres, (0, 12000]
  double beam_angle_deg = 60.0;  ///< beam angle from the vertical, degrees, [0, 85]

  bool operator==(const SoundingsSection&) const = default;
};

struct Survey {
  std::string path;  ///< the survey file as given
  std::string dir;   ///< its folder, for relative paths
  double sigma_m = 0.005;  ///< survey precision of each BF coordinate (1 sigma), metres
  std::vector<SurveyAntenna> antennas;  ///< antenna 1 first: the BF origin; none with [reference]
  GnssSection gnss;
  AdjustmentSection adjustment;
  std::optional<SensorSection> sensor;
  /// [reference], the alternative to [antennas]: a survey has one or the other. With it the
  /// survey has [sensor] and no [gnss], [adjustment], [plan] or [soundings].
  std::optional<ReferenceSection> reference;
  std::string output_dir;  ///< resolved; empty when the file has none
  std::optional<PlanSection> plan;  ///< [plan], needed by attcal plan only
  SoundingsSection soundings;       ///< [soundings], defaults when absent
  std::size_t last_line = 0;        ///< the file's last line (where a missing section would go)

  bool operator==(const Survey&) const = default;
};

/// Reads and validates a survey file. Throws InputError "file:line: what" on any problem.
Survey read_survey(const std::string& path);

/// Parses survey text; `path` names it in errors and anchors relative paths.
Survey parse_survey(std::string_view text, const std::string& path);

/// The [gnss] motion in the reports' words: "static", "kinematic", or "static for the first
/// N s, then kinematic" (GnssSection::kinematic and static_start_s, seconds).
std::string motion_description(bool kinematic, double static_start_s);

}  // namespace attcal::io
