// SPDX-License-Identifier: MIT
// attcal correct SURVEY --in LOG --out LOG2: the sensor log with the trial's corrections applied,
// in its own format; lines that are not attitude records are kept byte for byte.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "attcal/core/angle.hpp"
#include "attcal/io/sensor_correct.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/trial/outputs.hpp"
#include "attcal/trial/reference_run.hpp"
#include "attcal/trial/trial_run.hpp"
#include "attcal/trial/trial_stream.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace attcal::cli {

Runner add_correct_command(CLI::App& app) {
  struct Options {
    std::string survey;
    std::string in;
    std::string out;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "correct", "Run the field check, then write a sensor log with its corrections (-mean of sensor - GNSS) applied.");
  sub->add_option("survey", o->survey, "Survey file (TOML)")->required();
  sub->add_option("--in", o->in, "Sensor log to correct (same format as the survey's [sensor])")->required();
  sub->add_option("--out", o->out, "Corrected log to write")->required();
  sub->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o]() {
    const io::Survey survey = io::read_survey(o->survey);
    // With [reference], the corrections are those of the comparison with the reference.
    auto progress = std::make_unique<Progress>(o->quiet);
    trial::StreamOptions streaming = progress->stream_options();
    streaming.epochs = [](const attitude::EpochAttitude&) {};  // the comparison alone is needed: none kept
    const calibration::Comparison c = survey.reference ? trial::run_reference(survey).comparison
                                                       : trial::stream_trial(survey, streaming).comparison;
    progress.reset();
    auto or_zero = [](const calibration::AngleComparison& a) { return a.difference.n > 0 ? a.correction_rad : 0.0; };
    const io::AngleCorrection correction{or_zero(c.heading), or_zero(c.pitch), or_zero(c.roll)};
    io::CorrectionCounts counts;
    const std::string text = io::read_text_file(o->in);
    const std::string corrected =
        io::correct_sensor_log(text, trial::sensor_read_options(*survey.sensor), correction, &counts);
    std::filesystem::path out(o->out);
    trial::write_output_file(out.parent_path().empty() ? "." : out.parent_path().string(), out.filename().string(),
                             corrected);
    if (!o->quiet) {
      std::printf("Applied heading %+.2f\", pitch %+.2f\", roll %+.2f\" to %zu records of %zu lines (%zu unchanged, "
                  "%zu not correctable); wrote %s\n",
                  rad_to_arcsec(correction.heading_rad), rad_to_arcsec(correction.pitch_rad),
                  rad_to_arcsec(correction.roll_rad), counts.corrected, counts.lines, counts.unchanged,
                  counts.uncorrectable, o->out.c_str());
    }
    return kExitOk;
  };
}

}  // namespace attcal::cli
