// SPDX-License-Identifier: MIT
#pragma once
// Pieces of report.html: escaping, and values rendered from summary.json with the JSON pointer
// of their source (data-summary) and the unit they are shown in (data-unit), which the browser
// test reads back against summary.json.

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/calibration/comparison.hpp"
#include "attcal/report/display_series.hpp"
#include "attcal/time/time.hpp"

namespace attcal::report::html {

/// Text for HTML content and attribute values: & < > " ' escaped.
std::string escape(std::string_view text);

/// The JSON pointer (RFC 6901) of the tokens, "~" and "/" escaped: {"a", "b/c"} -> "/a/b~1c".
std::string pointer(std::initializer_list<std::string_view> tokens);

/// How a summary.json value is shown. The value's unit in summary.json is in brackets.
enum class Unit {
  dms,       ///< [arc seconds] as format_dms writes it, 0.01"
  arcsec,    ///< [arc seconds] signed, 0.1"
  count,     ///< [integer]
  ms,        ///< [seconds] as milliseconds, 0.01 ms
  metres,    ///< [metres] 0.001 m
  share,     ///< [fraction] as a percentage, 1 %
  verdict,   ///< [bool] "pass" / "FAIL"
  fixed6,    ///< [plain number] 6 decimals
};

/// The value at `ptr` in `summary` shown in `unit`; "–" where it is missing or null.
std::string text(const nlohmann::json& summary, const std::string& ptr, Unit unit);

/// <TAG data-summary="ptr" data-unit="unit"[ class="cls"]>text</TAG>, TAG "td" or "span".
std::string value(const nlohmann::json& summary, const std::string& ptr, Unit unit, std::string_view tag = "td",
                  std::string_view cls = {});

/// The value at `ptr` as a number; NaN where missing or not a number.
double number(const nlohmann::json& summary, const std::string& ptr);

/// An angle (radians) that summary.json does not hold, in the paper's DMS form.
std::string dms(double rad);

/// `path` relative to `base` (the survey's folder) when it lies inside it, else as given:
/// <code title="full path">shown path</code>; an en dash for an empty path.
std::string file(const std::string& path, const std::string& base);

/// "YYYY-MM-DD hh:mm:ss.sss" and the scale.
std::string time_text(const Time& t);

/// A GPST time as its GPST clock reading in Unix-style seconds (1980-01-06 is 315 964 800 s after
/// 1970-01-01 on a calendar without leap seconds), which the page formats as calendar time
/// without a zone conversion.
double clock_s(const Time& t);

/// The values rounded to multiples of `step` (their unit), NaN as null.
nlohmann::json rounded_array(const std::vector<double>& v, double step);

/// One series of a DisplaySeries by its name in the page's data, its values rounded to `step`
/// (their unit): the page carries what a chart can show, not 17 digits.
struct Named {
  const char* name;
  double step;
};

/// {"x": [...] (ms), "epochs", "reduced", name: [...], ...}, NaN as null.
nlohmann::json series_json(const DisplaySeries& d, std::initializer_list<Named> names);

/// JSON for <script type="application/json">: every '<' (only ever inside a string) written as
/// \u003c, so that no text in the data can end the element.
std::string embeddable(const nlohmann::json& j);

/// The differences' reference heading (EpochDifference::gnss) made continuous (no jump at north),
/// degrees: the first value in [0, 360), each next one the previous plus the wrapped change; NaN
/// where absent, the next one continuing from the last present. The page labels it modulo 360.
std::vector<double> unwrapped_heading_deg(const calibration::Differences& differences);

/// The three angles in the paper's table order (pitch, roll, heading).
inline constexpr std::string_view kTableOrder[3] = {"pitch", "roll", "heading"};

/// Sections of the page (html_sections.cpp), each "<section id=...>...</section>".
std::string tables_section(const nlohmann::json& summary, const calibration::Comparison& comparison);
std::string latency_section(const nlohmann::json& summary);
std::string misalignment_section(const nlohmann::json& summary);
std::string uncertainty_section(const nlohmann::json& summary);
std::string error_bins_section(const nlohmann::json& summary);
std::string soundings_section(const nlohmann::json& summary);
/// File names relative to `base` (html::file).
std::string accounting_section(const nlohmann::json& summary, const std::string& base);

}  // namespace attcal::report::html
