// SPDX-License-Identifier: MIT
#pragma once
#include <filesystem>
#include <string>

#include "attcal/io/survey.hpp"

namespace attcal::cli {

/// --out when given, else the survey's [output] dir, else out/ beside the survey file.
inline std::string output_dir(const io::Survey& survey, const std::string& out_option) {
  if (!out_option.empty()) return out_option;
  if (!survey.output_dir.empty()) return survey.output_dir;
  return (std::filesystem::path(survey.dir) / "out").string();
}

}  // namespace attcal::cli
