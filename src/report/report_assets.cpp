// SPDX-License-Identifier: MIT
#include "attcal/report/report_assets.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string_view>

#include "attcal/core/error.hpp"
#include "attcal/io/text_file.hpp"

namespace attcal::report {
namespace {

// Case-insensitive search (HTML tag names are); `what` in lower case.
bool contains(std::string_view text, std::string_view what) {
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  return std::search(text.begin(), text.end(), what.begin(), what.end(),
                     [&](char a, char b) { return lower(a) == b; }) != text.end();
}

// The text of folder/name; `end` is what would end its element in the page early.
std::string read_asset(const std::string& folder, const char* name, std::string_view end) {
  const std::string path = (std::filesystem::path(folder) / name).string();
  std::string text = io::read_text_file(path);
  if (contains(text, end)) {
    throw InputError(path, 0, "holds \"" + std::string(end) + "\" and cannot be embedded in report.html");
  }
  return text;
}

}  // namespace

ReportAssets read_report_assets(const std::string& folder) {
  return {.chart_script = read_asset(folder, "uPlot.iife.min.js", "</script"),
          .chart_style = read_asset(folder, "uPlot.min.css", "</style"),
          .chart_licence = read_asset(folder, "uPlot.LICENSE", "--"),
          .page_script = read_asset(folder, "report.js", "</script"),
          .page_style = read_asset(folder, "report.css", "</style")};
}

}  // namespace attcal::report
