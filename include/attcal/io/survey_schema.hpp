// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The survey file's definitions: every section, key, type, range, allowed word and default, in
/// one place. The parser (survey.hpp) validates against them and docs/survey-file.md's key tables
/// are rendered from them (survey_reference_markdown), so the reference cannot drift from what is
/// accepted.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace attcal::io {

/// What a key's value must be.
enum class SurveyValue {
  string,   ///< any string
  path,     ///< a file or folder, relative to the survey file
  number,   ///< integer or floating point
  integer,  ///< a whole number
  boolean,  ///< true or false
  date,     ///< "YYYY-MM-DD"
  word,     ///< one of SurveyKey::words
  xyz,      ///< [x, y, z], three numbers
  paths,    ///< an array of files, each relative to the survey file
  strings,  ///< an array of strings
  table,    ///< an inline or sub-table: the section named `<section>.<key>`
  tables,   ///< an array of tables [[section.key]]: the section named `<section>.<key>`
};

/// Accepted interval lo .. hi, each end open or closed.
struct SurveyRange {
  double lo = 0.0;
  double hi = 0.0;
  bool open_low = false;
  bool open_high = false;

  bool contains(double v) const { return (open_low ? v > lo : v >= lo) && (open_high ? v < hi : v <= hi); }
  /// "(0, 1]", "[0, 0.5]"...
  std::string text() const;
};

struct SurveyKey {
  std::string_view name;
  SurveyValue value = SurveyValue::string;
  bool required = false;
  /// The value that applies when the key is absent, as it would be written in the file; empty
  /// when the key is required or its absence means "none".
  std::string_view default_text;
  std::string_view meaning;  ///< markdown, one line
  std::optional<SurveyRange> range;   ///< number and integer keys
  std::vector<std::string_view> words;  ///< word keys, the first-listed need not be the default
  /// A [gnss] key of raw observations: an error unless [gnss] format = "rinex".
  bool rinex_only = false;
};

struct SurveySection {
  /// TOML path of the table: "" for the top level, "gnss", "antennas.antenna", "sensor.nominal_arcsec".
  std::string_view name;
  std::vector<SurveyKey> keys;

  /// The key's definition; std::logic_error when the section does not define it (a programming error).
  const SurveyKey& key(std::string_view key_name) const;
  /// "[gnss]", "[[antennas.antenna]]", "the top level".
  std::string title() const;
};

/// Every section, in the order of the reference.
const std::vector<SurveySection>& survey_schema();

/// The section's definition; std::logic_error when there is none.
const SurveySection& survey_section(std::string_view name);

/// The markdown table of a section's keys (key, type, default, meaning), ending in a newline.
std::string survey_key_table(const SurveySection& section);

/// `doc` with every generated block replaced by the named section's table. A block is
///   <!-- survey-schema: gnss -->
///   ...anything...
///   <!-- end survey-schema -->
/// Throws std::invalid_argument for an unterminated block or an unknown section.
std::string survey_reference_markdown(std::string_view doc);

}  // namespace attcal::io
