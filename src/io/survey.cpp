// SPDX-License-Identifier: MIT
#include "attcal/io/survey.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <fmt/format.h>
#include <toml++/toml.h>

#include "attcal/core/error.hpp"
#include "attcal/io/survey_schema.hpp"
#include "attcal/io/text_file.hpp"

namespace attcal::io {
namespace {

namespace fs = std::filesystem;

// The RINEX system letters a survey may name: GPS, GLONASS, Galileo, BeiDou, QZSS, NavIC.
constexpr std::string_view kSystemLetters = "GRECJI";

// kSystemLetters as the messages list them: "G R E C J I".
std::string system_letters_listed() {
  std::string out;
  for (const char c : kSystemLetters) {
    if (!out.empty()) out += ' ';
    out += c;
  }
  return out;
}

/// Reads one TOML table against its definition (survey_schema.hpp): keys it does not define,
/// values of the wrong type, out of their range or not one of their words are errors naming the
/// file and line. Reading a key the definition lacks is a programming error (std::logic_error).
class TableReader {
 public:
  TableReader(const toml::table& table, const SurveySection& section, const std::string& file)
      : table_(table), section_(section), file_(file) {}

  /// Every key of the table must be one the section defines.
  void allow() const {
    for (const auto& [key, node] : table_) {
      bool known = false;
      for (const SurveyKey& k : section_.keys) known = known || key.str() == k.name;
      if (!known) {
        throw InputError(file_, line(node), "unknown key '" + std::string(key.str()) + "' in " + where());
      }
    }
  }

  bool has(std::string_view key) const { return table_.contains(define(key).name); }

  std::optional<std::string> string(std::string_view key) const {
    const toml::node* n = table_.get(define(key).name);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(*n, key, "a string");
    return n->as_string()->get();
  }

  std::optional<double> number(std::string_view key) const {
    const toml::node* n = table_.get(define(key).name);
    if (!n) return std::nullopt;
    if (n->is_floating_point()) return n->as_floating_point()->get();
    if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
    fail(*n, key, "a number");
  }

  std::optional<bool> boolean(std::string_view key) const {
    const toml::node* n = table_.get(define(key).name);
    if (!n) return std::nullopt;
    if (!n->is_boolean()) fail(*n, key, "true or false");
    return n->as_boolean()->get();
  }

  /// The sub-table `key`, read against the section `<this section>.<key>`.
  std::optional<TableReader> table(std::string_view key) const {
    const toml::node* n = table_.get(define(key).name);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail(*n, key, "a table");
    const std::string sub = section_.name.empty() ? std::string(key) : std::string(section_.name) + "." + std::string(key);
    return TableReader(*n->as_table(), survey_section(sub), file_);
  }

  const toml::array* array(std::string_view key) const {
    const toml::node* n = table_.get(define(key).name);
    if (!n) return nullptr;
    if (!n->is_array()) fail(*n, key, "an array");
    return n->as_array();
  }

  /// A number within the key's range, or the fallback when absent.
  double checked(std::string_view key, double fallback) const {
    const auto v = number(key);
    if (!v) return fallback;
    const SurveyRange& range = define(key).range.value();
    if (!range.contains(*v)) {
      throw InputError(file_, line_of(key),
                       where() + "." + std::string(key) + " = " + std::to_string(*v) + " is out of range " + range.text());
    }
    return *v;
  }

  /// A whole number within the key's range, or the fallback when absent.
  int whole(std::string_view key, int fallback) const {
    const double v = checked(key, fallback);
    if (v != static_cast<double>(static_cast<int>(v))) fail(*table_.get(key), key, "a whole number");
    return static_cast<int>(v);
  }

  /// One of the key's words, mapped to its value; `words` must list the definition's words in order.
  template <class Enum>
  Enum choice(std::string_view key, Enum fallback, std::initializer_list<std::pair<std::string_view, Enum>> words) const {
    const SurveyKey& k = define(key);
    bool same = words.size() == k.words.size();
    for (std::size_t i = 0; same && i < k.words.size(); ++i) same = (words.begin() + i)->first == k.words[i];
    if (!same) throw std::logic_error("survey: the words of " + where() + "." + std::string(key) + " differ from its definition");
    const auto s = string(key);
    if (!s) return fallback;
    std::string list;
    for (const auto& [w, e] : words) {
      if (*s == w) return e;
      list += (list.empty() ? "" : ", ") + std::string(w);
    }
    throw InputError(file_, line_of(key), where() + "." + std::string(key) + " = \"" + *s + "\" is not one of: " + list);
  }

  std::size_t line_of(std::string_view key) const { return line(*table_.get(key)); }
  std::size_t line() const { return table_.source().begin.line; }
  std::string where() const { return section_.name.empty() ? "the top level" : "[" + std::string(section_.name) + "]"; }
  const std::string& file() const { return file_; }
  const SurveySection& section() const { return section_; }

  [[noreturn]] void fail(const toml::node& n, std::string_view key, std::string_view expected) const {
    throw InputError(file_, line(n), where() + "." + std::string(key) + " must be " + std::string(expected));
  }

 private:
  static std::size_t line(const toml::node& n) { return n.source().begin.line; }
  const SurveyKey& define(std::string_view key) const { return section_.key(key); }

  const toml::table& table_;
  const SurveySection& section_;
  const std::string& file_;
};

std::string resolve(const std::string& dir, const std::string& p) {
  const fs::path path(p);
  return path.is_absolute() || dir.empty() ? p : (fs::path(dir) / path).lexically_normal().string();
}

CalendarTime parse_date(const TableReader& t, std::string_view key) {
  const std::string s = *t.string(key);
  Time parsed;
  if (s.size() != 10 || !parse_iso(s, TimeScale::utc, parsed)) {
    throw InputError(t.file(), t.line_of(key), t.where() + "." + std::string(key) + " must be a date YYYY-MM-DD");
  }
  return parsed.calendar();
}

Eigen::Vector3d read_xyz(const TableReader& t) {
  const toml::array* a = t.array("xyz_m");
  if (!a) throw InputError(t.file(), t.line(), t.where() + " needs xyz_m = [x, y, z]");
  if (a->size() != 3) throw InputError(t.file(), t.line_of("xyz_m"), "xyz_m must have three numbers");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& n = (*a)[i];
    if (n.is_floating_point()) {
      v[static_cast<Eigen::Index>(i)] = n.as_floating_point()->get();
    } else if (n.is_integer()) {
      v[static_cast<Eigen::Index>(i)] = static_cast<double>(n.as_integer()->get());
    } else {
      throw InputError(t.file(), t.line_of("xyz_m"), "xyz_m must have three numbers");
    }
  }
  return v;
}

void read_antennas(const TableReader& t, Survey& s) {
  t.allow();
  enum class Frame { xstbd_yfwd_zup, xfwd_ystbd_zdown };
  const Frame frame = t.choice("frame", Frame::xstbd_yfwd_zup,
                               {{"xstbd-yfwd-zup", Frame::xstbd_yfwd_zup}, {"xfwd-ystbd-zdown", Frame::xfwd_ystbd_zdown}});
  s.sigma_m = t.checked("sigma_m", s.sigma_m);
  const toml::array* list = t.array("antenna");
  if (!list) throw InputError(s.path, t.line(), "[antennas] has no [[antennas.antenna]] entries");
  for (const toml::node& node : *list) {
    if (!node.is_table()) throw InputError(s.path, node.source().begin.line, "[[antennas.antenna]] must be tables");
    const TableReader a(*node.as_table(), survey_section("antennas.antenna"), s.path);
    a.allow();
    SurveyAntenna antenna;
    antenna.line = a.line();
    antenna.name = a.string("name").value_or("");
    if (antenna.name.empty()) throw InputError(s.path, a.line(), "an antenna needs a name");
    for (const SurveyAntenna& other : s.antennas) {
      if (other.name == antenna.name) throw InputError(s.path, a.line(), "antenna name '" + antenna.name + "' used twice");
    }
    const Eigen::Vector3d xyz = read_xyz(a);
    // x forward, y starboard, z down -> x starboard, y forward, z up.
    antenna.xyz_m = frame == Frame::xstbd_yfwd_zup ? xyz : Eigen::Vector3d(xyz.y(), xyz.x(), -xyz.z());
    // Two antennas cannot share a place: a copied line or a mistyped coordinate (1 mm apart or
    // less; real antennas are decimetres apart at the least).
    for (const SurveyAntenna& other : s.antennas) {
      if ((other.xyz_m - antenna.xyz_m).norm() <= 1e-3) {
        throw InputError(s.path, a.line_of("xyz_m"), "antenna '" + antenna.name + "' has the coordinates of antenna '" +
                                                         other.name + "' (1 mm apart or less)");
      }
    }
    // Which of the two a format needs is checked once [gnss] is read (check_antenna_files).
    if (const auto positions = a.string("positions")) antenna.positions = resolve(s.dir, *positions);
    if (const auto observations = a.string("observations")) antenna.observations = resolve(s.dir, *observations);
    s.antennas.push_back(std::move(antenna));
  }
  if (s.antennas.size() < 3) {
    throw InputError(s.path, t.line(), "at least three antennas are needed, the file names " +
                                           std::to_string(s.antennas.size()));
  }
}

/// The strings of an array key; `what` names their kind in the error.
std::vector<std::string> read_strings(const TableReader& t, std::string_view key, const char* what) {
  std::vector<std::string> out;
  if (const toml::array* list = t.array(key)) {
    for (const toml::node& n : *list) {
      if (!n.is_string()) throw InputError(t.file(), t.line_of(key), t.where() + "." + std::string(key) + " must be " + what);
      out.push_back(n.as_string()->get());
    }
  }
  return out;
}

void read_gnss(const TableReader& t, Survey& s) {
  t.allow();
  GnssSection& g = s.gnss;
  g.line = t.line();
  g.format = t.choice("format", g.format,
                      {{"rtklib-pos", GnssFormat::rtklib_pos},
                       {"nmea", GnssFormat::nmea},
                       {"csv", GnssFormat::csv},
                       {"rinex", GnssFormat::rinex}});
  g.min_quality = t.choice("min_quality", g.min_quality,
                           {{"fix", PositionQuality::fixed}, {"float", PositionQuality::floating}});
  g.max_time_offset_s = t.checked("max_time_offset_s", g.max_time_offset_s);
  g.covariance = t.choice("covariance", g.covariance,
                          {{"correlated", BaselineCovariance::correlated}, {"independent", BaselineCovariance::independent}});
  g.sigma_floor_m = t.checked("sigma_floor_m", g.sigma_floor_m);
  if (t.has("date")) g.date = parse_date(t, "date");

  // The raw-observation keys: with format = "rinex" only.
  if (g.format != GnssFormat::rinex) {
    for (const SurveyKey& k : t.section().keys) {
      const std::string_view key = k.name;
      if (k.rinex_only && t.has(key)) {
        throw InputError(s.path, t.line_of(key),
                         "[gnss]." + std::string(key) + " is for format = \"rinex\" (raw observations) only");
      }
    }
    return;
  }
  for (const std::string& file : read_strings(t, "navigation", "file names")) g.navigation.push_back(resolve(s.dir, file));
  if (g.navigation.empty()) {
    throw InputError(s.path, t.has("navigation") ? t.line_of("navigation") : t.line(),
                     "[gnss] format = \"rinex\" needs navigation = [\"file\", ...] (broadcast navigation)");
  }
  g.elevation_mask_deg = t.checked("elevation_mask_deg", g.elevation_mask_deg);
  if (const auto systems = t.string("systems")) {
    if (systems->empty()) throw InputError(s.path, t.line_of("systems"), "[gnss].systems names no system");
    for (const char c : *systems) {
      if (kSystemLetters.find(c) == std::string_view::npos) {
        throw InputError(s.path, t.line_of("systems"),
                         "[gnss].systems: '" + std::string(1, c) + "' is not one of " + system_letters_listed());
      }
    }
    g.systems = *systems;
  }
  g.signals = read_strings(t, "signals", "signal codes such as \"G1C\"");
  for (const std::string& code : g.signals) {
    // A RINEX 3 signal with its system: letter, band digit, tracking attribute ("G1C", "E5Q").
    const bool shape = code.size() == 3 && kSystemLetters.find(code[0]) != std::string_view::npos &&
                       code[1] >= '1' && code[1] <= '9' && std::isalpha(static_cast<unsigned char>(code[2]));
    if (!shape) {
      throw InputError(s.path, t.line_of("signals"),
                       "[gnss].signals: \"" + code + "\" is not a signal code such as \"G1C\" (system " +
                           system_letters_listed() + ", band, attribute)");
    }
  }
  g.kinematic = t.choice("motion", true, {{"kinematic", true}, {"static", false}});
  g.static_start_s = t.checked("static_start_s", g.static_start_s);
  if (!g.kinematic && t.has("static_start_s")) {
    throw InputError(s.path, t.line_of("static_start_s"),
                     "[gnss].static_start_s is for motion = \"kinematic\" (a static run is static throughout)");
  }
  g.ratio_threshold = t.checked("ratio_threshold", g.ratio_threshold);
  g.hold_ambiguities = t.choice("ambiguity_mode", true, {{"fix-and-hold", true}, {"continuous", false}});
  g.rigid_body = t.boolean("rigid_body").value_or(g.rigid_body);
}

/// Each antenna names the file its [gnss] format needs, and not the other one.
void check_antenna_files(Survey& s) {
  const bool rinex = s.gnss.format == GnssFormat::rinex;
  for (const SurveyAntenna& a : s.antennas) {
    const std::string who = "antenna '" + a.name + "'";
    if (rinex && a.observations.empty()) {
      throw InputError(s.path, a.line, who + " needs observations = \"file\" ([gnss] format is \"rinex\")");
    }
    if (rinex && !a.positions.empty()) {
      throw InputError(s.path, a.line, who + ": positions = is for position formats; [gnss] format is \"rinex\"");
    }
    if (!rinex && !a.observations.empty()) {
      throw InputError(s.path, a.line, who + ": observations = needs [gnss] format = \"rinex\"");
    }
    if (!rinex && a.positions.empty()) throw InputError(s.path, a.line, who + " needs positions = \"file\"");
  }
}

void read_adjustment(const TableReader& t, Survey& s) {
  t.allow();
  AdjustmentSection& a = s.adjustment;
  a.significance = t.checked("significance", a.significance);
  a.outlier_significance = t.checked("outlier_significance", a.outlier_significance);
  a.max_iterations = t.whole("max_iterations", a.max_iterations);
  a.exclude_outliers = t.boolean("exclude_outliers").value_or(a.exclude_outliers);
  a.max_angle_sd_deg = t.checked("max_angle_sd_deg", a.max_angle_sd_deg);
}

// The keys [sensor] and [reference] share (survey_schema.cpp source_keys).
SensorSection read_source(const TableReader& t, const Survey& s) {
  SensorSection x;
  const auto file = t.string("file");
  if (!file) throw InputError(s.path, t.line(), t.where() + " needs file = \"...\"");
  x.file = resolve(s.dir, *file);
  x.format = t.choice("format", x.format,
                      {{"nmea", SensorLogFormat::nmea}, {"tss1", SensorLogFormat::tss1}, {"csv", SensorLogFormat::csv}});
  x.time_scale = t.choice("time_scale", x.time_scale, {{"utc", TimeScale::utc}, {"gpst", TimeScale::gpst}});
  x.time_source = t.choice("time_source", x.time_source,
                           {{"auto", SensorTimeSource::automatic}, {"sentence", SensorTimeSource::sentence},
                            {"logger", SensorTimeSource::logger}});
  x.latency_s = t.checked("latency_s", x.latency_s);
  x.flip_heading = t.boolean("flip_heading").value_or(false);
  x.flip_pitch = t.boolean("flip_pitch").value_or(false);
  x.flip_roll = t.boolean("flip_roll").value_or(false);
  x.heading_offset_deg = t.checked("heading_offset_deg", 0.0);
  x.roll_definition = t.choice("roll_definition", x.roll_definition, {{"euler", SensorRoll::euler}, {"tss", SensorRoll::tss}});
  if (t.has("date")) x.date = parse_date(t, "date");
  return x;
}

void read_sensor(const TableReader& t, Survey& s) {
  t.allow();
  SensorSection x = read_source(t, s);
  x.max_gap_s = t.checked("max_gap_s", x.max_gap_s);
  if (const auto nominal = t.table("nominal_arcsec")) {
    nominal->allow();
    x.nominal_heading_arcsec = nominal->checked("heading", x.nominal_heading_arcsec);
    x.nominal_pitch_arcsec = nominal->checked("pitch", x.nominal_pitch_arcsec);
    x.nominal_roll_arcsec = nominal->checked("roll", x.nominal_roll_arcsec);
  }
  s.sensor = std::move(x);
}

void read_reference(const TableReader& t, Survey& s) {
  t.allow();
  ReferenceSection r;
  r.source = read_source(t, s);
  for (const std::string& file : read_strings(t, "clock_files", "file names")) r.clock_files.push_back(resolve(s.dir, file));
  s.reference = std::move(r);
}

void read_plan(const TableReader& t, Survey& s) {
  t.allow();
  PlanSection p;
  p.line = t.line();
  const toml::array* sigma = t.array("gnss_sigma_enu_m");
  if (!sigma) throw InputError(s.path, t.line(), "[plan] needs gnss_sigma_enu_m = [e, n, u] (metres, 1 sigma per antenna)");
  const std::size_t sigma_line = t.line_of("gnss_sigma_enu_m");
  if (sigma->size() != 3) throw InputError(s.path, sigma_line, "[plan].gnss_sigma_enu_m must have three numbers [e, n, u]");
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& n = (*sigma)[i];
    double v = 0.0;
    if (n.is_floating_point()) {
      v = n.as_floating_point()->get();
    } else if (n.is_integer()) {
      v = static_cast<double>(n.as_integer()->get());
    } else {
      throw InputError(s.path, sigma_line, "[plan].gnss_sigma_enu_m must have three numbers [e, n, u]");
    }
    const SurveyRange& range = t.section().key("gnss_sigma_enu_m").range.value();
    if (!range.contains(v)) {
      throw InputError(s.path, sigma_line,
                       "[plan].gnss_sigma_enu_m[" + std::to_string(i) + "] = " + std::to_string(v) + " is out of range " +
                           range.text());
    }
    p.gnss_sigma_enu_m[static_cast<Eigen::Index>(i)] = v;
  }
  p.heading_step_deg = t.checked("heading_step_deg", p.heading_step_deg);
  p.pitch_amplitude_deg = t.checked("pitch_amplitude_deg", p.pitch_amplitude_deg);
  p.roll_amplitude_deg = t.checked("roll_amplitude_deg", p.roll_amplitude_deg);
  p.duration_s = t.checked("duration_s", p.duration_s);
  p.rate_hz = t.checked("rate_hz", p.rate_hz);
  p.correlation_time_s = t.checked("correlation_time_s", p.correlation_time_s);
  p.confidence = t.checked("confidence", p.confidence);
  if (p.duration_s * p.rate_hz < 1.0) {
    throw InputError(s.path, t.has("duration_s") ? t.line_of("duration_s") : t.line(),
                     "[plan] duration_s * rate_hz = " + std::to_string(p.duration_s * p.rate_hz) +
                         ": the trial has no epoch");
  }
  if (const auto noise = t.table("sensor_noise_arcsec")) {
    noise->allow();
    p.sensor_noise_heading_arcsec = noise->checked("heading", 0.0);
    p.sensor_noise_pitch_arcsec = noise->checked("pitch", 0.0);
    p.sensor_noise_roll_arcsec = noise->checked("roll", 0.0);
  }
  s.plan = p;
}

void read_soundings(const TableReader& t, Survey& s) {
  t.allow();
  s.soundings.depth_m = t.checked("depth_m", s.soundings.depth_m);
  s.soundings.beam_angle_deg = t.checked("beam_angle_deg", s.soundings.beam_angle_deg);
}

}  // namespace

Survey parse_survey(std::string_view text, const std::string& path) {
  Survey s;
  s.path = path;
  s.dir = fs::path(path).parent_path().string();
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, e.source().begin.line, std::string(e.description()));
  }
  const TableReader top(root, survey_section(""), path);
  top.allow();
  s.last_line = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) +
                (text.empty() || text.back() == '\n' ? 0 : 1);
  if (const auto reference = top.table("reference")) {
    // The alternative to antennas: the sections that describe them, or use them, do not apply.
    for (std::string_view section : {"antennas", "gnss", "adjustment", "plan", "soundings"}) {
      if (const auto other = top.table(section)) {
        throw InputError(path, other->line(),
                         "[" + std::string(section) + "] and [reference] cannot both be given: a survey compares the "
                         "sensor either with GNSS antennas or with a reference");
      }
    }
    read_reference(*reference, s);
    if (!top.has("sensor")) {
      throw InputError(path, reference->line(), "[reference] needs a [sensor] section: the sensor it is compared with");
    }
  } else {
    const auto antennas = top.table("antennas");
    if (!antennas) throw InputError(path, 0, "no [antennas] section (nor a [reference] to compare the sensor with)");
    read_antennas(*antennas, s);
  }
  if (const auto gnss = top.table("gnss")) read_gnss(*gnss, s);
  check_antenna_files(s);
  if (const auto adjustment = top.table("adjustment")) read_adjustment(*adjustment, s);
  if (const auto sensor = top.table("sensor")) read_sensor(*sensor, s);
  if (const auto output = top.table("output")) {
    output->allow();
    if (const auto d = output->string("dir")) s.output_dir = resolve(s.dir, *d);
  }
  if (const auto plan = top.table("plan")) read_plan(*plan, s);
  if (const auto soundings = top.table("soundings")) read_soundings(*soundings, s);
  return s;
}

Survey read_survey(const std::string& path) { return parse_survey(read_text_file(path), path); }

std::string motion_description(bool kinematic, double static_start_s) {
  if (!kinematic) return "static";
  if (static_start_s > 0.0) return fmt::format("static for the first {:g} s, then kinematic", static_start_s);
  return "kinematic";
}

}  // namespace attcal::io
