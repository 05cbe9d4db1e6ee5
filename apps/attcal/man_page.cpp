// SPDX-License-Identifier: MIT
#include "man_page.hpp"

#include <filesystem>
#include <fstream>

#include "attcal/core/error.hpp"
#include "attcal/core/version.hpp"
#include "command.hpp"

namespace attcal::cli {
namespace {

/// Text escaped for roff: backslashes doubled, a leading '.' or '\'' protected, '-' as \-.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
    line_start = c == '\n';
  }
  return out;
}

std::string page_name(const CLI::App& app, const CLI::App& verb) {
  return &verb == &app ? std::string("attcal") : "attcal-" + verb.get_name();
}

void option_entries(const CLI::App& verb, bool positional, std::string& out) {
  for (const CLI::Option* o : verb.get_options()) {
    if (o->get_group().empty() || o->nonpositional() == positional) continue;  // hidden, or the other kind
    out += ".TP\n\\fB" + roff(positional ? o->get_name(true) : o->get_name(false, true)) + "\\fR";
    if (!positional && o->get_expected_max() != 0 && !o->get_type_name().empty()) {
      out += " \\fI" + roff(o->get_type_name()) + "\\fR";
    }
    out += "\n" + roff(o->get_description());
    if (!o->get_default_str().empty()) out += " (default: " + roff(o->get_default_str()) + ")";
    if (o->get_required()) out += ". Required.";
    out += "\n";
  }
}

}  // namespace

std::string man_page(const CLI::App& app, const CLI::App& verb) {
  const bool top = &verb == &app;
  std::string upper = page_name(app, verb);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string out = ".TH " + upper + " 1 \"\" \"" + roff(version_line()) + "\" \"attcal manual\"\n";
  out += ".SH NAME\n" + roff(page_name(app, verb)) + " \\- " + roff(top ? "field check and calibration of vessel attitude sensors" : verb.get_description()) + "\n";
  out += ".SH SYNOPSIS\n\\fBattcal\\fR";
  out += top ? " [\\fIOPTIONS\\fR] \\fIVERB\\fR [\\fIARGS\\fR]\n" : " \\fB" + roff(verb.get_name()) + "\\fR [\\fIOPTIONS\\fR]";
  if (!top) {
    for (const CLI::Option* o : verb.get_options()) {
      if (!o->nonpositional() && !o->get_group().empty()) out += " \\fI" + roff(o->get_name(true)) + "\\fR";
    }
    out += "\n";
  }
  out += ".SH DESCRIPTION\n" + roff(verb.get_description()) + "\n";
  if (top) {
    out += ".SH VERBS\n";
    for (const CLI::App* sub : app.get_subcommands({})) {
      out += ".TP\n\\fB" + roff(sub->get_name()) + "\\fR\n" + roff(sub->get_description()) +
             " See \\fB" + roff(page_name(app, *sub)) + "\\fR(1).\n";
    }
  } else {
    std::string arguments;
    option_entries(verb, /*positional=*/true, arguments);
    if (!arguments.empty()) out += ".SH ARGUMENTS\n" + arguments;
  }
  std::string options;
  option_entries(verb, /*positional=*/false, options);
  if (!options.empty()) out += ".SH OPTIONS\n" + options;
  out += ".SH EXIT STATUS\n.TP\n" + std::to_string(kExitOk) + "\ndone.\n.TP\n" + std::to_string(kExitBadInput) +
         "\nbad input: a message names the file, the line and what is wrong.\n.TP\n" +
         std::to_string(kExitNominalExceeded) + "\nwith \\fB\\-\\-strict\\fR: the sensor fails its nominal accuracy.\n";
  out += ".SH SEE ALSO\n";
  if (top) {
    bool first = true;
    for (const CLI::App* sub : app.get_subcommands({})) {
      out += (first ? "" : ", ") + std::string("\\fB") + roff(page_name(app, *sub)) + "\\fR(1)";
      first = false;
    }
    out += "\n";
  } else {
    out += "\\fBattcal\\fR(1)\n";
  }
  return out;
}

void write_man_pages(const CLI::App& app, const std::string& dir) {
  std::filesystem::create_directories(dir);
  auto write = [&](const CLI::App& verb) {
    const std::string path = (std::filesystem::path(dir) / (page_name(app, verb) + ".1")).string();
    std::ofstream out(path);
    out << man_page(app, verb);
    if (!out) throw InputError(path, 0, "cannot write the manual page");
  };
  write(app);
  for (const CLI::App* sub : app.get_subcommands({})) write(*sub);
}

}  // namespace attcal::cli
