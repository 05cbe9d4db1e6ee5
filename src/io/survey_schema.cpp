// SPDX-License-Identifier: MIT
#include "attcal/io/survey_schema.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace attcal::io {
namespace {

using V = SurveyValue;

SurveyRange closed(double lo, double hi) { return {lo, hi, false, false}; }
SurveyRange open_low(double lo, double hi) { return {lo, hi, true, false}; }
SurveyRange open(double lo, double hi) { return {lo, hi, true, true}; }

SurveyKey number(std::string_view name, SurveyRange range, std::string_view default_text, std::string_view meaning) {
  return {name, V::number, false, default_text, meaning, range, {}};
}

SurveyKey word(std::string_view name, std::vector<std::string_view> words, std::string_view default_text,
               std::string_view meaning) {
  return {name, V::word, false, default_text, meaning, std::nullopt, std::move(words)};
}

SurveyKey flag(std::string_view name, std::string_view default_text, std::string_view meaning) {
  return {name, V::boolean, false, default_text, meaning, std::nullopt, {}};
}

SurveyKey required(std::string_view name, SurveyValue value, std::string_view meaning) {
  return {name, value, true, "", meaning, std::nullopt, {}};
}

SurveyKey optional(std::string_view name, SurveyValue value, std::string_view meaning) {
  return {name, value, false, "", meaning, std::nullopt, {}};
}

/// `key`, allowed with [gnss] format = "rinex" only.
SurveyKey rinex(SurveyKey key) {
  key.rinex_only = true;
  return key;
}

SurveyKey angles(std::string_view name, std::string_view default_text, std::string_view meaning) {
  return {name, V::table, false, default_text, meaning, std::nullopt, {}};
}

/// The heading, pitch and roll keys of a sub-table in arc seconds.
std::vector<SurveyKey> angle_keys(SurveyRange range, std::string_view default_text, std::string_view what) {
  std::vector<SurveyKey> keys;
  for (std::string_view angle : {"heading", "pitch", "roll"}) keys.push_back(number(angle, range, default_text, what));
  return keys;
}

/// The keys [sensor] and [reference] share, in their order in the reference; the two meanings
/// are those of `file` and `latency_s`.
std::vector<SurveyKey> source_keys(std::string_view log_meaning, std::string_view latency_meaning) {
  return {required("file", V::path, log_meaning),
          word("format", {"nmea", "tss1", "csv"}, "\"nmea\"",
               "`nmea` ($PASHR, $PSXN, $PRDID, $--HDT, detected per line), `tss1`, `csv`"),
          word("time_scale", {"utc", "gpst"}, "\"utc\"", "scale of the log's stamps: `utc` or `gpst`"),
          word("time_source", {"auto", "sentence", "logger"}, "\"auto\"",
               "`auto` (the sentence's own time where it has one, else the logger tag), `sentence`, `logger`"),
          number("latency_s", closed(-10.0, 10.0), "0", latency_meaning),
          flag("flip_heading", "false", "the log's heading sign is the opposite of the marine convention"),
          flag("flip_pitch", "false", "the log's pitch sign is the opposite of the marine convention"),
          flag("flip_roll", "false", "the log's roll sign is the opposite of the marine convention"),
          number("heading_offset_deg", closed(-360.0, 360.0), "0", "added to the log's heading, degrees"),
          word("roll_definition", {"euler", "tss"}, "\"euler\"",
               "`euler` (Tate-Bryant) or `tss` (roll to the horizontal plane, converted)"),
          optional("date", V::date, "UTC date for time-of-day sentences on lines without a logger tag")};
}

std::vector<SurveySection> make_schema() {
  std::vector<SurveySection> s;
  s.push_back({"",
               {optional("antennas", V::table,
                         "the antennas and their surveyed body-frame coordinates (required unless the survey has "
                         "[reference])"),
                optional("gnss", V::table, "the antennas' GNSS files: positions, or raw RINEX observations"),
                optional("adjustment", V::table, "the Gauss-Helmert adjustment and its tests"),
                optional("sensor", V::table, "the attitude sensor's log (required by `attcal run` and `attcal correct`)"),
                optional("reference", V::table,
                         "another attitude source the sensor is compared with, instead of [antennas] (then [gnss], "
                         "[adjustment], [plan] and [soundings] are errors)"),
                optional("output", V::table, "where the outputs go"),
                optional("plan", V::table, "the inputs of `attcal plan` (required by it)"),
                optional("soundings", V::table, "the sounding the sensor's errors are propagated to")}});

  s.push_back({"antennas",
               {word("frame", {"xstbd-yfwd-zup", "xfwd-ystbd-zdown"}, "\"xstbd-yfwd-zup\"",
                     "frame of the coordinates: `xstbd-yfwd-zup` (the paper's BF) or `xfwd-ystbd-zdown` (marine "
                     "vessel frame; converted)"),
                number("sigma_m", open_low(0.0, 1.0), "0.005",
                       "survey precision of each BF coordinate, 1 sigma, metres"),
                required("antenna", V::tables, "three or more antennas, antenna 1 first")}});
  s.push_back({"antennas.antenna",
               {required("name", V::string, "unique name, used in reports (`A1`)"),
                required("xyz_m", V::xyz, "surveyed BF coordinates, metres (antennas 1 mm apart or less are an error)"),
                optional("positions", V::path, "the antenna's position file (required unless [gnss] format is `rinex`)"),
                optional("observations", V::path,
                         "the antenna's RINEX observation file (2.1x or 3.0x; required with [gnss] format `rinex`, an "
                         "error otherwise)")}});

  s.push_back({"gnss",
               {word("format", {"rtklib-pos", "nmea", "csv", "rinex"}, "\"rtklib-pos\"",
                     "`rtklib-pos` (any RTKLIB `.pos` form), `nmea` (GGA + GST, ZDA for dates), `csv` "
                     "(`docs/formats/position-csv.md`), `rinex` (raw observations: the carrier-phase baselines are "
                     "computed, `docs/gnss.md`)"),
                word("min_quality", {"fix", "float"}, "\"fix\"",
                     "`fix` or `float`: worse epochs are rejected and counted"),
                number("max_time_offset_s", closed(0.0, 0.5), "0.005",
                       "antennas' records closer than this are one epoch, seconds"),
                word("covariance", {"correlated", "independent"}, "\"correlated\"",
                     "`correlated`: baselines correlate through antenna 1 (rigorous); `independent`: the paper's "
                     "block-diagonal model"),
                number("sigma_floor_m", open_low(0.0, 1.0), "0.001",
                       "standard deviations below it (RTKLIB prints 0.0000 for fixed solutions) are raised to it "
                       "and counted, metres"),
                optional("date", V::date, "UTC date for NMEA files without ZDA"),
                rinex({"navigation", V::paths, false, "", "`rinex`: the broadcast navigation files (RINEX 3 mixed, "
                       "or 2 GPS), required", std::nullopt, {}}),
                rinex(number("elevation_mask_deg", closed(0.0, 89.9), "15", "`rinex`: elevation mask, degrees")),
                rinex({"systems", V::string, false, "\"GRECJ\"",
                       "`rinex`: satellite systems by RINEX letter, of `G` GPS, `R` GLONASS, `E` Galileo, `C` BeiDou, "
                       "`J` QZSS, `I` NavIC (GLONASS with receivers of one make and model: `docs/gnss.md`)",
                       std::nullopt, {}}),
                rinex({"signals", V::strings, false, "", "`rinex`: the signals used, RINEX codes with the system "
                       "letter (`[\"G1C\", \"E1C\"]`); default every signal with code and phase", std::nullopt, {}}),
                rinex(word("motion", {"kinematic", "static"}, "\"kinematic\"",
                           "`rinex`: `kinematic` (the vessel moves) or `static` (the antennas stand still, e.g. at "
                           "the dock)")),
                rinex(number("static_start_s", closed(0.0, 86400.0), "0",
                             "`rinex`, kinematic: seconds from the first epoch during which the antennas stand still "
                             "(a static start at the dock, the paper's 20 minutes), static baselines then")),
                rinex(number("ratio_threshold", closed(1.0, 1000.0), "3", "`rinex`: LAMBDA's ratio test of the integers")),
                rinex(word("ambiguity_mode", {"fix-and-hold", "continuous"}, "\"fix-and-hold\"",
                           "`rinex`: `fix-and-hold` (accepted integers are fed back to the float filter) or "
                           "`continuous` (they are not), as RTKLIB's `pos2-armode` (`docs/gnss.md`)")),
                rinex(flag("rigid_body", "true",
                           "`rinex`: integers are accepted only when the fixed baselines have the shape of the "
                           "surveyed antennas (chi-square test, `docs/gnss.md`)"))}});

  s.push_back({"adjustment",
               {number("significance", open_low(0.0, 0.5), "0.05", "global chi-square test of each epoch"),
                number("outlier_significance", open_low(0.0, 0.5), "0.001",
                       "data snooping, per antenna (four antennas or more)"),
                {"max_iterations", V::integer, false, "10", "Gauss-Helmert iterations", closed(1, 100), {}},
                flag("exclude_outliers", "true",
                     "re-solve without an antenna that data snooping rejects; an epoch whose antenna 1 is rejected "
                     "has no attitude"),
                number("max_angle_sd_deg", open_low(0.0, 90.0), "1.0",
                       "an epoch whose predicted sd of any angle exceeds it is rejected as weak geometry "
                       "(collinear antennas, baselines shorter than their noise), degrees")}});

  s.push_back({"sensor", source_keys("the sensor's log", "known latency, subtracted from the sensor's stamps, seconds")});
  {
    std::vector<SurveyKey>& keys = s.back().keys;
    keys.insert(keys.begin() + 5,
                {number("max_gap_s", open_low(0.0, 60.0), "0.2",
                        "no interpolation across larger gaps between sensor samples, seconds"),
                 angles("nominal_arcsec", "{ heading = 360, pitch = 180, roll = 180 }",
                        "the manufacturer's accuracy, arc seconds, for the verdict (RMSE <= nominal)")});
  }
  s.push_back({"sensor.nominal_arcsec", angle_keys(open_low(0.0, 1e6), "", "the manufacturer's accuracy, arc seconds")});
  s.back().keys[0].default_text = "360";
  s.back().keys[1].default_text = "180";
  s.back().keys[2].default_text = "180";

  s.push_back({"reference", source_keys("the reference's log: its samples are the epochs at which the sensor is "
                                         "interpolated and compared",
                                         "known latency, subtracted from the reference's stamps, seconds")});
  s.back().keys.push_back({"clock_files", V::paths, false, "", "logger-tagged NMEA files whose `$--ZDA` and `$--RMC` "
                           "times check the logger's clock (the sensor's and the reference's own files are checked "
                           "always)", std::nullopt, {}});

  s.push_back({"output",
               {optional("dir", V::path,
                         "output folder; `--out` on the command line overrides it; default `out/` beside the survey "
                         "file")}});

  s.push_back({"soundings",
               {number("depth_m", open_low(0.0, 12000.0), "20", "depth below the transducer, metres"),
                number("beam_angle_deg", closed(0.0, 85.0), "60", "beam angle from the vertical, degrees")}});

  s.push_back({"plan",
               {{"gnss_sigma_enu_m", V::xyz, true, "", "standard deviation of each antenna's GNSS position in east, "
                 "north, up, metres, each in (0, 1]", open_low(0.0, 1.0), {}},
                number("heading_step_deg", open_low(0.0, 90.0), "15",
                       "step of the table over marine headings 0 .. 360, degrees"),
                number("pitch_amplitude_deg", closed(0.0, 45.0), "5",
                       "pitch amplitude P at sea, degrees: the table's \"worst\" column takes the worst of pitch in "
                       "{-P, 0, P} x roll in {-R, 0, R}"),
                number("roll_amplitude_deg", closed(0.0, 45.0), "10", "roll amplitude R at sea, degrees"),
                number("duration_s", open_low(0.0, 1e6), "3600",
                       "length of the trial compared with the sensor, seconds"),
                number("rate_hz", open_low(0.0, 100.0), "1",
                       "GNSS epoch rate (the comparison is made at GNSS epochs), Hz; `duration_s * rate_hz` must be "
                       "at least 1"),
                number("correlation_time_s", closed(0.0, 1e5), "0",
                       "correlation time of the sensor-minus-GNSS differences (first-order Gauss-Markov), seconds; "
                       "0: white"),
                number("confidence", open(0.0, 1.0), "0.95", "two-sided confidence of the resolvable bias"),
                angles("sensor_noise_arcsec", "{ heading = 0, pitch = 0, roll = 0 }",
                       "white noise (1 sigma) of the attitude sensor, arc seconds; 0: only GNSS noise")}});
  s.push_back({"plan.sensor_noise_arcsec", angle_keys(closed(0.0, 1e6), "0", "white noise (1 sigma), arc seconds")});
  return s;
}

/// A number as the reference writes it: 0.5, 1e+06 -> 1000000.
std::string number_text(double v) { return fmt::format("{}", v); }

std::string type_text(const SurveyKey& k, const SurveySection& section) {
  switch (k.value) {
    case V::string: return "string";
    case V::path: return "string (path)";
    case V::number: return k.range ? "number in " + k.range->text() : "number";
    case V::integer: return k.range ? "integer in " + k.range->text() : "integer";
    case V::boolean: return "bool";
    case V::date: return "`\"YYYY-MM-DD\"`";
    case V::word: {
      std::string t = "one of";
      for (std::size_t i = 0; i < k.words.size(); ++i) t += fmt::format("{} `\"{}\"`", i ? "," : "", k.words[i]);
      return t;
    }
    case V::xyz: return k.range ? "[x, y, z], each in " + k.range->text() : "[x, y, z]";
    case V::table: {
      if (section.name.empty()) return "table";
      const std::string sub = section.name.empty() ? std::string(k.name) : fmt::format("{}.{}", section.name, k.name);
      for (const SurveySection& s : survey_schema()) {
        if (s.name != sub) continue;
        std::string t = "table `{ ";
        for (std::size_t i = 0; i < s.keys.size(); ++i) t += (i ? ", " : "") + std::string(s.keys[i].name);
        return t + " }`";
      }
      return "table";
    }
    case V::tables: return "array of tables";
    case V::paths: return "array of strings (paths)";
    case V::strings: return "array of strings";
  }
  return "";
}

}  // namespace

std::string SurveyRange::text() const {
  return fmt::format("{}{}, {}{}", open_low ? '(' : '[', number_text(lo), number_text(hi), open_high ? ')' : ']');
}

const SurveyKey& SurveySection::key(std::string_view key_name) const {
  for (const SurveyKey& k : keys) {
    if (k.name == key_name) return k;
  }
  throw std::logic_error("survey schema: " + title() + " defines no key '" + std::string(key_name) + "'");
}

std::string SurveySection::title() const {
  if (name.empty()) return "the top level";
  return name == "antennas.antenna" ? fmt::format("[[{}]]", name) : fmt::format("[{}]", name);
}

const std::vector<SurveySection>& survey_schema() {
  static const std::vector<SurveySection> schema = make_schema();
  return schema;
}

const SurveySection& survey_section(std::string_view name) {
  for (const SurveySection& s : survey_schema()) {
    if (s.name == name) return s;
  }
  throw std::logic_error("survey schema: no section '" + std::string(name) + "'");
}

std::string survey_key_table(const SurveySection& section) {
  std::string md = "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const SurveyKey& k : section.keys) {
    const std::string default_text =
        k.required ? "required" : k.default_text.empty() ? "none" : fmt::format("`{}`", k.default_text);
    md += fmt::format("| `{}` | {} | {} | {} |\n", k.name, type_text(k, section), default_text, k.meaning);
  }
  return md;
}

std::string survey_reference_markdown(std::string_view doc) {
  static constexpr std::string_view kOpen = "<!-- survey-schema: ";
  static constexpr std::string_view kClose = "<!-- end survey-schema -->";
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = doc.find(kOpen, pos);
    if (open == std::string_view::npos) break;
    const std::size_t name_end = doc.find(" -->", open);
    const std::size_t close = doc.find(kClose, open);
    if (name_end == std::string_view::npos || close == std::string_view::npos || name_end > close) {
      throw std::invalid_argument("survey reference: unterminated block at offset " + std::to_string(open));
    }
    std::string_view name = doc.substr(open + kOpen.size(), name_end - open - kOpen.size());
    if (name == "top") name = "";
    const SurveySection* section = nullptr;
    for (const SurveySection& s : survey_schema()) {
      if (s.name == name) section = &s;
    }
    if (!section) throw std::invalid_argument("survey reference: no section '" + std::string(name) + "'");
    const std::size_t header_end = name_end + 4;
    out += doc.substr(pos, header_end - pos);
    out += '\n';
    out += survey_key_table(*section);
    out += kClose;
    pos = close + kClose.size();
  }
  out += doc.substr(pos);
  return out;
}

}  // namespace attcal::io
