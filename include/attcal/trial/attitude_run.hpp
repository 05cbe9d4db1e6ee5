// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A survey's positions -> attitude, end to end: read every antenna's position file, assemble
/// epochs, solve each one. Every input line and epoch is used or counted with its reason.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "attcal/attitude/epoch_attitude.hpp"
#include "attcal/core/tally.hpp"
#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/io/position_record.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/time/time.hpp"
#include "attcal/trial/solve_epoch.hpp"

namespace attcal::trial {

/// A log's records (or samples) counted, with the times of the first and the last in file
/// order: what a streamed run (trial_stream.hpp), whose logs keep their accounting without their
/// records, keeps of them for report.html's data spans.
struct RecordSpan {
  std::size_t records = 0;
  Time first, last;  ///< with records > 0

  void add(const Time& t) {
    if (records++ == 0) first = t;
    last = t;
  }
};

/// What report.html draws of the position logs, kept by a streamed run with a sensor to compare.
struct StreamedPositions {
  std::vector<RecordSpan> spans;  ///< per antenna, survey order; duplicates included
  RecordSpan epochs;              ///< every GNSS epoch, kept or handed on (AttitudeRun::epochs_handed_on)
  /// Antenna 1's record of each solved epoch (TrialRun::solved, same order), geodetic latitude
  /// and longitude, degrees.
  std::vector<Eigen::Vector2d> antenna1_lat_lon_deg;
};

struct AttitudeRun {
  AntennaGeometry geometry;
  std::vector<io::PositionLog> positions;          ///< one per antenna, survey order
  std::vector<RejectionTally> duplicate_records;   ///< per antenna: records in an epoch twice
  std::vector<attitude::EpochAttitude> epochs;     ///< one per GNSS epoch, time order (unless handed on)
  /// A streamed run given StreamOptions::epochs (trial_stream.hpp): how many epochs it handed on
  /// as they were solved instead of keeping them, `epochs` then empty; nullopt where they are kept.
  std::optional<std::size_t> epochs_handed_on;
  RejectionTally rejected_epochs;                  ///< epochs without attitude, by reason
  RejectionTally excluded_antennas;                ///< solved epochs that lost an antenna to data snooping
  std::size_t solved = 0;
  std::size_t global_test_failed = 0;              ///< solved epochs whose chi-square test failed
  /// [gnss] format = "rinex" (raw_gnss.hpp): the carrier-phase baselines the positions were
  /// made of, positions[0].records[i] from baselines->epochs[i]; null for position files.
  std::shared_ptr<const gnss::BaselineRun> baselines;
  /// A streamed run with a sensor to compare (stream_trial). Empty otherwise: the whole-file
  /// runs keep positions[i].records, and a streamed run without a sensor (stream_attitude)
  /// keeps neither, having no report.html to draw.
  std::optional<StreamedPositions> streamed;
};

/// The reader options a survey's [gnss] section asks for.
io::PositionReadOptions position_read_options(const io::GnssSection& gnss);
/// The estimator settings a survey asks for.
SolveOptions solve_options(const io::Survey& survey);
/// The antenna geometry of a survey.
AntennaGeometry antenna_geometry(const io::Survey& survey);

/// Reads the survey's position files (throws InputError for a file that cannot be read at all)
/// and solves every epoch.
AttitudeRun run_attitude(const io::Survey& survey);

/// Solves epochs from position logs already read (one per antenna, survey order); from raw
/// GNSS, `baselines` are the carrier-phase baselines the logs were made of (raw_gnss.hpp),
/// whose joint covariances the epochs then use.
AttitudeRun solve_attitude(std::vector<io::PositionLog> positions, const AntennaGeometry& geometry,
                           const SolveOptions& options, double max_time_offset_s,
                           std::shared_ptr<const gnss::BaselineRun> baselines = nullptr);

}  // namespace attcal::trial
