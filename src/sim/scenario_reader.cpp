// SPDX-License-Identifier: MIT
// parse_scenario: the scenario TOML mapped onto Scenario, with every unknown key and wrong type
// reported as "file:line: ...".
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <toml++/toml.h>

#include "attcal/core/error.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/sim/scenario.hpp"

namespace attcal::sim {
namespace {

std::string_view type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date or time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::size_t line_of(const toml::node& n) { return n.source().begin.line; }

/// One TOML table being mapped onto a struct: typed getters that mark keys as read, and a final
/// check that no other key is present.
class Section {
 public:
  Section(const toml::table& table, std::string name, const std::string& file)
      : table_(table), name_(std::move(name)), file_(file) {}

  /// The node under key, or null; the key counts as known.
  const toml::node* get(std::string_view key) {
    known_.insert(std::string(key));
    return table_.get(key);
  }

  [[noreturn]] void fail(const toml::node& n, const std::string& message) const {
    throw InputError(file_, line_of(n), message);
  }
  [[noreturn]] void wrong_type(std::string_view key, const toml::node& n, std::string_view wanted) const {
    fail(n, fmt::format("{}.{} must be {}, not {}", name_, key, wanted, type_name(n)));
  }
  /// Fails unless key is present.
  const toml::node& require(std::string_view key) {
    const toml::node* n = get(key);
    if (n == nullptr) throw InputError(file_, line_of(table_), fmt::format("{} needs {}", name_, key));
    return *n;
  }

  void number(std::string_view key, double& out) {
    if (const toml::node* n = get(key)) out = as_number(key, *n);
  }
  double as_number(std::string_view key, const toml::node& n) const {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (n.is_floating_point()) return n.as_floating_point()->get();
    wrong_type(key, n, "a number");
  }
  void integer(std::string_view key, std::int64_t& out) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    if (!n->is_integer()) wrong_type(key, *n, "an integer");
    out = n->as_integer()->get();
  }
  void integer(std::string_view key, int& out) {
    std::int64_t v = out;
    integer(key, v);
    if (v < -1'000'000 || v > 1'000'000) fail(*get(key), fmt::format("{}.{} = {} is too large", name_, key, v));
    out = static_cast<int>(v);
  }
  void boolean(std::string_view key, bool& out) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    if (!n->is_boolean()) wrong_type(key, *n, "true or false");
    out = n->as_boolean()->get();
  }
  std::optional<std::string> string(std::string_view key) {
    const toml::node* n = get(key);
    if (n == nullptr) return std::nullopt;
    if (!n->is_string()) wrong_type(key, *n, "a string");
    return n->as_string()->get();
  }
  /// A string among `choices`, mapped to its value.
  template <typename E>
  void choice(std::string_view key, E& out, std::initializer_list<std::pair<std::string_view, E>> choices) {
    const auto s = string(key);
    if (!s) return;
    std::string list;
    for (const auto& [text, value] : choices) {
      if (*s == text) {
        out = value;
        return;
      }
      list += list.empty() ? std::string(text) : fmt::format(" | {}", text);
    }
    fail(*get(key), fmt::format("{}.{} = \"{}\" is not one of {}", name_, key, *s, list));
  }
  void vec3(std::string_view key, Eigen::Vector3d& out) {
    const toml::node* n = get(key);
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    if (a == nullptr || a->size() != 3) wrong_type(key, *n, "an array of three numbers");
    for (std::size_t i = 0; i < 3; ++i) out[static_cast<Eigen::Index>(i)] = as_number(key, *a->get(i));
  }
  /// A sub-table (inline or not); null when absent.
  const toml::table* table(std::string_view key) {
    const toml::node* n = get(key);
    if (n == nullptr) return nullptr;
    if (!n->is_table()) wrong_type(key, *n, "a table");
    return n->as_table();
  }
  /// An array of tables (inline or [[...]]); null when absent.
  const toml::array* table_array(std::string_view key) {
    const toml::node* n = get(key);
    if (n == nullptr) return nullptr;
    const toml::array* a = n->as_array();
    if (a == nullptr) wrong_type(key, *n, "an array of tables");
    for (const toml::node& e : *a) {
      if (!e.is_table()) fail(e, fmt::format("{}.{}: every element must be a table, not {}", name_, key, type_name(e)));
    }
    return a;
  }
  /// Throws on the first key that no getter asked for.
  void finish() const {
    for (const auto& [k, v] : table_) {
      if (known_.count(std::string(k.str())) == 0) {
        const std::size_t line = k.source().begin.line != 0 ? k.source().begin.line : line_of(v);
        throw InputError(file_, line, fmt::format("unknown key '{}' in {}", k.str(), name_));
      }
    }
  }

  const std::string& name() const { return name_; }
  const std::string& file() const { return file_; }

 private:
  const toml::table& table_;
  std::string name_;
  const std::string& file_;
  std::set<std::string> known_;
};

/// A sub-table as a Section of its own, named parent.key.
Section sub(Section& parent, const toml::table& t, std::string_view key) {
  return Section(t, fmt::format("{}.{}", parent.name(), key), parent.file());
}

void read_triple(Section& s, std::string_view key, AngleTriple& out) {
  const toml::table* t = s.table(key);
  if (t == nullptr) return;
  Section a = sub(s, *t, key);
  out.heading = a.as_number("heading", a.require("heading"));
  out.pitch = a.as_number("pitch", a.require("pitch"));
  out.roll = a.as_number("roll", a.require("roll"));
  a.finish();
}

Time read_start(Section& s, const toml::node& n) {
  if (n.is_string()) {
    Time t;
    if (!parse_iso(n.as_string()->get(), TimeScale::utc, t)) {
      s.fail(n, fmt::format("{}.start_utc: \"{}\" is not YYYY-MM-DDThh:mm:ss[.sss][Z]", s.name(), n.as_string()->get()));
    }
    return t;
  }
  if (const auto* dt = n.as_date_time()) {
    const toml::date_time& v = dt->get();
    const CalendarTime c{v.date.year, v.date.month, v.date.day, v.time.hour, v.time.minute, 0.0};
    const std::int64_t offset_ns = v.offset ? std::int64_t{v.offset->minutes} * 60 * Time::kNsPerSecond : 0;
    const std::int64_t ns = Time::from_calendar(c, TimeScale::utc).ns() +
                            std::int64_t{v.time.second} * Time::kNsPerSecond + std::int64_t{v.time.nanosecond} -
                            offset_ns;
    return Time(ns, TimeScale::utc);
  }
  s.wrong_type("start_utc", n, "a UTC date and time");
}

void read_trial(Section& root, TrialConfig& t) {
  const toml::table* tt = root.table("trial");
  if (tt == nullptr) return;
  Section s(*tt, "trial", root.file());
  std::int64_t seed = static_cast<std::int64_t>(t.seed);
  s.integer("seed", seed);
  if (seed < 0) s.fail(*s.get("seed"), "trial.seed must be >= 0");
  t.seed = static_cast<std::uint64_t>(seed);
  if (const toml::node* n = s.get("start_utc")) t.start_utc = read_start(s, *n);
  s.number("duration_s", t.duration_s);
  s.number("gnss_rate_hz", t.gnss_rate_hz);
  if (const toml::table* p = s.table("place")) {
    Section place = sub(s, *p, "place");
    t.lat_deg = place.as_number("lat_deg", place.require("lat_deg"));
    t.lon_deg = place.as_number("lon_deg", place.require("lon_deg"));
    place.number("height_m", t.height_m);
    place.finish();
  }
  s.finish();
}

void read_route(Section& root, RouteConfig& r) {
  const toml::table* tt = root.table("route");
  if (tt == nullptr) return;
  Section s(*tt, "route", root.file());
  s.number("turn_rate_deg_s", r.turn_rate_deg_s);
  if (const toml::array* legs = s.table_array("legs")) {
    r.legs.clear();
    for (std::size_t i = 0; i < legs->size(); ++i) {
      Section l(*legs->get(i)->as_table(), fmt::format("route.legs[{}]", i + 1), root.file());
      RouteLeg leg;
      leg.heading_deg = l.as_number("heading_deg", l.require("heading_deg"));
      leg.speed_kn = l.as_number("speed_kn", l.require("speed_kn"));
      l.number("duration_s", leg.duration_s);
      l.number("length_m", leg.length_m);
      l.finish();
      r.legs.push_back(leg);
    }
  }
  s.finish();
}

void read_components(Section& s, std::string_view key, std::vector<MotionComponent>& out) {
  const toml::array* a = s.table_array(key);
  if (a == nullptr) return;
  out.clear();
  for (std::size_t i = 0; i < a->size(); ++i) {
    Section c(*a->get(i)->as_table(), fmt::format("motion.{}[{}]", key, i + 1), s.file());
    MotionComponent m;
    m.amplitude_deg = c.as_number("amplitude_deg", c.require("amplitude_deg"));
    m.period_s = c.as_number("period_s", c.require("period_s"));
    c.number("phase_deg", m.phase_deg);
    c.finish();
    out.push_back(m);
  }
}

void read_motion(Section& root, MotionConfig& m) {
  const toml::table* tt = root.table("motion");
  if (tt == nullptr) return;
  Section s(*tt, "motion", root.file());
  s.number("roll_offset_deg", m.roll_offset_deg);
  s.number("pitch_offset_deg", m.pitch_offset_deg);
  read_components(s, "roll", m.roll);
  read_components(s, "pitch", m.pitch);
  read_components(s, "yaw", m.yaw);
  s.finish();
}

void read_antennas(Section& root, AntennaConfig& a) {
  const toml::table* tt = root.table("antennas");
  if (tt == nullptr) return;
  Section s(*tt, "antennas", root.file());
  s.number("sigma_m", a.sigma_m);
  s.boolean("survey_error", a.survey_error);
  if (const toml::array* list = s.table_array("antenna")) {
    a.antennas.clear();
    for (std::size_t i = 0; i < list->size(); ++i) {
      Section e(*list->get(i)->as_table(), fmt::format("antennas.antenna[{}]", i + 1), root.file());
      AntennaSpec spec{"", Eigen::Vector3d::Zero()};
      const toml::node& name = e.require("name");
      if (!name.is_string()) e.wrong_type("name", name, "a string");
      spec.name = name.as_string()->get();
      e.require("xyz_m");
      e.vec3("xyz_m", spec.xyz_m);
      e.finish();
      a.antennas.push_back(spec);
    }
  }
  s.finish();
}

void read_gnss_errors(Section& root, GnssErrorConfig& g) {
  const toml::table* tt = root.table("gnss_errors");
  if (tt == nullptr) return;
  Section s(*tt, "gnss_errors", root.file());
  s.vec3("sigma_enu_m", g.sigma_enu_m);
  if (const toml::table* c = s.table("correlation")) {
    Section r = sub(s, *c, "correlation");
    g.correlation_ne = r.as_number("ne", r.require("ne"));
    g.correlation_eu = r.as_number("eu", r.require("eu"));
    g.correlation_un = r.as_number("un", r.require("un"));
    r.finish();
  }
  s.vec3("multipath_sigma_enu_m", g.multipath_sigma_enu_m);
  s.number("multipath_correlation_time_s", g.multipath_correlation_time_s);
  s.vec3("common_mode_sigma_enu_m", g.common_mode_sigma_enu_m);
  s.number("common_mode_correlation_time_s", g.common_mode_correlation_time_s);
  s.number("float_fraction", g.float_fraction);
  s.vec3("float_sigma_enu_m", g.float_sigma_enu_m);
  s.number("missing_fraction", g.missing_fraction);
  s.finish();
}

void read_sensor(Section& root, SensorConfig& c) {
  const toml::table* tt = root.table("sensor");
  if (tt == nullptr) return;
  Section s(*tt, "sensor", root.file());
  s.choice("format", c.format,
           {{"pashr", SensorFormat::pashr}, {"psxn", SensorFormat::psxn}, {"tss1", SensorFormat::tss1},
            {"csv", SensorFormat::csv}});
  s.number("rate_hz", c.rate_hz);
  s.number("first_stamp_offset_s", c.first_stamp_offset_s);
  s.choice("time_scale", c.time_scale, {{"utc", TimeScale::utc}, {"gpst", TimeScale::gpst}});
  s.integer("decimals", c.decimals);
  s.choice("roll_definition", c.roll_definition, {{"euler", RollDefinition::euler}, {"tss", RollDefinition::tss}});
  read_triple(s, "bias_deg", c.bias_deg);
  read_triple(s, "noise_deg", c.noise_deg);
  s.number("latency_s", c.latency_s);
  read_triple(s, "misalignment_deg", c.misalignment_deg);
  s.number("scale_error", c.scale_error);
  s.integer("dropout_count", c.dropout_count);
  s.number("dropout_length_s", c.dropout_length_s);
  s.number("corrupted_fraction", c.corrupted_fraction);
  read_triple(s, "nominal_arcsec", c.nominal_arcsec);
  s.number("declared_latency_s", c.declared_latency_s);
  s.finish();
}

/// [rinex]; the navigation path is taken relative to the scenario file's folder.
void read_rinex(Section& root, RinexConfig& r) {
  const toml::table* tt = root.table("rinex");
  if (tt == nullptr) return;
  Section s(*tt, "rinex", root.file());
  r.enabled = true;
  const toml::node& nav = s.require("navigation");
  if (!nav.is_string()) s.wrong_type("navigation", nav, "a string");
  const std::filesystem::path p(nav.as_string()->get());
  r.navigation = p.is_absolute() || p.empty() ? p.string() : (std::filesystem::path(root.file()).parent_path() / p).string();
  if (const toml::node* n = s.get("signals")) {
    const toml::array* a = n->as_array();
    if (a == nullptr) s.wrong_type("signals", *n, "an array of strings");
    r.signals.clear();
    for (const toml::node& e : *a) {
      if (!e.is_string()) s.wrong_type("signals", e, "an array of strings");
      r.signals.push_back(e.as_string()->get());
    }
  }
  s.number("elevation_mask_deg", r.elevation_mask_deg);
  s.number("code_sigma_m", r.code_sigma_m);
  s.number("phase_sigma_m", r.phase_sigma_m);
  s.number("code_multipath_m", r.code_multipath_m);
  s.number("phase_multipath_m", r.phase_multipath_m);
  s.number("multipath_correlation_time_s", r.multipath_correlation_time_s);
  s.number("clock_bias_max_s", r.clock_bias_max_s);
  s.number("clock_drift_max", r.clock_drift_max);
  s.integer("slips_per_antenna", r.slips_per_antenna);
  s.number("slip_lli_fraction", r.slip_lli_fraction);
  s.finish();
}

/// The line of the key a validation message starts with ("route.legs[2].speed_kn = ..."; its
/// indices 1-based as the messages write them), or 0 when the file does not hold that key (the
/// value is a default).
std::size_t line_of_message_key(const toml::table& root, std::string_view message) {
  const std::string_view key = message.substr(0, message.find_first_of(" :"));
  std::string path;
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (key[i] != '[') {
      path += key[i];
      continue;
    }
    const std::size_t close = key.find(']', i);
    if (close == std::string_view::npos) return 0;
    const int index = std::atoi(std::string(key.substr(i + 1, close - i - 1)).c_str());
    path += fmt::format("[{}]", index - 1);
    i = close;
  }
  const toml::node_view<const toml::node> node = root.at_path(path);
  return node ? line_of(*node.node()) : 0;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& path) {
  toml::table root_table;
  try {
    root_table = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, e.source().begin.line, std::string(e.description()));
  }
  Scenario sc;
  Section root(root_table, "the scenario", path);
  read_trial(root, sc.trial);
  read_route(root, sc.route);
  read_motion(root, sc.motion);
  read_antennas(root, sc.antennas);
  read_gnss_errors(root, sc.gnss_errors);
  read_sensor(root, sc.sensor);
  read_rinex(root, sc.rinex);
  root.finish();
  std::string why;
  if (!sc.IsValid(&why)) throw InputError(path, line_of_message_key(root_table, why), why);
  return sc;
}

Scenario read_scenario(const std::string& path) { return parse_scenario(io::read_text_file(path), path); }

}  // namespace attcal::sim
