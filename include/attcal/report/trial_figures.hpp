// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// report.md's figures (svg_chart.hpp), from the compared epochs: the paper's Figures 5-7, GNSS
/// and sensor heading, pitch and roll over the trial, and the three differences sensor - GNSS
/// in arc seconds. Long trials are reduced for drawing only (display_series.hpp: min/max per
/// bucket, a bucket per pixel of the plot), never for statistics. Heading is reduced unwrapped
/// (GNSS continuous through north, the sensor kept within 180 degrees of it) and drawn in
/// [0, 360), its line broken where it crosses north.

#include <span>
#include <string>
#include <vector>

#include "attcal/calibration/comparison.hpp"

namespace attcal::report {

struct Figure {
  std::string file;     ///< "heading.svg", within the report's figures/ folder
  std::string caption;  ///< the Markdown image's alternative text
  std::string svg;
};

/// heading.svg, pitch.svg, roll.svg and differences.svg of the compared epochs; none without
/// any.
std::vector<Figure> trial_figures(const calibration::Differences& differences);

/// The "## Figures" section of report.md linking the figures trial_figures makes of the same
/// epochs, in folder `dir` ("figures") beside it; empty without any epoch.
std::string figures_markdown(const calibration::Differences& differences, const std::string& dir);

}  // namespace attcal::report
