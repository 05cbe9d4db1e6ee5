// SPDX-License-Identifier: MIT
// RTKLIB as a peer. rnx2rtkp (RTKLIB 2.4.3 b34, run by the fixture gnss.rtklib_* on the real
// files with trace level 4) prints every satellite position (mm) and clock (0.001 ns) it
// computes at the emission of each pseudorange: the satellite and the emission instant (us) of
// each line are evaluated here with attcal's orbits and compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/gnss/rinex_obs_reader.hpp"
#include "attcal/gnss/spp.hpp"
#include "attcal/gnss/time_systems.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::shared_path;

std::string rtklib_out(const std::string& name) { return std::string(ATTCAL_RTKLIB_OUT) + "/" + name; }

// RTKLIB's satellite numbers (rtklib.h of 2.4.3 b34, as Debian builds it: 32 GPS, 27 GLONASS
// slots, 36 Galileo, 10 QZSS (PRN 193-202), then BeiDou).
bool from_rtklib_number(int n, SatelliteId& out) {
  if (n >= 1 && n <= 32) out = {System::gps, n};
  else if (n <= 59) out = {System::glonass, n - 32};
  else if (n <= 95) out = {System::galileo, n - 59};
  else if (n <= 105) out = {System::qzss, n - 95};
  else if (n <= 168) out = {System::beidou, n - 105};
  else return false;
  return true;
}

struct TraceLine {
  SatelliteId sat;
  Time emission;  // GPST, microseconds as printed
  Eigen::Vector3d position_m;
  double clock_s;
  bool healthy;  // by RTKLIB's svh (it computes unhealthy satellites, then excludes them)
};

// "4 2024/06/24 08:19:59.932005 sat= 5 rs=-17114414.715 7770345.463 18617209.023 dts= -177424.962 ..."
std::vector<TraceLine> read_trace(const std::string& path) {
  std::ifstream in(path);
  std::vector<TraceLine> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("4 ", 0) != 0 || line.find(" rs=") == std::string::npos) continue;
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, sat = 0;
    double s = 0, x = 0, yy = 0, z = 0, dts_ns = 0;
    if (std::sscanf(line.c_str(), "4 %d/%d/%d %d:%d:%lf sat=%d rs=%lf %lf %lf dts=%lf", &y, &mo, &d, &h, &mi, &s, &sat,
                    &x, &yy, &z, &dts_ns) != 11) {
      continue;
    }
    TraceLine t;
    if (!from_rtklib_number(sat, t.sat)) continue;
    if (x == 0.0 && yy == 0.0 && z == 0.0) continue;  // RTKLIB had no ephemeris (unhealthy, none)
    t.emission = Time::from_calendar({y, mo, d, h, mi, 0.0}, TimeScale::gpst).plus_seconds(s);
    t.position_m = {x, yy, z};
    t.clock_s = dts_ns * 1e-9;
    unsigned svh = 0xFF;
    const std::size_t at = line.find("svh=");
    if (at != std::string::npos) std::sscanf(line.c_str() + at, "svh=%x", &svh);
    // RTKLIB's exclusion rule (satexclude): QZSS's bit 0 (L6) masked.
    t.healthy = (t.sat.system == System::qzss ? (svh & ~1u) : svh) == 0;
    out.push_back(t);
  }
  return out;
}

TEST(RtklibPeer, SatellitePositionsAndClocksAtEmission) {
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  const EphemerisStore store(nav);
  const std::vector<TraceLine> trace = read_trace(rtklib_out("base_single.pos.trace"));
  // The trace holds one line per satellite record of base.obs (17051).
  ASSERT_GT(trace.size(), 15000u);
  struct Worst {
    double dx = 0, dt = 0;
    std::size_t n = 0, same_choice = 0, unhealthy = 0;
  };
  std::map<System, Worst> worst;
  for (const TraceLine& t : trace) {
    // RTKLIB picks the ephemeris with the toe nearest the epoch's time tag, as attcal does, but
    // its Galileo choice among the I/NAV and F/NAV messages and the batches around an epoch
    // follows its own bookkeeping: the orbit computation is compared on the ephemeris it used,
    // the one of the satellite's records whose state is nearest RTKLIB's.
    const SatelliteState* best = nullptr;
    SatelliteState chosen;
    double best_score = 1e300;
    const KeplerEphemeris* best_kepler = nullptr;
    const GlonassEphemeris* best_glonass = nullptr;
    auto consider = [&](const SatelliteState& s, const KeplerEphemeris* k, const GlonassEphemeris* g) {
      const double score = (s.position_m - t.position_m).norm() / 0.01 + std::fabs(s.clock_s - t.clock_s) / 0.1e-9;
      if (score < best_score) {
        best_score = score;
        chosen = s;
        best = &chosen;
        best_kepler = k;
        best_glonass = g;
      }
    };
    if (t.sat.system == System::glonass) {
      for (const GlonassEphemeris& g : nav.glonass) {
        if (g.sat == t.sat) consider(glonass_state(g, t.emission), nullptr, &g);
      }
    } else {
      for (const KeplerEphemeris& k : nav.kepler) {
        if (k.sat == t.sat) consider(kepler_state(k, t.emission), &k, nullptr);
      }
    }
    ASSERT_NE(best, nullptr) << to_string(t.sat);
    Worst& w = worst[t.sat.system];
    w.dx = std::max(w.dx, (best->position_m - t.position_m).norm());
    w.dt = std::max(w.dt, std::fabs(best->clock_s - t.clock_s));
    ++w.n;
    if (!t.healthy) {
      ++w.unhealthy;
      continue;
    }
    const char band = t.sat.system == System::beidou ? '2' : '1';
    const Ephemeris mine = store.select(t.sat, band, t.emission.plus_seconds(0.075));
    if ((mine.kepler != nullptr && mine.kepler == best_kepler) || (mine.glonass != nullptr && mine.glonass == best_glonass)) {
      ++w.same_choice;
    }
  }
  for (const auto& [s, w] : worst) {
    std::printf("%-8s %5zu states: max |dx| %.4f m, max |dt| %.4f ns; same ephemeris chosen %zu of %zu healthy\n",
                std::string(system_name(s)).c_str(), w.n, w.dx, w.dt * 1e9, w.same_choice, w.n - w.unhealthy);
    // RTKLIB prints the emission instant to 1 us (up to 2 mm of satellite motion) and the
    // position to 1 mm. GLONASS: RTKLIB stays in PZ-90.11 (attcal adds the EPSG 7960
    // transformation, < 1 cm at orbit height) and uses J2 = 1.0826257e-3.
    const double tol_m = s == System::glonass ? 1.0 : 0.01;
    EXPECT_LT(w.dx, tol_m) << system_name(s);
    EXPECT_LT(w.dt, 0.1e-9) << system_name(s);
    EXPECT_GT(w.n, 500u) << system_name(s);
    // Outside Galileo the choice is the same rule: nearest toe among healthy ephemerides; for
    // Galileo all but a few epochs next to a new batch.
    if (s != System::galileo) {
      EXPECT_EQ(w.same_choice, w.n - w.unhealthy) << system_name(s);
    } else {
      EXPECT_GT(static_cast<double>(w.same_choice), 0.99 * static_cast<double>(w.n - w.unhealthy));
    }
  }
  EXPECT_EQ(worst.size(), 5u);  // GPS, GLONASS, Galileo, QZSS, BeiDou
}

// RTKLIB's single-point solutions of the GEONET files ("week tow lat lon h Q ns ...", GPST):
// the epochs each program solves (RTKLIB drops those with GDOP > 30, attcal's max_gdop too),
// and how far apart the positions are.
TEST(RtklibPeer, GeonetSinglePointEpochs) {
  for (const char* station : {"0759", "3040"}) {
    std::ifstream in(rtklib_out(std::string("geonet_") + station + "_single.pos"));
    std::map<long, Eigen::Vector3d> rtklib;  // by the solution time in ms of week
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '%') continue;
      int week = 0;
      double tow = 0, lat = 0, lon = 0, h = 0;
      if (std::sscanf(line.c_str(), "%d %lf %lf %lf %lf", &week, &tow, &lat, &lon, &h) != 5) continue;
      rtklib[std::lround(tow * 1000.0)] = geodesy::ecef_from_geodetic({deg_to_rad(lat), deg_to_rad(lon), h});
    }
    ASSERT_FALSE(rtklib.empty()) << station;
    const std::string dir = shared_path("data/gnss-real/geonet-0759-3040-3km/");
    const NavData nav = read_rinex_nav(dir + station + "0920.05n");
    const EphemerisStore store(nav);
    const SinglePointPositioning spp(store);
    RinexObsReader reader = RinexObsReader::open(dir + station + "0920.05o");
    ObsEpoch e;
    std::size_t ours = 0, both = 0;
    std::vector<double> diff;
    while (reader.next(e)) {
      if (!e.has_observations()) continue;
      const SppSolution s = spp.solve(reader.header(), e, reader.header().approx_position_ecef_m);
      if (!s.valid) continue;
      ++ours;
      const long ms = std::lround(gps_week_seconds(s.time).seconds * 1000.0);
      const auto it = rtklib.find(ms);
      if (it == rtklib.end()) continue;
      ++both;
      diff.push_back((it->second - s.position_ecef_m).norm());
    }
    std::sort(diff.begin(), diff.end());
    std::printf("%s: RTKLIB %zu epochs, attcal %zu, both %zu; 3D difference median %.2f m, max %.2f m\n", station,
                rtklib.size(), ours, both, diff[diff.size() / 2], diff.back());
    EXPECT_EQ(ours, rtklib.size()) << station;
    EXPECT_EQ(both, rtklib.size()) << station;
  }
}

}  // namespace
}  // namespace attcal::gnss
