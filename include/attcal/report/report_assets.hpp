// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The files report.html embeds, read at run time from attcal's data folder
/// (<prefix>/share/attcal/report when installed; the build tree mirrors it beside the built
/// executable): the chart library uPlot (from npm, pinned by web/package-lock.json, MIT licence)
/// and the page's own script and style (web/report.js, web/report.css). The page carries them
/// inline, so that it opens offline as one file.

#include <string>

namespace attcal::report {

struct ReportAssets {
  std::string chart_script;  ///< uPlot.iife.min.js
  std::string chart_style;   ///< uPlot.min.css
  std::string chart_licence; ///< uPlot.LICENSE, carried in the page beside the library
  std::string page_script;   ///< report.js
  std::string page_style;    ///< report.css
};

/// Reads the five files from `folder`. Throws InputError naming the file when one cannot be
/// read, or when its text would end the element it is embedded in early (a script holding
/// "</script", a style holding "</style", the licence, carried in a comment, holding "--").
ReportAssets read_report_assets(const std::string& folder);

}  // namespace attcal::report
