// SPDX-License-Identifier: MIT
// The streamed field check (trial_stream.hpp) against the whole-file one (run_trial,
// run_attitude) on simulated trials: attitude.csv, comparison.csv, summary.json and report.html
// (its track and data spans from what the streamed run keeps of the logs) byte for byte,
// whatever the number of solver threads, for every sensor format and for position files with
// duplicated, junk and missing lines, and for those it hands on to the whole-file run (times
// going back, an input error). The same with attitude.csv written as the epochs are solved
// (stream_trial_into), which keeps none of them.

#include "attcal/trial/trial_stream.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "attcal/core/error.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/report/attitude_csv.hpp"
#include "attcal/report/comparison_report.hpp"
#include "attcal/report/summary.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/trial/accounting.hpp"
#include "attcal/trial/outputs.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::trial {
namespace {

namespace fs = std::filesystem;

// What a field check writes that carries its results, but attitude.csv (report.html without the
// chart library).
std::string results(const TrialRun& run, const io::Survey& survey) {
  return report::comparison_csv(run.differences()) + trial_summary(run).dump(2) +
         trial_report_html(run, survey, report::ReportAssets{});
}

// The same with attitude.csv first.
std::string outputs(const TrialRun& run, const io::Survey& survey) {
  return report::attitude_csv(run.attitude.epochs) + results(run, survey);
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

sim::Scenario base(double duration_s, double gnss_rate_hz) {
  sim::Scenario s;
  s.trial.seed = 31;
  s.trial.duration_s = duration_s;
  s.trial.gnss_rate_hz = gnss_rate_hz;
  s.gnss_errors.float_fraction = 0.05;
  s.gnss_errors.missing_fraction = 0.03;  // antenna 1 missing now and then too
  s.sensor.corrupted_fraction = 0.01;
  s.sensor.dropout_count = 3;
  return s;
}

// Simulates the scenario into a fresh folder, applies `edit` to it, and reads its survey.
io::Survey simulated(const sim::Scenario& s, const std::function<void(const fs::path&)>& edit = {}) {
  const fs::path dir = sim::testing::fresh_dir();
  sim::simulate(s, dir.string());
  if (edit) edit(dir);
  return io::read_survey((dir / "survey.toml").string());
}

void write_lines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file, std::ios::binary);
  for (const std::string& l : lines) out << l << '\n';
}

// stream_trial_into: attitude.csv written as the epochs are solved, none of them kept,
// comparison.csv beside the diagnostics, and after write_trial_outputs the files the whole-file run writes. Where the streamed run is handed
// on to the whole-file reading (`handed_on` false), the epochs are kept and attitude.csv is
// written from them.
void expect_written_as_whole_file_run(const io::Survey& survey, const TrialRun& whole, bool handed_on) {
  const fs::path dir = sim::testing::fresh_dir("_into");
  const TrialRun run = stream_trial_into(survey, dir.string());
  ASSERT_EQ(run.attitude.epochs_handed_on.has_value(), handed_on);
  if (handed_on) {
    EXPECT_TRUE(run.attitude.epochs.empty());
    EXPECT_EQ(*run.attitude.epochs_handed_on, whole.attitude.epochs.size());
    EXPECT_EQ(file_text(dir / "attitude.csv"), report::attitude_csv(whole.attitude.epochs));
  } else {
    EXPECT_FALSE(fs::exists(dir / "attitude.csv"));  // not a partial one
  }
  // comparison.csv, written beside the diagnostics by a run that was not handed on.
  EXPECT_EQ(run.comparison_csv_written, handed_on);
  if (handed_on) {
    EXPECT_EQ(file_text(dir / "comparison.csv"), report::comparison_csv(whole.differences()));
  } else {
    EXPECT_FALSE(fs::exists(dir / "comparison.csv"));
  }
  EXPECT_EQ(results(run, survey), results(whole, survey));
  write_trial_outputs(run, survey, dir.string(), report::ReportAssets{});
  EXPECT_EQ(file_text(dir / "attitude.csv"), report::attitude_csv(whole.attitude.epochs));
  EXPECT_EQ(file_text(dir / "comparison.csv"), report::comparison_csv(whole.differences()));
}

void expect_same_as_whole_file_run(const io::Survey& survey, bool handed_on = true) {
  const TrialRun whole_trial = run_trial(survey);
  const std::string expected = outputs(whole_trial, survey);
  for (unsigned threads : {1u, 2u, 3u}) {
    StreamOptions o;
    o.solver_threads = threads;
    EXPECT_EQ(outputs(stream_trial(survey, o), survey), expected) << threads << " solver threads";
  }
  expect_written_as_whole_file_run(survey, whole_trial, handed_on);
  {
    // The compared epochs handed on while the diagnostics run, once: the result's, where they stay.
    StreamOptions o;
    int calls = 0;
    calibration::Differences seen;
    o.compared = [&](const calibration::Differences& d) {
      ++calls;
      seen = d;
    };
    const TrialRun r = stream_trial(survey, o);
    EXPECT_EQ(calls, handed_on ? 1 : 0);
    if (handed_on) {
      EXPECT_EQ(report::comparison_csv(seen), report::comparison_csv(r.differences()));
    }
  }
  const AttitudeRun whole = run_attitude(survey);
  const AttitudeRun streamed = stream_attitude(survey);
  EXPECT_EQ(report::attitude_csv(streamed.epochs), report::attitude_csv(whole.epochs));
  // The epochs handed on as they are solved, none kept, the accounting the same.
  std::vector<attitude::EpochAttitude> handed;
  StreamOptions o;
  o.epochs = [&handed](const attitude::EpochAttitude& e) { handed.push_back(e); };
  const AttitudeRun streamed_on = stream_attitude(survey, o);
  if (handed_on) {
    EXPECT_TRUE(streamed_on.epochs.empty());
    EXPECT_EQ(streamed_on.epochs_handed_on, std::optional<std::size_t>(whole.epochs.size()));
    EXPECT_EQ(report::attitude_csv(handed), report::attitude_csv(whole.epochs));
  } else {
    EXPECT_FALSE(streamed_on.epochs_handed_on.has_value());
    EXPECT_EQ(report::attitude_csv(streamed_on.epochs), report::attitude_csv(whole.epochs));
  }
  EXPECT_EQ(report::epochs_json(epoch_account(streamed_on)).dump(), report::epochs_json(epoch_account(whole)).dump());
  ASSERT_EQ(streamed.positions.size(), whole.positions.size());
  for (std::size_t i = 0; i < whole.positions.size(); ++i) {
    EXPECT_EQ(streamed.positions[i].data_lines, whole.positions[i].data_lines);
    EXPECT_EQ(streamed.positions[i].rejected.total(), whole.positions[i].rejected.total());
    EXPECT_EQ(streamed.duplicate_records[i].total(), whole.duplicate_records[i].total());
  }
}

TEST(StreamTrial, SameOutputsAsTheWholeFileRunForEverySensorFormat) {
  for (const sim::SensorFormat f : {sim::SensorFormat::psxn, sim::SensorFormat::pashr, sim::SensorFormat::tss1,
                                    sim::SensorFormat::csv}) {
    sim::Scenario s = base(240.0, 5.0);
    s.sensor.format = f;
    if (f == sim::SensorFormat::tss1) s.sensor.roll_definition = sim::RollDefinition::tss;
    if (f == sim::SensorFormat::csv) s.sensor.latency_s = 0.05;
    SCOPED_TRACE(static_cast<int>(f));
    expect_same_as_whole_file_run(simulated(s));
  }
}

TEST(StreamTrial, SameOutputsWithDuplicatedJunkAndMissingPositionLines) {
  const io::Survey survey = simulated(base(120.0, 10.0), [](const fs::path& dir) {
    for (const char* name : {"A1", "A3"}) {
      const fs::path file = dir / "gnss" / (std::string(name) + ".pos");
      std::vector<std::string> lines = sim::testing::read_lines(file.string());
      std::vector<std::string> edited;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i % 97 == 50) continue;                          // a missing record
        edited.push_back(lines[i]);
        if (i % 131 == 60) edited.push_back(lines[i]);       // the same record twice: a duplicate epoch
        if (i % 173 == 70) edited.push_back("garbage 1 2");  // a wrong column count
      }
      write_lines(file, edited);
    }
  });
  expect_same_as_whole_file_run(survey);
}

TEST(StreamTrial, APositionFileWhoseTimesGoBackIsSortedAsTheWholeFileRunSortsIt) {
  const io::Survey survey = simulated(base(60.0, 5.0), [](const fs::path& dir) {
    const fs::path file = dir / "gnss" / "A2.pos";
    std::vector<std::string> lines = sim::testing::read_lines(file.string());
    std::swap(lines[lines.size() / 2], lines[lines.size() / 2 + 3]);
    write_lines(file, lines);
  });
  expect_same_as_whole_file_run(survey, false);
}

TEST(StreamTrial, AnInputErrorIsTheWholeFileRunsError) {
  const io::Survey survey = simulated(base(30.0, 1.0), [](const fs::path& dir) {
    fs::remove(dir / "mru" / "mru.nmea");
    write_lines(dir / "gnss" / "A3.pos", {"2018/11/20 06:30:19.600 1 2 3"});  // no column labels
  });
  std::string expected;
  try {
    run_trial(survey);
  } catch (const InputError& e) {
    expected = e.what();
  }
  ASSERT_NE(expected.find("A3.pos:1: no column-label header line"), std::string::npos) << expected;
  try {
    stream_trial(survey);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  const fs::path dir = sim::testing::fresh_dir("_into");
  try {
    stream_trial_into(survey, dir.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  EXPECT_FALSE(fs::exists(dir / "attitude.csv"));  // no partial file is left
  EXPECT_FALSE(fs::exists(dir / "comparison.csv"));
}

TEST(StreamTrial, AnErrorOfWhatTheEpochsAreHandedToEndsTheRun) {
  const io::Survey survey = simulated(base(60.0, 5.0));
  StreamOptions o;
  std::size_t handed = 0;
  o.epochs = [&handed](const attitude::EpochAttitude&) {
    if (++handed == 100) throw InputError("out/attitude.csv", 0, "cannot write");
  };
  try {
    stream_trial(survey, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "out/attitude.csv: cannot write");
  }
  EXPECT_EQ(handed, 100u);  // not run again from the whole files
}

// TMPDIR names `folder` while it lives.
class TemporaryFolderAs {
 public:
  explicit TemporaryFolderAs(const fs::path& folder) {
    if (const char* was = std::getenv("TMPDIR")) was_ = was;
    ::setenv("TMPDIR", folder.c_str(), 1);
  }
  ~TemporaryFolderAs() {
    if (was_) {
      ::setenv("TMPDIR", was_->c_str(), 1);
    } else {
      ::unsetenv("TMPDIR");
    }
  }
  TemporaryFolderAs(const TemporaryFolderAs&) = delete;
  TemporaryFolderAs& operator=(const TemporaryFolderAs&) = delete;

 private:
  std::optional<std::string> was_;
};

// How many of this process's open files are the sensor's samples spilled to `folder` (open,
// removed from the folder).
std::size_t spilled_files_open(const fs::path& folder) {
  std::size_t n = 0;
  for (const fs::directory_entry& fd : fs::directory_iterator("/proc/self/fd")) {
    std::error_code error;
    const std::string target = fs::read_symlink(fd.path(), error).string();
    if (!error && target.rfind((folder / "attcal-samples-").string(), 0) == 0 &&
        target.find("(deleted)") != std::string::npos) {
      ++n;
    }
  }
  return n;
}

TEST(StreamTrial, TheSamplesSpilledToATemporaryFileGiveTheResultsOfSamplesInMemory) {
  // 600 s of a 33 Hz sensor: about 20 000 samples, more than are written to the file at once.
  const io::Survey survey = simulated(base(600.0, 2.0));
  const fs::path folder = sim::testing::fresh_dir("_spill");
  StreamOptions in_memory;
  in_memory.spill_samples = false;
  const std::string expected = results(stream_trial(survey, in_memory), survey);
  EXPECT_EQ(expected, results(run_trial(survey), survey));
  const TemporaryFolderAs tmpdir(folder);
  StreamOptions spilled;
  std::size_t open_during = 0, seen_in_folder = 0;
  spilled.progress = [&](const StreamProgress&) {
    open_during = std::max(open_during, spilled_files_open(folder));
    if (!fs::is_empty(folder)) ++seen_in_folder;
  };
  EXPECT_EQ(results(stream_trial(survey, spilled), survey), expected);
  EXPECT_EQ(open_during, 1u);     // the samples were in the file
  EXPECT_EQ(seen_in_folder, 0u);  // which was never in the folder
  EXPECT_EQ(spilled_files_open(folder), 0u);
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(StreamTrial, ATemporaryFolderThatCannotTakeTheSamplesIsNamed) {
  const io::Survey survey = simulated(base(30.0, 1.0));
  const fs::path missing = fs::path(sim::testing::fresh_dir("_spill")) / "no such folder";
  const TemporaryFolderAs tmpdir(missing);
  try {
    stream_trial(survey);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string()) << e.what();
    EXPECT_NE(e.message().find("TMPDIR"), std::string::npos) << e.what();
  }
}

TEST(StreamTrial, ProgressEndsWithEveryInputByteRead) {
  const io::Survey survey = simulated(base(60.0, 5.0));
  std::uint64_t total = fs::file_size(survey.sensor->file);
  for (const io::SurveyAntenna& a : survey.antennas) total += fs::file_size(a.positions);
  std::vector<StreamProgress> seen;
  StreamOptions o;
  o.progress = [&](const StreamProgress& p) { seen.push_back(p); };
  stream_trial(survey, o);
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].bytes_read, seen[i - 1].bytes_read);
  EXPECT_EQ(seen.back().bytes_total, total);
  EXPECT_EQ(seen.back().bytes_read, total);
}

}  // namespace
}  // namespace attcal::trial
