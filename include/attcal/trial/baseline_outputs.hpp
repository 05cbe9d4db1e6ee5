// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What a run from raw GNSS (raw_gnss.hpp) writes of its carrier-phase baselines: the files of
/// `attcal baselines` (gnss/baselines_csv.hpp), summary.json's "gnss_baselines" and report.md's
/// section, the same numbers in each.

#include <nlohmann/json.hpp>
#include <string>

#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/gnss/baselines_csv.hpp"
#include "attcal/io/survey.hpp"

namespace attcal::trial {

/// What the baseline files say of a rinex survey: the antennas' names, the input files, the
/// filter's settings.
gnss::BaselineOutputInfo baseline_output_info(const io::Survey& survey);

/// The baselines' files in `dir`: baselines.csv, baselines_cross.csv (three or more antennas)
/// and one RTKLIB .pos per baseline, NAME.pos of antennas 2..N (gnss/baselines_csv.hpp).
/// Throws InputError naming a file that cannot be written.
void write_baseline_files(const gnss::BaselineRun& run, const gnss::BaselineOutputInfo& info, const std::string& dir);

/// summary.json's "gnss_baselines": the filter epochs, how many fixed (all, and per baseline
/// with the epochs it was present), the candidate sets the rigid-body test refused, the slips.
nlohmann::json baselines_json(const gnss::BaselineRun& run, const gnss::BaselineOutputInfo& info);

/// The same as a Markdown section of report.md, "## GNSS baselines".
std::string baselines_markdown(const gnss::BaselineRun& run, const gnss::BaselineOutputInfo& info);

}  // namespace attcal::trial
