// SPDX-License-Identifier: MIT
// attcal baselines OBS1 OBS2 [OBS3...] --nav NAV... --out DIR, or attcal baselines SURVEY.toml
// [--out DIR]: carrier-phase baselines from antenna 1 (OBS1) to every other antenna, all in one
// filter (baseline_filter.hpp), written as DIR/baselines.csv (design.md), DIR/baselines_cross.csv
// (three or more antennas) and one RTKLIB e/n/u-baseline .pos per baseline, DIR/A<k>.pos
// (baselines_csv.hpp); every epoch of every file solved or counted under its reason. A survey
// with [gnss] format = "rinex" gives the files, the settings and the hull for the rigid-body
// test (trial/raw_gnss.hpp).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/gnss/baselines_csv.hpp"
#include "attcal/gnss/system_choice.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/baseline_outputs.hpp"
#include "attcal/trial/raw_gnss.hpp"
#include "attcal/trial/trial_stream.hpp"
#include "output_dir.hpp"
#include "progress.hpp"
#include "command.hpp"

namespace attcal::cli {

using namespace attcal::gnss;

Runner add_baselines_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> obs;
    std::vector<std::string> nav;
    std::string out;
    bool static_mode = false;
    double static_start_s = 0.0;
    std::string ambiguity_mode = "fix-and-hold";
    double elevation_mask_deg = 15.0;
    std::string systems = "GRECJ";
    std::vector<std::string> signals;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "baselines",
      "Carrier-phase baselines from antenna 1 (the first observation file) to every other antenna, all "
      "in one double-difference Kalman filter with LAMBDA integer fixing; writes baselines.csv (ENU at "
      "antenna 1, covariance, fix status, ratio), baselines_cross.csv (three or more antennas: the "
      "covariances between baselines) and one RTKLIB e/n/u-baseline .pos per baseline (A2.pos, ...; Q 1 "
      "fixed, 2 float).");
  sub->add_option("obs", o->obs,
                  "RINEX observation files (2.1x or 3.0x), antenna 1 first, at least two; or a survey file (.toml) "
                  "with [gnss] format = \"rinex\", whose antennas, navigation files and settings are used")
      ->required()
      ->expected(1, -1);
  CLI::Option* nav = sub->add_option("--nav", o->nav, "RINEX navigation files (mixed 3.0x, or 2.x GPS)")->expected(1, -1);
  sub->add_option("--out", o->out, "Output folder (created; with a survey, default its [output] dir, else out/ beside it)");
  std::vector<CLI::Option*> settings;
  settings.push_back(sub->add_flag("--static", o->static_mode,
                                   "The antennas do not move: baselines constant over the run (default kinematic)"));
  settings.push_back(sub->add_option("--static-start", o->static_start_s,
                                     "Kinematic after a static start: seconds from the first epoch during which the "
                                     "antennas stand still (default 0)")
                         ->check(CLI::Range(0.0, 86400.0))
                         ->excludes("--static"));
  settings.push_back(sub->add_option("--ambiguity-mode", o->ambiguity_mode,
                                     "fix-and-hold (default: accepted integers fed back to the float filter) or "
                                     "continuous (not fed back), as RTKLIB's pos2-armode")
                         ->check(CLI::IsMember({"fix-and-hold", "continuous"})));
  settings.push_back(sub->add_option("--elevation-mask", o->elevation_mask_deg, "Elevation mask, degrees (default 15)")
                         ->check(CLI::Range(0.0, 89.9)));
  settings.push_back(sub->add_option("--systems", o->systems,
                                     "Satellite systems by RINEX letter: G GPS, R GLONASS, E Galileo, C BeiDou, J QZSS, I "
                                     "NavIC (default GRECJ; GLONASS needs receivers of one make and model: equal "
                                     "inter-frequency biases)"));
  settings.push_back(sub->add_option("--signals", o->signals,
                                     "Signals used, as RINEX codes with the system letter (G1C,E1C; default every "
                                     "signal with code and phase)")
                         ->delimiter(','));
  sub->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o, nav, settings]() {
    BaselineFilterOptions options;
    BaselineOutputInfo info;
    std::string dir = o->out;
    const bool survey_mode = o->obs.size() == 1 && std::filesystem::path(o->obs[0]).extension() == ".toml";
    if (survey_mode) {
      // The survey says everything: antennas, files, settings, the hull for the rigid-body test.
      for (const CLI::Option* given : settings) {
        if (given->count() > 0) throw InputError(given->get_name() + ": the survey's [gnss] section sets this");
      }
      if (nav->count() > 0) throw InputError("--nav: the survey's [gnss] navigation lists the navigation files");
      const io::Survey survey = io::read_survey(o->obs[0]);
      if (survey.gnss.format != io::GnssFormat::rinex) {
        throw InputError(survey.path, survey.gnss.line, "[gnss] format is not \"rinex\": no observations to process");
      }
      o->obs.clear();
      for (const io::SurveyAntenna& a : survey.antennas) o->obs.push_back(a.observations);
      o->nav = survey.gnss.navigation;
      options = trial::baseline_options(survey);
      info = trial::baseline_output_info(survey);
      dir = output_dir(survey, o->out);
    } else {
      if (o->obs.size() < 2) throw InputError("obs: at least two observation files, or one survey file (.toml)");
      if (nav->count() == 0) throw InputError("--nav is required with observation files");
      if (o->out.empty()) throw InputError("--out is required with observation files");
      options.kinematic = !o->static_mode;
      options.static_start_s = o->static_start_s;
      options.ambiguity_mode = o->ambiguity_mode == "continuous" ? AmbiguityMode::continuous : AmbiguityMode::fix_and_hold;
      options.elevation_mask_rad = deg_to_rad(o->elevation_mask_deg);
      options.signals = o->signals;
      const gnss::SystemChoice systems = gnss::parse_system_letters(o->systems);
      options.systems = systems.systems;
      for (std::size_t k = 0; k < o->obs.size(); ++k) info.names.push_back("A" + std::to_string(k + 1));
      info.inputs = o->obs;
      info.inputs.insert(info.inputs.end(), o->nav.begin(), o->nav.end());
      info.elevation_mask_deg = o->elevation_mask_deg;
      info.systems = systems.names;
      info.kinematic = options.kinematic;
      info.static_start_s = options.static_start_s;
      info.ambiguity_mode = options.ambiguity_mode;
    }
    auto progress = std::make_unique<Progress>(o->quiet);
    const trial::StreamOptions reading = progress->stream_options();
    const BaselineRun run = process_baselines(o->obs, o->nav, options, trial::observation_progress(reading));
    progress->stage("writing the outputs");
    trial::write_baseline_files(run, info, dir);
    progress.reset();

    if (!o->quiet) {
      const BaselineRunCounts& c = run.counts;
      std::size_t fixed = 0;
      for (const BaselineEpoch& e : run.epochs) fixed += e.fixed ? 1 : 0;
      std::printf("%zu antenna-1 epochs processed: %zu fixed, %zu float; %zu without antenna 1's single-point "
                  "position; wrote %s\n",
                  c.processed, fixed, run.epochs.size() - fixed, c.no_position_antenna1, dir.c_str());
      for (std::size_t k = 0; k < o->obs.size(); ++k) {
        std::printf("  %s %s: %zu epochs with observations, %zu event records", info.names[k].c_str(), o->obs[k].c_str(),
                    c.observation_epochs[k], c.event_epochs[k]);
        if (k > 0) {
          std::size_t baseline_fixed = 0, present = 0;
          for (const BaselineEpoch& e : run.epochs) {
            present += e.present[k - 1] ? 1 : 0;
            baseline_fixed += e.fixed && e.baseline_fixed[k - 1] ? 1 : 0;
          }
          std::printf("; baseline %s-%s: %zu epochs, %zu fixed; without an antenna-1 partner %zu, antenna-1 "
                      "epochs without it %zu, without its single-point position %zu",
                      info.names[0].c_str(), info.names[k].c_str(), present, baseline_fixed, c.without_antenna1_partner[k - 1],
                      c.antenna1_without_partner[k - 1], c.no_position[k - 1]);
        }
        std::printf("\n");
      }
      std::printf("  slips (ambiguities reset): %zu loss of lock, %zu geometry-free, %zu Doppler, %zu outage\n",
                  c.slips.lli, c.slips.geometry_free, c.slips.doppler, c.slips.outage);
      if (options.rigid_body) {
        std::size_t refused = 0;
        for (const BaselineEpoch& e : run.epochs) refused += static_cast<std::size_t>(e.rigid_body_rejections);
        std::printf("  candidate integer sets refused by the rigid-body test: %zu\n", refused);
      }
    }
    return kExitOk;
  };
}

}  // namespace attcal::cli
