// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The library's version, from one place (project(VERSION) in CMakeLists.txt), and the git
/// revision it was built from.

#include <string>
#include <string_view>

namespace attcal {

/// "MAJOR.MINOR.PATCH".
std::string_view version();

/// `git describe --always --dirty` of the source tree at build time; empty when not built from a
/// git checkout.
std::string_view git_revision();

/// "attcal 0.1.0 (revision)", or "attcal 0.1.0" without a revision.
std::string version_line();

}  // namespace attcal
