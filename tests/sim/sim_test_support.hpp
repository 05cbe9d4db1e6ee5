// SPDX-License-Identifier: MIT
#pragma once
// Test-local reading of the simulator's output files: the tests read back what simulate() wrote
// with their own minimal parsing, independent of the project's readers.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "attcal/sim/scenario.hpp"

namespace attcal::sim::testing {

/// A fresh, empty folder under the system's temporary folder, named after the running test.
inline std::string fresh_dir(const std::string& tag = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "attcal_sim_test" /
                                    (std::string(info->test_suite_name()) + "." + info->name() + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> read_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(s);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

/// One data line of an RTKLIB llh .pos file.
struct PosLine {
  std::string date, time;  // "yyyy/mm/dd", "hh:mm:ss.sss"
  double lat_deg = 0, lon_deg = 0, height_m = 0;
  int q = 0, ns = 0;
  double sdn = 0, sde = 0, sdu = 0, sdne = 0, sdeu = 0, sdun = 0, age = 0, ratio = 0;
};

inline std::vector<PosLine> read_pos(const std::string& path) {
  std::vector<PosLine> out;
  for (const std::string& line : read_lines(path)) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream in(line);
    PosLine p;
    in >> p.date >> p.time >> p.lat_deg >> p.lon_deg >> p.height_m >> p.q >> p.ns >> p.sdn >> p.sde >> p.sdu >> p.sdne >>
        p.sdeu >> p.sdun >> p.age >> p.ratio;
    EXPECT_TRUE(in) << "unreadable .pos line: " << line;
    out.push_back(p);
  }
  return out;
}

/// truth.csv as rows of fields, header dropped.
inline std::vector<std::vector<std::string>> read_csv_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  const auto lines = read_lines(path);
  for (std::size_t i = 1; i < lines.size(); ++i) rows.push_back(split(lines[i], ','));
  return rows;
}

/// A short, quick scenario: the defaults over `duration_s` seconds (without the dropouts below
/// 12 s, where they would not fit).
inline Scenario short_scenario(double duration_s = 60.0) {
  Scenario s;
  s.trial.duration_s = duration_s;
  if (duration_s < 12.0) s.sensor.dropout_count = 0;
  return s;
}

/// A scenario with every GNSS error and every sensor error off.
inline Scenario noiseless(double duration_s = 60.0) {
  Scenario s = short_scenario(duration_s);
  GnssErrorConfig& g = s.gnss_errors;
  g.sigma_enu_m.setZero();
  g.multipath_sigma_enu_m.setZero();
  g.common_mode_sigma_enu_m.setZero();
  g.float_sigma_enu_m.setZero();
  g.float_fraction = 0.0;
  g.missing_fraction = 0.0;
  SensorConfig& c = s.sensor;
  c.bias_deg = {};
  c.noise_deg = {};
  c.dropout_count = 0;
  c.corrupted_fraction = 0.0;
  return s;
}

}  // namespace attcal::sim::testing
