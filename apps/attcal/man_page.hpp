// SPDX-License-Identifier: MIT
#pragma once
// Manual pages (roff, man(7)) generated from the same CLI11 definitions as --help: one for
// attcal itself and one per verb (attcal-VERB.1). The build writes them with
// `attcal --man-pages DIR`; `cmake --install` puts them in share/man/man1.

#include <CLI/CLI.hpp>
#include <string>

namespace attcal::cli {

/// The page of `verb`, a subcommand of app, or of app itself when verb is app.
std::string man_page(const CLI::App& app, const CLI::App& verb);

/// Writes attcal.1 and attcal-VERB.1 for every verb into dir (created if needed). Throws
/// InputError when a page cannot be written.
void write_man_pages(const CLI::App& app, const std::string& dir);

}  // namespace attcal::cli
