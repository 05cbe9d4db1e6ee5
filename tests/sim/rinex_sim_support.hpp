// SPDX-License-Identifier: MIT
#pragma once
// The [rinex] simulations of the tests: a short trial in base.nav's window, its files read back
// with the project's RINEX reader, the truth of rinex/reception.csv, and the test's own
// light-time range (independent of the simulator's and of gnss::solve_light_time).

#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/gnss/rinex_obs_reader.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulate.hpp"
#include "sim_test_support.hpp"

namespace attcal::sim::testing {

inline std::string nav_path() {
  return std::string(ATTCAL_SHARED_DIR) + "/data/gnss-real/mosaic-x5-1m-static/base.nav";
}

struct RinexErrors {
  double code_sigma_m = 0.0, phase_sigma_m = 0.0, code_multipath_m = 0.0, phase_multipath_m = 0.0;
  int slips = 0;
  double lli_fraction = 0.5;
  double multipath_correlation_time_s = 60.0;
};

/// A [rinex] scenario of `duration_s` seconds from 08:20:00 GPST (the paper's antennas, default
/// route and motion) with the given errors; the receiver clocks as the defaults.
inline Scenario rinex_scenario(double duration_s, const RinexErrors& e, std::uint64_t seed = 3) {
  const std::string text = fmt::format(R"(
[trial]
seed = {}
start_utc = "2024-06-24T08:19:42Z"
duration_s = {}
place = {{ lat_deg = 34.85, lon_deg = 136.75, height_m = 0.0 }}
[rinex]
navigation = "{}"
code_sigma_m = {}
phase_sigma_m = {}
code_multipath_m = {}
phase_multipath_m = {}
slips_per_antenna = {}
slip_lli_fraction = {}
multipath_correlation_time_s = {}
)",
                                       seed, duration_s, nav_path(), e.code_sigma_m, e.phase_sigma_m,
                                       e.code_multipath_m, e.phase_multipath_m, e.slips, e.lli_fraction,
                                       e.multipath_correlation_time_s);
  return parse_scenario(text, "test.toml");
}

/// One antenna's observations of one epoch by satellite and code ("C1C").
struct ReadEpoch {
  Time tag;
  std::map<gnss::SatelliteId, std::map<std::string, gnss::ObsValue>> obs;
};

inline std::vector<ReadEpoch> read_obs(const std::string& path, gnss::ObsReadStats* stats = nullptr) {
  gnss::RinexObsReader r = gnss::RinexObsReader::open(path);
  std::vector<ReadEpoch> out;
  gnss::ObsEpoch e;
  while (r.next(e)) {
    ReadEpoch re{e.time, {}};
    for (const auto& so : e.satellites) {
      const auto& codes = r.header().codes_of(so.sat.system);
      for (std::size_t i = 0; i < codes.size(); ++i) {
        if (const gnss::ObsValue* v = e.value(so, static_cast<int>(i))) re.obs[so.sat][codes[i].text] = *v;
      }
    }
    out.push_back(std::move(re));
  }
  if (stats != nullptr) *stats = r.stats();
  return out;
}

/// rinex/reception.csv: per (tag, antenna name) the receiver clock (s) and the antenna's ECEF
/// position (m) at the true reception instant.
struct Reception {
  double clock_s = 0.0;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
};
inline std::map<std::pair<std::string, std::string>, Reception> read_reception(const std::string& dir) {
  std::map<std::pair<std::string, std::string>, Reception> out;
  const std::vector<std::string> lines = read_lines(dir + "/rinex/reception.csv");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i], ',');
    out[{f[0], f[1]}] = {std::stod(f[2]), {std::stod(f[3]), std::stod(f[4]), std::stod(f[5])}};
  }
  return out;
}

/// The test's own light-time range (m) and line of sight: flight time tau iterated from 0.07 s
/// to convergence, the satellite at t_rx - tau turned by the Earth's rotation during the flight,
/// R3(w tau) = [cos, sin; -sin, cos] on x, y.
struct Geometry {
  double range_m = 0.0;
  Eigen::Vector3d unit = Eigen::Vector3d::Zero();
};
inline Geometry light_time(const gnss::Ephemeris& eph, const Time& reception, const Eigen::Vector3d& x) {
  constexpr double kOmega = 7.2921151467e-5;  // GPS and Galileo (IS-GPS-200, Galileo OS SIS ICD)
  double tau = 0.07;
  Eigen::Vector3d p;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s = eph.state(reception.plus_seconds(-tau)).position_m;
    const double a = kOmega * tau;
    p = Eigen::Vector3d(std::cos(a) * s.x() + std::sin(a) * s.y(), -std::sin(a) * s.x() + std::cos(a) * s.y(), s.z());
    tau = (p - x).norm() / gnss::constants::kSpeedOfLight;
  }
  return {(p - x).norm(), (p - x).normalized()};
}

}  // namespace attcal::sim::testing
