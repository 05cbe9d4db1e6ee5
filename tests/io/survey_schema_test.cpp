// SPDX-License-Identifier: MIT
// The survey file's definitions against the parser: every documented default is the default the
// parser applies, every word is accepted, every range end behaves as documented, every required
// key is required, every section rejects unknown keys, and docs/survey-file.md shows the tables
// rendered from the definitions.
#include "attcal/io/survey_schema.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "attcal/core/error.hpp"
#include "attcal/io/survey.hpp"

namespace attcal::io {
namespace {

using ::testing::HasSubstr;

/// Extra lines per section; "antennas.antenna" lines go into the first antenna.
using Lines = std::map<std::string, std::vector<std::string>>;

/// A survey with everything required and the given extra lines, each section written only when
/// it is required or has lines. Returns the text and, through `line_of`, the line of each extra
/// line (1-based), for the error messages. With lines (or an empty list) for "reference", the
/// survey compares the sensor with a reference: [sensor], [reference] and [output] only.
std::string survey_text(const Lines& extra, std::map<std::string, std::size_t>* line_of = nullptr) {
  std::ostringstream t;
  std::size_t line = 0;
  auto put = [&](const std::string& s) {
    t << s << "\n";
    ++line;
  };
  auto put_extra = [&](const std::string& section) {
    const auto it = extra.find(section);
    if (it == extra.end()) return;
    for (const std::string& l : it->second) {
      put(l);
      if (line_of) (*line_of)[section + ":" + l] = line;
    }
  };
  auto put_sensor = [&] {
    put("[sensor]");
    put("file = \"mru.log\"");
    put_extra("sensor");
    if (extra.count("sensor.nominal_arcsec")) {
      put("[sensor.nominal_arcsec]");
      put_extra("sensor.nominal_arcsec");
    }
  };
  if (extra.count("reference")) {
    put_sensor();
    put("[reference]");
    put("file = \"ins.log\"");
    put_extra("reference");
    if (extra.count("output")) {
      put("[output]");
      put_extra("output");
    }
    return t.str();
  }
  // Raw observations when [gnss] sets format = "rinex" or a key of that format alone: the
  // antennas name observation files and [gnss] has the format and a navigation file.
  const auto gnss_lines = extra.find("gnss");
  bool rinex = false, has_format = false, has_navigation = false;
  for (const std::string& l : gnss_lines == extra.end() ? std::vector<std::string>{} : gnss_lines->second) {
    const std::string key = l.substr(0, l.find(' '));
    has_format = has_format || key == "format";
    has_navigation = has_navigation || key == "navigation";
    rinex = rinex || l == "format = \"rinex\"";
    for (const SurveyKey& k : survey_section("gnss").keys) rinex = rinex || (k.rinex_only && k.name == key);
  }
  put("[antennas]");
  put_extra("antennas");
  const char* antennas[3][2] = {{"A1", "[0, 0, 0]"}, {"A2", "[0.2, 14.4, 0]"}, {"A3", "[15.1, 0.1, -0.1]"}};
  for (int i = 0; i < 3; ++i) {
    put("[[antennas.antenna]]");
    put(std::string("name = \"") + antennas[i][0] + "\"");
    put(std::string("xyz_m = ") + antennas[i][1]);
    put(std::string(rinex ? "observations = \"" : "positions = \"") + antennas[i][0] + (rinex ? ".obs\"" : ".pos\""));
    if (i == 0) put_extra("antennas.antenna");
  }
  for (const std::string section : {"gnss", "adjustment", "output", "soundings"}) {
    if (!extra.count(section)) continue;
    put("[" + section + "]");
    if (section == "gnss" && rinex && !has_format) put("format = \"rinex\"");
    if (section == "gnss" && rinex && !has_navigation) put("navigation = [\"brdc.nav\"]");
    put_extra(section);
  }
  put_sensor();
  put("[plan]");
  put("gnss_sigma_enu_m = [0.005, 0.005, 0.01]");
  put_extra("plan");
  if (extra.count("plan.sensor_noise_arcsec")) {
    put("[plan.sensor_noise_arcsec]");
    put_extra("plan.sensor_noise_arcsec");
  }
  return t.str();
}

/// Sections whose keys the generic cases below exercise (the top level and the antennas are
/// structure, covered by their own cases).
bool generic(const SurveySection& s) { return !s.name.empty() && s.name != "antennas.antenna"; }

/// The parts of a survey that say where things are in the file, not what they are.
Survey without_lines(Survey s) {
  s.last_line = 0;
  for (SurveyAntenna& a : s.antennas) a.line = 0;
  s.gnss.line = 0;
  if (s.plan) s.plan->line = 0;
  return s;
}

std::string number_literal(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  std::string s = o.str();
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

TEST(SurveySchema, DocumentedDefaultsAreTheParsersDefaults) {
  // [reference] in a survey of its own (it excludes [antennas], [gnss], [adjustment], [plan]).
  const Survey bare = parse_survey(survey_text({}), "s.toml");
  const Survey bare_reference = parse_survey(survey_text({{"reference", {}}}), "s.toml");
  // The raw-observation keys in a survey of that format.
  const Survey bare_rinex = parse_survey(survey_text({{"gnss", {"format = \"rinex\""}}}), "s.toml");
  Lines defaults, reference_defaults{{"reference", {}}}, rinex_defaults;
  int written = 0;
  for (const SurveySection& s : survey_schema()) {
    if (!generic(s)) continue;
    for (const SurveyKey& k : s.keys) {
      if (k.required || k.default_text.empty()) continue;
      // A sub-table's keys are written in their own section, its inline form is checked below.
      if (k.value == SurveyValue::table) continue;
      Lines& into = s.name == "reference" ? reference_defaults : k.rinex_only ? rinex_defaults : defaults;
      into[std::string(s.name)].push_back(std::string(k.name) + " = " + std::string(k.default_text));
      ++written;
    }
  }
  EXPECT_GT(written, 40);
  EXPECT_EQ(reference_defaults["reference"].size(), 9u);
  const Survey with = parse_survey(survey_text(defaults), "s.toml");
  EXPECT_TRUE(without_lines(with) == without_lines(bare)) << survey_text(defaults);
  const Survey with_reference = parse_survey(survey_text(reference_defaults), "s.toml");
  EXPECT_TRUE(without_lines(with_reference) == without_lines(bare_reference)) << survey_text(reference_defaults);
  EXPECT_EQ(rinex_defaults["gnss"].size(), 7u);
  const Survey with_rinex = parse_survey(survey_text(rinex_defaults), "s.toml");
  EXPECT_TRUE(without_lines(with_rinex) == without_lines(bare_rinex)) << survey_text(rinex_defaults);

  // The inline forms the parent keys document.
  Lines inline_tables;
  for (const SurveySection& s : survey_schema()) {
    if (!generic(s)) continue;
    for (const SurveyKey& k : s.keys) {
      if (k.value == SurveyValue::table && !k.default_text.empty()) {
        inline_tables[std::string(s.name)].push_back(std::string(k.name) + " = " + std::string(k.default_text));
      }
    }
  }
  ASSERT_EQ(inline_tables.size(), 2u);
  const Survey inlined = parse_survey(survey_text(inline_tables), "s.toml");
  EXPECT_TRUE(without_lines(inlined) == without_lines(bare));
}

TEST(SurveySchema, EveryWordIsAcceptedAndOthersAreRejected) {
  int words = 0;
  for (const SurveySection& s : survey_schema()) {
    if (!generic(s)) continue;
    for (const SurveyKey& k : s.keys) {
      if (k.value != SurveyValue::word) continue;
      ASSERT_FALSE(k.words.empty());
      for (std::string_view w : k.words) {
        const Lines lines{{std::string(s.name), {std::string(k.name) + " = \"" + std::string(w) + "\""}}};
        EXPECT_NO_THROW(parse_survey(survey_text(lines), "s.toml")) << s.name << "." << k.name << " = " << w;
        ++words;
      }
      const std::string bad = std::string(k.name) + " = \"no-such-word\"";
      std::map<std::string, std::size_t> line_of;
      const std::string text = survey_text({{std::string(s.name), {bad}}}, &line_of);
      try {
        parse_survey(text, "s.toml");
        ADD_FAILURE() << s.name << "." << k.name << " accepted no-such-word";
      } catch (const InputError& e) {
        EXPECT_EQ(e.line(), line_of[std::string(s.name) + ":" + bad]);
        EXPECT_THAT(e.what(), HasSubstr("is not one of: " + std::string(k.words.front())));
      }
    }
  }
  EXPECT_GT(words, 15);
}

TEST(SurveySchema, RangeEndsBehaveAsDocumented) {
  int ends = 0;
  for (const SurveySection& s : survey_schema()) {
    if (!generic(s)) continue;
    for (const SurveyKey& k : s.keys) {
      if (!k.range || k.value == SurveyValue::xyz) continue;
      const SurveyRange& r = *k.range;
      const bool integer = k.value == SurveyValue::integer;
      // Just outside each end: a thousandth of the span, or one for integers.
      const double step = integer ? 1.0 : 1e-3 * (r.hi - r.lo);
      struct Case {
        double v;
        bool accepted;
      };
      const std::vector<Case> cases{{r.lo, !r.open_low},
                                    {r.hi, !r.open_high},
                                    {r.lo - step, false},
                                    {r.hi + step, false},
                                    {integer ? std::floor(0.5 * (r.lo + r.hi)) : 0.5 * (r.lo + r.hi), true}};
      for (const Case& c : cases) {
        const std::string literal = integer ? std::to_string(static_cast<long>(c.v)) : number_literal(c.v);
        const std::string line = std::string(k.name) + " = " + literal;
        std::map<std::string, std::size_t> line_of;
        const std::string text = survey_text({{std::string(s.name), {line}}}, &line_of);
        ++ends;
        if (c.accepted) {
          EXPECT_NO_THROW(parse_survey(text, "s.toml")) << s.name << "." << line;
          continue;
        }
        try {
          parse_survey(text, "s.toml");
          ADD_FAILURE() << s.name << "." << line << " accepted, the range is " << r.text();
        } catch (const InputError& e) {
          EXPECT_EQ(e.line(), line_of[std::string(s.name) + ":" + line]);
          EXPECT_THAT(e.what(), HasSubstr("is out of range " + r.text()));
        }
      }
    }
  }
  EXPECT_GT(ends, 100);
}

TEST(SurveySchema, IntegersMustBeWhole) {
  std::map<std::string, std::size_t> line_of;
  const std::string text = survey_text({{"adjustment", {"max_iterations = 2.5"}}}, &line_of);
  try {
    parse_survey(text, "s.toml");
    ADD_FAILURE() << "max_iterations = 2.5 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line_of["adjustment:max_iterations = 2.5"]);
    EXPECT_THAT(e.what(), HasSubstr("[adjustment].max_iterations must be a whole number"));
  }
}

TEST(SurveySchema, EverySectionRejectsUnknownKeys) {
  for (const SurveySection& s : survey_schema()) {
    if (s.name.empty()) continue;
    const std::string bad = "no_such_key = 1";
    std::map<std::string, std::size_t> line_of;
    const std::string text = survey_text({{std::string(s.name), {bad}}}, &line_of);
    try {
      parse_survey(text, "s.toml");
      ADD_FAILURE() << s.title() << " accepted an unknown key";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line_of[std::string(s.name) + ":" + bad]);
      EXPECT_THAT(e.what(), HasSubstr("unknown key 'no_such_key' in [" + std::string(s.name) + "]"));
    }
  }
}

TEST(SurveySchema, RequiredKeysAreRequired) {
  // Each required key's removal from a complete survey is an error; the survey is otherwise valid.
  const std::string complete = survey_text({});
  ASSERT_NO_THROW(parse_survey(complete, "s.toml"));
  int required = 0;
  for (const SurveySection& s : survey_schema()) {
    for (const SurveyKey& k : s.keys) {
      if (!k.required) continue;
      ++required;
      std::string text;
      if (s.name == "reference") {
        text = survey_text({{"reference", {}}});
        ASSERT_EQ(k.name, "file");
        text.erase(text.find("file = \"ins.log\"\n"), 17);
      } else if (s.name == "antennas" && k.name == "antenna") {
        text = "[antennas]\nsigma_m = 0.01\n";
      } else {
        // Drop the first line that sets the key (in antenna 1 for the antennas' keys).
        std::istringstream in(complete);
        std::string line;
        bool dropped = false;
        while (std::getline(in, line)) {
          if (!dropped && line.rfind(std::string(k.name) + " = ", 0) == 0) {
            dropped = true;
            continue;
          }
          text += line + "\n";
        }
        ASSERT_TRUE(dropped) << k.name;
      }
      EXPECT_THROW(parse_survey(text, "s.toml"), InputError) << s.title() << " " << k.name;
    }
  }
  // antenna, its name and xyz_m, sensor file, reference file, plan sigmas; [antennas] itself is
  // required unless there is a [reference] (Survey.AntennasOrReference), an antenna's positions
  // or observations as its [gnss] format says (Survey.RawObservations).
  EXPECT_EQ(required, 6);
}

TEST(SurveySchema, ReferenceDocumentShowsTheDefinitions) {
  const std::filesystem::path doc = std::filesystem::path(ATTCAL_SOURCE_DIR) / "docs" / "survey-file.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string rendered = survey_reference_markdown(text);
  // Every section has its block.
  for (const SurveySection& s : survey_schema()) {
    const std::string name = s.name.empty() ? "top" : std::string(s.name);
    EXPECT_THAT(text, HasSubstr("<!-- survey-schema: " + name + " -->")) << "docs/survey-file.md lacks " << s.title();
  }
  if (rendered != text) {
    const std::filesystem::path out = std::filesystem::current_path() / "survey-file.md";
    std::ofstream(out) << rendered;
    ADD_FAILURE() << "docs/survey-file.md differs from the survey definitions (src/io/survey_schema.cpp); the rendered "
                     "version is " << out << ": copy it over docs/survey-file.md";
  }
}

TEST(SurveySchema, RendersBlocksAndRejectsBrokenOnes) {
  const std::string doc = "intro\n<!-- survey-schema: soundings -->\nold\n<!-- end survey-schema -->\nafter\n";
  const std::string out = survey_reference_markdown(doc);
  EXPECT_EQ(out, "intro\n<!-- survey-schema: soundings -->\n" + survey_key_table(survey_section("soundings")) +
                     "<!-- end survey-schema -->\nafter\n");
  EXPECT_THAT(out, HasSubstr("| `depth_m` | number in (0, 12000] | `20` | depth below the transducer, metres |"));
  EXPECT_THROW(survey_reference_markdown("<!-- survey-schema: soundings -->\n"), std::invalid_argument);
  EXPECT_THROW(survey_reference_markdown("<!-- survey-schema: nowhere -->\n<!-- end survey-schema -->"),
               std::invalid_argument);
}

}  // namespace
}  // namespace attcal::io
