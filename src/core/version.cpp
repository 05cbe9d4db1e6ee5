// SPDX-License-Identifier: MIT
#include "attcal/core/version.hpp"

#include "version_data.hpp"

namespace attcal {

std::string_view version() { return generated::kVersion; }

std::string_view git_revision() { return generated::kGitRevision; }

std::string version_line() {
  std::string line = "attcal " + std::string(version());
  if (!git_revision().empty()) line += " (" + std::string(git_revision()) + ")";
  return line;
}

}  // namespace attcal
