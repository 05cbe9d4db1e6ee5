// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The field check with its inputs streamed: every position file and the sensor log read block
/// by block on a thread of its own, the antennas' records merged by time into epochs, the epochs
/// solved in blocks on every core, and the sensor aligned to them as they come out, in epoch
/// order. Memory grows with the GNSS epochs kept for the outputs (a compact record of the solved
/// ones where StreamOptions::epochs takes the epochs themselves), never with the size of the
/// files or the sensor's rate: the sensor's samples, which the latency and misalignment
/// diagnostics re-align at other latencies, wait in a temporary file (StreamOptions::spill_samples,
/// calibration::SampleStore).
///
/// The results are exactly those of run_trial and run_attitude (same epochs, numbers and
/// accounting; the output order never depends on the threads), except that the position logs
/// and the sensor log of the result keep their accounting without their records and samples.
/// Two cases are handed to run_trial / run_attitude, which read the files whole: a position file
/// whose times go back (its records must be sorted before epochs can be formed), and an input
/// that stops the run with an InputError (so that the error, and which file it names when more
/// than one is bad, are the ones the whole-file run gives). Raw GNSS ([gnss] format = "rinex",
/// trial/raw_gnss.hpp) and stream_trial on a survey without a sensor go to the whole-file
/// functions from the start. In every such case the epochs are kept, not handed on.

#include <cstdint>
#include <functional>

#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/attitude_run.hpp"
#include "attcal/trial/trial_run.hpp"

namespace attcal::trial {

/// How far the reading of a streamed run has come.
struct StreamProgress {
  std::uint64_t bytes_read = 0;   ///< of all input files, so far
  std::uint64_t bytes_total = 0;  ///< their sizes
};

struct StreamOptions {
  /// Called on the calling thread after each block of epochs while the inputs are read, and once
  /// more when they have all been read; may be empty.
  std::function<void(const StreamProgress&)> progress;
  /// Threads solving epochs; 0: one per hardware thread.
  unsigned solver_threads = 0;
  /// When set, each GNSS epoch is handed to it on the calling thread as soon as it is solved, in
  /// time order, and the run does not keep it: AttitudeRun::epochs stays empty and
  /// epochs_handed_on counts them (an attitude.csv written as the run goes, stream_trial_into in
  /// outputs.hpp). An exception it throws ends the run. Where the run is handed on to the
  /// whole-file reading (above), the epochs handed on so far are not the run's: its result then
  /// keeps its epochs, epochs_handed_on empty.
  std::function<void(const attitude::EpochAttitude&)> epochs;
  /// When set, called once on the calling thread with the run's compared epochs, while the
  /// diagnostics run: once the latency and the correction uncertainty are done and their vectors
  /// released (the largest of the run), before the misalignment. The compared epochs stay where
  /// they are (the result's TrialRun::differences() views the same memory) and unchanged until
  /// the run returns, so that work reading them may go on beside the rest of the diagnostics
  /// (comparison.csv, stream_trial_into in outputs.hpp). A run handed on to the whole-file reading
  /// (above) does not call it.
  std::function<void(const calibration::Differences&)> compared;
  /// Whether the sensor's samples wait for the diagnostics in an unnamed temporary file in the
  /// system's temporary folder (std::filesystem::temp_directory_path: TMPDIR, else /tmp;
  /// calibration::SampleStore), so that memory does not grow with the sensor's rate; otherwise
  /// in memory, 32 bytes each. A folder that cannot take the file ends the run with an InputError
  /// naming it.
  bool spill_samples = true;
};

/// run_trial, streamed. Throws what run_trial throws.
TrialRun stream_trial(const io::Survey& survey, const StreamOptions& options = {});

/// The options' progress as a raw-GNSS run's (its observation files' bytes); empty without one.
/// The options must outlive the result.
gnss::ObservationProgress observation_progress(const StreamOptions& options);

/// run_attitude, streamed. Throws what run_attitude throws.
AttitudeRun stream_attitude(const io::Survey& survey, const StreamOptions& options = {});

}  // namespace attcal::trial
