// SPDX-License-Identifier: MIT
#include "attcal/trial/baseline_outputs.hpp"

#include <fmt/format.h>

#include "attcal/gnss/system_choice.hpp"
#include "attcal/trial/raw_gnss.hpp"
#include "attcal/trial/outputs.hpp"

namespace attcal::trial {
namespace {

struct Tally {
  std::size_t fixed = 0, refusals = 0;
  std::vector<std::size_t> present, baseline_fixed;  // per antenna 2..N
};

Tally tally(const gnss::BaselineRun& run, std::size_t antennas) {
  Tally t;
  t.present.assign(antennas - 1, 0);
  t.baseline_fixed.assign(antennas - 1, 0);
  for (const gnss::BaselineEpoch& e : run.epochs) {
    t.fixed += e.fixed ? 1 : 0;
    t.refusals += static_cast<std::size_t>(e.rigid_body_rejections);
    for (std::size_t k = 0; k + 1 < antennas; ++k) {
      t.present[k] += e.present[k] ? 1 : 0;
      t.baseline_fixed[k] += e.fixed && e.baseline_fixed[k] ? 1 : 0;
    }
  }
  return t;
}

}  // namespace

gnss::BaselineOutputInfo baseline_output_info(const io::Survey& survey) {
  gnss::BaselineOutputInfo info;
  for (const io::SurveyAntenna& a : survey.antennas) {
    info.names.push_back(a.name);
    info.inputs.push_back(a.observations);
  }
  info.inputs.insert(info.inputs.end(), survey.gnss.navigation.begin(), survey.gnss.navigation.end());
  info.elevation_mask_deg = survey.gnss.elevation_mask_deg;
  info.systems = gnss::parse_system_letters(survey.gnss.systems).names;
  info.kinematic = survey.gnss.kinematic;
  info.static_start_s = survey.gnss.static_start_s;
  info.ambiguity_mode = baseline_options(survey).ambiguity_mode;
  return info;
}

void write_baseline_files(const gnss::BaselineRun& run, const gnss::BaselineOutputInfo& info, const std::string& dir) {
  write_output_file(dir, "baselines.csv", gnss::format_baselines_csv(run, info));
  if (info.names.size() > 2) write_output_file(dir, "baselines_cross.csv", gnss::format_baselines_cross_csv(run, info));
  for (std::size_t k = 1; k < info.names.size(); ++k) {
    write_output_file(dir, info.names[k] + ".pos", gnss::format_baseline_pos(run, info, static_cast<int>(k)));
  }
}

nlohmann::json baselines_json(const gnss::BaselineRun& run, const gnss::BaselineOutputInfo& info) {
  const Tally t = tally(run, info.names.size());
  nlohmann::json per = nlohmann::json::object();
  for (std::size_t k = 1; k < info.names.size(); ++k) {
    per[info.names[0] + "-" + info.names[k]] = {{"epochs", t.present[k - 1]}, {"fixed", t.baseline_fixed[k - 1]}};
  }
  const gnss::SlipCounts& s = run.counts.slips;
  return {{"epochs", run.epochs.size()},
          {"fixed", t.fixed},
          {"baselines", per},
          {"rigid_body_refusals", t.refusals},
          {"slips", {{"loss_of_lock", s.lli}, {"geometry_free", s.geometry_free}, {"doppler", s.doppler}, {"outage", s.outage}}},
          {"troposphere_modelled", run.troposphere}};
}

std::string baselines_markdown(const gnss::BaselineRun& run, const gnss::BaselineOutputInfo& info) {
  const Tally t = tally(run, info.names.size());
  const auto share = [](std::size_t part, std::size_t whole) { return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole); };
  std::string md = "## GNSS baselines\n\n";
  md += fmt::format("Carrier-phase baselines from antenna {} ({}, {}, {}, elevation mask {:g} deg): {} epochs, {} fixed ({:.1f} %).\n\n",
                    info.names[0],
                    io::motion_description(info.kinematic, info.static_start_s),
                    info.ambiguity_mode == gnss::AmbiguityMode::fix_and_hold ? "fix-and-hold" : "continuous", info.systems,
                    info.elevation_mask_deg,
                    run.epochs.size(), t.fixed, share(t.fixed, run.epochs.size()));
  md += "| baseline | epochs | fixed | share |\n|---|---|---|---|\n";
  for (std::size_t k = 1; k < info.names.size(); ++k) {
    md += fmt::format("| {}-{} | {} | {} | {:.1f} % |\n", info.names[0], info.names[k], t.present[k - 1], t.baseline_fixed[k - 1],
                      share(t.baseline_fixed[k - 1], t.present[k - 1]));
  }
  const gnss::SlipCounts& s = run.counts.slips;
  md += fmt::format("\nCandidate integer sets refused by the rigid-body test: {}. Cycle slips (ambiguities reset): {} loss of "
                    "lock, {} geometry-free, {} Doppler, {} outage.\n\n",
                    t.refusals, s.lli, s.geometry_free, s.doppler, s.outage);
  return md;
}

}  // namespace attcal::trial
