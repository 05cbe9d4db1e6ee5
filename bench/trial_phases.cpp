// SPDX-License-Identifier: MIT
// Where the time of `attcal run` goes (bench/README.md): the streamed field check of a survey
// timed in its phases, wall clock and the process's CPU time for each:
//   stream   reading, merging, solving (every core), aligning, attitude.csv written as the epochs
//            are solved (stream_trial_into), until every input byte is read;
//   finish   the latency, misalignment and correction-uncertainty diagnostics and the bins, with
//            comparison.csv written beside the misalignment (stream_trial_into);
//   outputs  summary.json, report.md and its figures, report.html.
// Usage: trial_phases SURVEY.toml OUT_DIR

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "attcal/core/error.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/report/report_assets.hpp"
#include "attcal/trial/outputs.hpp"
#include "attcal/trial/trial_stream.hpp"

namespace {

struct Clock {
  double wall_s = 0.0, cpu_s = 0.0;

  static Clock now() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return {std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(),
            s(u.ru_utime) + s(u.ru_stime)};
  }
};

void print(const char* phase, const Clock& from, const Clock& to) {
  std::printf("%-8s wall %7.2f s  cpu %7.2f s\n", phase, to.wall_s - from.wall_s, to.cpu_s - from.cpu_s);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s SURVEY.toml OUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    const attcal::io::Survey survey = attcal::io::read_survey(argv[1]);
    const attcal::report::ReportAssets assets = attcal::report::read_report_assets(ATTCAL_REPORT_ASSETS_DIR);
    const Clock start = Clock::now();
    std::optional<Clock> read;
    attcal::trial::StreamOptions options;
    options.progress = [&](const attcal::trial::StreamProgress& p) {
      if (!read && p.bytes_read >= p.bytes_total) read = Clock::now();
    };
    const attcal::trial::TrialRun run = attcal::trial::stream_trial_into(survey, argv[2], options);
    const Clock finished = Clock::now();
    attcal::trial::write_trial_outputs(run, survey, argv[2], assets);
    const Clock written = Clock::now();
    print("stream", start, read.value_or(finished));
    print("finish", read.value_or(finished), finished);
    print("outputs", finished, written);
    print("total", start, written);
  } catch (const attcal::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
