// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A sensor checked against another attitude source instead of GNSS antennas (the survey's
/// [reference]): an INS beside the MRU, a second gyrocompass beside the first. The comparison of
/// a field check (calibration/comparison.hpp, calibration/sensor_diagnostics.hpp) with the
/// reference's samples in the place of the GNSS epochs:
///   1. Both logs are read with their own [sensor] / [reference] options and put on GPST
///      (to_gpst); the reference's latency_s is subtracted from its stamps here, the sensor's
///      by the alignment.
///   2. Sentences. A log with samples that carry pitch or roll (an INS's $PSXN,23) and also
///      heading-only samples (the $--HDT of the same output cycles) is compared on the full
///      samples; its heading-only lines are counted under kHeadingOnlyBesideFull. Mixed, they
///      would leave no two consecutive samples with pitch and roll to interpolate between
///      (alignment.hpp: an angle missing in either bracketing sample is missing), and each
///      cycle's heading would come twice with two stamps.
///   3. Angles. Only the angles both logs carry are compared (a gyrocompass gives heading only);
///      the others are removed from both, and the run says which log lacks them.
///   4. Epochs. The reference's samples, in file order; one not later than the one before is
///      counted under calibration::kTimeNotIncreasing and is no epoch. The sensor is
///      interpolated at every epoch across gaps up to [sensor] max_gap_s (alignment.hpp);
///      epochs it does not cover are counted under the alignment's reason.
///   5. Results. Table 3's statistics of sensor - reference (heading wrapped to (-180, 180]),
///      the correction and the verdict against the sensor's nominal accuracy; the latency of
///      the sensor's stamps relative to the reference's (latency.hpp: the logger stamps lines
///      when they arrive, so each source's stamps are late by its own fixed output delay, and
///      only their difference is observable here); the mounting misalignment when all three
///      angles are compared; the random part of each correction's uncertainty. There is no
///      Table 2 (the reference gives no per-sample precision) and no systematic part (no
///      antenna survey). The differences hold the reference's own errors as well as the
///      sensor's: the RMSE and the verdict are those of the pair.
///   6. Clocks. The logger's clock is checked (io/logger_clock.hpp) on the sensor's and the
///      reference's files (NMEA) and on [reference] clock_files, all with the reference's time
///      scale for the clock files' tags.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/calibration/comparison.hpp"
#include "attcal/calibration/sensor_diagnostics.hpp"
#include "attcal/core/tally.hpp"
#include "attcal/io/logger_clock.hpp"
#include "attcal/io/sensor_log.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/report/summary.hpp"

namespace attcal::trial {

/// Reason under which a log's heading-only samples are counted when it also has full ones.
inline constexpr std::string_view kHeadingOnlyBesideFull = "heading-only sentence beside full attitude";

/// Which angles each log carries (some sample has the angle), heading, pitch, roll.
struct AngleCoverage {
  std::array<bool, 3> sensor{};
  std::array<bool, 3> reference{};

  bool compared(int angle) const { return sensor[angle] && reference[angle]; }
  /// "heading", "pitch", "roll" for 0, 1, 2.
  static std::string_view name(int angle);
  /// Why an angle is not compared ("the reference has no pitch"); empty when it is.
  std::string why_not(int angle) const;
};

/// Where every reference sample went: reference == compared + rejected.total().
struct ReferenceEpochs {
  std::size_t reference = 0;  ///< the reference's samples (after step 2)
  std::size_t compared = 0;   ///< with the sensor interpolated at them
  RejectionTally rejected;    ///< by reason; examples are the samples' lines in the reference
};

struct ReferenceRun {
  io::SensorLog sensor;     ///< as read, samples on the sensor's own scale
  io::SensorLog reference;  ///< as read, samples on the reference's own scale
  AngleCoverage angles;
  /// Table 3 of sensor - reference; the gnss_sigma_* statistics are empty (n = 0).
  calibration::Comparison comparison;
  /// The reference's samples as the epochs compared with (step 4): strictly increasing times,
  /// the reference's angles (NaN where not compared).
  calibration::GnssSeries reference_epochs;
  /// One per compared epoch, indexing reference_epochs.
  std::vector<calibration::ComparedEpoch> compared;
  /// The compared epochs with both attitudes and their differences (`gnss`: the reference's).
  calibration::Differences differences() const { return {reference_epochs, compared}; }
  ReferenceEpochs epochs;
  report::InputAccount sensor_lines;     ///< lines == used + rejected.total()
  report::InputAccount reference_lines;  ///< lines == used + rejected.total()
  /// Latency (of the sensor's stamps beyond the reference's), misalignment, uncertainty.
  calibration::SensorDiagnostics diagnostics;
  std::vector<io::LoggerClockCheck> clocks;  ///< sensor's file, reference's file, clock files
};

/// Compares two logs already read (steps 1-5; no clock check). `sensor_options` gives the
/// sensor's latency_s, max_gap_s and nominal accuracy, `reference_options` the reference's
/// latency_s. Throws InputError naming the reference's file when the logs have no angle in
/// common or the reference has no sample.
ReferenceRun compare_with_reference(io::SensorLog sensor, io::SensorLog reference, const io::SensorSection& sensor_options,
                                    const io::SensorSection& reference_options);

/// Runs a survey with [reference] end to end: reads the reference's log, then the sensor's, each
/// block by block (io::SensorStream: memory holds their samples, not their text;
/// time-of-day sentences on untagged lines without a [sensor] date take the day of the
/// reference's first sample, within 12 h), compares them and checks the clocks. Throws
/// InputError when the survey has no [reference] or an input cannot be read.
ReferenceRun run_reference(const io::Survey& survey);

}  // namespace attcal::trial
