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

bool contains_tag_end(std::string_view text, std::string_view tag) {
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  const std::string closing = "</" + std::string(tag);
  return std::search(text.begin(), text.end(), closing.begin(), closing.end(),
                     [&](char a, char b) { return lower(a) == b; }) != text.end();
}

std::string read_asset(const std::string& folder, const char* name, std::string_view tag) {
  const std::string path = (std::filesystem::path(folder) / name).string();
  std::string text = io::read_text_file(path);
  if (contains_tag_end(text, tag)) {
    throw InputError(path, 0, "holds \"</" + std::string(tag) + "\" and cannot be embedded in report.html");
  }
  return text;
}

}  // namespace

ReportAssets read_report_assets(const std::string& folder) {
  return {.chart_script = read_asset(folder, "uPlot.iife.min.js", "script"),
          .chart_style = read_asset(folder, "uPlot.min.css", "style"),
          .page_script = read_asset(folder, "report.js", "script"),
          .page_style = read_asset(folder, "report.css", "style")};
}

}  // namespace attcal::report
