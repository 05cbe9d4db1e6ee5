// SPDX-License-Identifier: MIT
#pragma once
// Where the executable finds its data (the demo trial, example scenarios, the chart library,
// script and style report.html embeds): <folder of the executable>/../share/attcal, the
// installed layout (GNUInstallDirs), which the build tree mirrors beside the built executable.
// Nothing is looked up in the source tree.

#include <filesystem>

namespace attcal::cli {

/// The data folder, from the executable's own path (/proc/self/exe).
std::filesystem::path data_dir();

}  // namespace attcal::cli
