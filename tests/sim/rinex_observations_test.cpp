// SPDX-License-Identifier: MIT
// The simulator's RINEX observation files ([rinex]): read back whole with the project's reader;
// without noise their double differences are those of the test's own light-time ranges from
// the truth positions; the noise written has the configured scatter.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/atmosphere.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/gnss/signals.hpp"
#include "attcal/sim/timeline.hpp"
#include "attcal/sim/trajectory.hpp"
#include "rinex_sim_support.hpp"

namespace attcal::sim {
namespace {

using namespace testing;
constexpr double kC = gnss::constants::kSpeedOfLight;

std::vector<std::string> signals_of(gnss::System s) {
  return s == gnss::System::gps ? std::vector<std::string>{"1C", "2W"} : std::vector<std::string>{"1C", "7Q"};
}

TEST(RinexSimulation, FilesReadBackWithEveryEpochAndSignal) {
  const std::string dir = fresh_dir();
  const Scenario sc = rinex_scenario(30.0, {0.3, 0.002, 0.5, 0.003, 2});
  const SimulationSummary s = simulate(sc, dir);
  const Timeline tl(sc);
  ASSERT_TRUE(s.rinex.written);
  std::size_t reception_rows = 0;
  for (std::size_t i = 0; i < s.antennas.size(); ++i) {
    SCOPED_TRACE(s.antennas[i].name);
    EXPECT_EQ(s.antennas[i].file, "rinex/" + s.antennas[i].name + ".obs");
    gnss::ObsReadStats stats;
    const std::vector<ReadEpoch> epochs = read_obs(dir + "/" + s.antennas[i].file, &stats);
    EXPECT_EQ(stats.report.rejected.total(), 0U);
    const gnss::RinexObsReader reader = gnss::RinexObsReader::open(dir + "/" + s.antennas[i].file);
    EXPECT_EQ(reader.header().marker_name, s.antennas[i].name);
    ASSERT_TRUE(reader.header().first_obs.has_value());
    EXPECT_EQ(*reader.header().first_obs, tl.gnss_time(s.antennas[i].missing));
    EXPECT_DOUBLE_EQ(reader.header().interval_s, 1.0);
    EXPECT_EQ(epochs.size(), s.antennas[i].written);
    EXPECT_EQ(s.antennas[i].written + s.antennas[i].missing, tl.gnss_epoch_count());
    // A receiver whose clock is ahead has its first tag received before the start: not written.
    EXPECT_EQ(s.antennas[i].missing, s.rinex.clock_bias_s[i] > 0.0 ? 1U : 0U);
    std::size_t values = 0;
    for (std::size_t k = 0; k < epochs.size(); ++k) {
      EXPECT_EQ(epochs[k].tag, tl.gnss_time(k + s.antennas[i].missing));
      EXPECT_GE(epochs[k].obs.size(), 10U);
      for (const auto& [sat, codes] : epochs[k].obs) {
        ASSERT_TRUE(sat.system == gnss::System::gps || sat.system == gnss::System::galileo);
        for (const std::string& sig : signals_of(sat.system)) {
          for (const char type : {'C', 'L', 'D'}) {
            const auto it = codes.find(std::string{type} + sig);
            ASSERT_NE(it, codes.end()) << gnss::to_string(sat) << " " << type << sig;
            EXPECT_TRUE(it->second.present());
          }
          ++values;
        }
      }
    }
    EXPECT_EQ(values, s.rinex.observations[i]);
    reception_rows += epochs.size();
  }
  EXPECT_EQ(read_reception(dir).size(), reception_rows);
  // survey.toml points at the files and the navigation file.
  const std::string survey = read_text(dir + "/survey.toml");
  EXPECT_NE(survey.find("format = \"rinex\""), std::string::npos);
  EXPECT_NE(survey.find("observations = \"rinex/A4.obs\""), std::string::npos);
  EXPECT_NE(survey.find("base.nav\"]"), std::string::npos);
  EXPECT_EQ(survey.find("positions ="), std::string::npos);
}

// reception.csv's antennas move as truth.csv's vessel: truth.csv's antenna 1 and attitude at
// the tag give x_i(t) (trajectory.hpp's x_i = x_1 + E^T R^T b_i); the reception position is
// x_i(t - dt_r), so x_recept + v dt_r = x_i(t) up to the velocity's error. v is the central
// difference of reception.csv over +-1 s, wrong by |d3x/dt3| h^2 / 6: the lever arm (<= 20.6 m)
// times the sea state's angular jerk (sum of A w^3 over the default roll, pitch and yaw
// sinusoids, 0.11 rad/s^3) is 2.3 m/s^3, 0.38 m/s, times |dt_r| <= 1 ms: 0.4 mm. truth.csv's
// rounding (1e-10 deg of latitude and longitude, 1e-9 deg of attitude) adds 1e-5 m. Bound 0.5 mm.
TEST(RinexSimulation, ReceptionPositionsFollowTruthCsv) {
  const std::string dir = fresh_dir();
  const Scenario sc = rinex_scenario(40.0, {});
  const SimulationSummary s = simulate(sc, dir);
  const auto reception = read_reception(dir);
  Eigen::Matrix3Xd bf(3, static_cast<Eigen::Index>(s.antennas.size()));
  for (std::size_t i = 0; i < s.antennas.size(); ++i) bf.col(static_cast<Eigen::Index>(i)) = s.antennas[i].true_xyz_m;
  const std::vector<std::string> rows = read_lines(dir + "/truth.csv");
  std::size_t compared = 0;
  double worst = 0.0;
  for (std::size_t r = 2; r + 1 < rows.size(); ++r) {
    const std::vector<std::string> f = split(rows[r], ',');
    const attitude::MarineAttitude att{deg_to_rad(std::stod(f[1])), deg_to_rad(std::stod(f[2])),
                                       deg_to_rad(std::stod(f[3]))};
    const Eigen::Vector3d x1 =
        geodesy::ecef_from_geodetic({deg_to_rad(std::stod(f[6])), deg_to_rad(std::stod(f[7])), std::stod(f[8])});
    const Eigen::Matrix3Xd x = antenna_positions_ecef(x1, att, bf);
    Time t;
    ASSERT_TRUE(parse_iso(f[0], TimeScale::gpst, t));
    for (std::size_t i = 0; i < s.antennas.size(); ++i) {
      const auto now = reception.find({f[0], s.antennas[i].name});
      const auto before = reception.find({format_iso(t.plus_seconds(-1.0), 3), s.antennas[i].name});
      const auto after = reception.find({format_iso(t.plus_seconds(1.0), 3), s.antennas[i].name});
      if (now == reception.end() || before == reception.end() || after == reception.end()) continue;
      const Eigen::Vector3d v = (after->second.x - before->second.x) / 2.0;
      const double d = (now->second.x + v * now->second.clock_s - x.col(static_cast<Eigen::Index>(i))).norm();
      EXPECT_LE(d, 0.5e-3) << f[0] << " " << s.antennas[i].name;
      worst = std::max(worst, d);
      ++compared;
    }
  }
  EXPECT_GE(compared, 4U * 37U);
  std::printf("reception.csv against truth.csv: %zu positions, worst %.3f mm\n", compared, worst * 1e3);
}

// Without noise, multipath or slips, the DD of code and phase between antennas 1 and a and
// satellites s and r (one signal) equals the DD of the test's ranges at the true reception
// instants and positions (reception.csv) plus the DD of the troposphere (the documented
// Saastamoinen model at each antenna; up to 2 mm here from the antennas' height differences),
// the phase DD up to an integer number of wavelengths, constant through the trial. What remains:
//   - rounding of F14.3: code 0.5 mm per value, 2 mm for four; phase 0.0005 cycles per value,
//     0.002 cycles for four, 0.50 mm on E5b's 24.8 cm;
//   - the ionosphere's DD over 15 m (Klobuchar's pierce points 15 m apart): below 1e-5 m;
//   - the satellite clocks at emission instants up to 2 ms apart: |af1| < 1e-11, relativistic
//     rate < 1e-11 s/s: below 1e-5 m; the receiver clocks cancel exactly;
//   - reception.csv's 1e-5 m positions, the two light-time solutions (< 3e-5 m each).
// Tolerances: code 2.05 mm, phase 0.002 lambda + 0.05 mm.
TEST(RinexSimulation, DoubleDifferencesEqualTheGeometry) {
  const std::string dir = fresh_dir();
  const Scenario sc = rinex_scenario(120.0, {});
  const SimulationSummary s = simulate(sc, dir);
  const gnss::NavData nav = gnss::read_rinex_nav(nav_path());
  const gnss::EphemerisStore store(nav);
  const auto reception = read_reception(dir);
  std::vector<std::vector<ReadEpoch>> files;
  for (const auto& a : s.antennas) files.push_back(read_obs(dir + "/" + a.file));

  struct Key {
    std::size_t a;
    std::string signal;
    gnss::SatelliteId sat, ref;
    auto operator<=>(const Key&) const = default;
  };
  std::map<Key, long> integers;
  std::size_t compared = 0;
  double worst_code = 0.0, worst_phase = 0.0, largest_troposphere = 0.0;
  for (const ReadEpoch& e1 : files[0]) {
    const std::string tag = format_iso(e1.tag, 3);
    for (std::size_t a = 1; a < files.size(); ++a) {
      const auto ea = std::find_if(files[a].begin(), files[a].end(), [&](const ReadEpoch& e) { return e.tag == e1.tag; });
      if (ea == files[a].end()) continue;
      const Reception& r1 = reception.at({tag, s.antennas[0].name});
      const Reception& ra = reception.at({tag, s.antennas[a].name});
      // Model value per satellite and antenna: range + troposphere, and the satellite's elevation.
      auto model = [&](const Reception& r, gnss::SatelliteId sat, char band, double& trop) {
        const Time t = e1.tag.plus_seconds(-r.clock_s);
        const Geometry g = light_time(store.select(sat, band, t), t, r.x);
        const geodesy::Geodetic p = geodesy::geodetic_from_ecef(r.x);
        const double el = std::asin((geodesy::enu_from_ecef(p.lat_rad, p.lon_rad) * g.unit).z());
        trop = gnss::saastamoinen_delay_m(p.lat_rad, p.height_m, el);
        return g.range_m + trop;
      };
      for (const gnss::System sys : {gnss::System::gps, gnss::System::galileo}) {
        for (const std::string& sig : signals_of(sys)) {
          std::vector<gnss::SatelliteId> common;
          for (const auto& [sat, codes] : e1.obs) {
            if (sat.system == sys && ea->obs.count(sat) != 0) common.push_back(sat);
          }
          if (common.size() < 2) continue;
          const gnss::SatelliteId ref = common.front();
          const double lambda = kC / *gnss::carrier_frequency_hz(sys, sig[0]);
          double t1r = 0, tar = 0, t1s = 0, tas = 0;
          const double mr = model(ra, ref, sig[0], tar) - model(r1, ref, sig[0], t1r);
          for (std::size_t j = 1; j < common.size(); ++j) {
            const gnss::SatelliteId sat = common[j];
            const double computed = model(ra, sat, sig[0], tas) - model(r1, sat, sig[0], t1s) - mr;
            largest_troposphere = std::max(largest_troposphere, std::abs((tas - t1s) - (tar - t1r)));
            auto dd = [&](char type) {
              const std::string c = std::string{type} + sig;
              return (ea->obs.at(sat).at(c).value - e1.obs.at(sat).at(c).value) -
                     (ea->obs.at(ref).at(c).value - e1.obs.at(ref).at(c).value);
            };
            const double code = dd('C') - computed;
            EXPECT_LE(std::abs(code), 2.05e-3) << tag << " " << gnss::to_string(sat) << sig;
            const double cycles = dd('L') - computed / lambda;
            const long n = std::lround(cycles);
            const double phase = (cycles - static_cast<double>(n)) * lambda;
            EXPECT_LE(std::abs(phase), 0.002 * lambda + 0.05e-3) << tag << " " << gnss::to_string(sat) << sig;
            const auto [it, fresh] = integers.try_emplace(Key{a, std::string{system_letter(sys)} + sig, sat, ref}, n);
            if (!fresh) {
              EXPECT_EQ(it->second, n) << "the DD ambiguity changed without a slip";
            }
            worst_code = std::max(worst_code, std::abs(code));
            worst_phase = std::max(worst_phase, std::abs(phase));
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 3U * 120U * 4U * 5U);  // 3 pairs, 120 epochs, 4 signals, at least 6 satellites each
  std::printf("DD vs geometry: %zu DDs, worst code %.2f mm, worst phase %.3f mm, largest troposphere DD %.2f mm\n",
              compared, worst_code * 1e3, worst_phase * 1e3, largest_troposphere * 1e3);
}

// The white noise written: the same scenario and seed with and without it differ by the noise
// alone (every other draw has its own stream), which divided by sigma / sin(el) must be N(0, 1).
// With n values the sample sd's standard error is 1 / sqrt(2 n), the mean's 1 / sqrt(n):
// tolerance 5 of them. F14.3 rounding adds (0.29 mm)^2 per value, below 1e-5 of the code's
// variance and 0.3 % of the phase's (0.19 mm cycle rounding at >= 2 mm).
TEST(RinexSimulation, NoiseHasTheConfiguredScatter) {
  const std::string quiet_dir = fresh_dir("-quiet"), noisy_dir = fresh_dir("-noisy");
  const RinexErrors noise{0.3, 0.002, 0.0, 0.0, 0};
  const SimulationSummary s = simulate(rinex_scenario(60.0, {}), quiet_dir);
  simulate(rinex_scenario(60.0, noise), noisy_dir);
  const gnss::NavData nav = gnss::read_rinex_nav(nav_path());
  const gnss::EphemerisStore store(nav);
  const auto reception = read_reception(quiet_dir);
  std::map<char, std::vector<double>> z;  // 'C', 'L'
  for (const auto& a : s.antennas) {
    const std::vector<ReadEpoch> quiet = read_obs(quiet_dir + "/" + a.file), noisy = read_obs(noisy_dir + "/" + a.file);
    ASSERT_EQ(quiet.size(), noisy.size());
    for (std::size_t k = 0; k < quiet.size(); ++k) {
      const Reception& r = reception.at({format_iso(quiet[k].tag, 3), a.name});
      const Time t = quiet[k].tag.plus_seconds(-r.clock_s);
      const geodesy::Geodetic p = geodesy::geodetic_from_ecef(r.x);
      for (const auto& [sat, codes] : quiet[k].obs) {
        const Geometry g = light_time(store.select(sat, '1', t), t, r.x);
        const double sin_el = (geodesy::enu_from_ecef(p.lat_rad, p.lon_rad) * g.unit).z();
        for (const std::string& sig : signals_of(sat.system)) {
          const double lambda = kC / *gnss::carrier_frequency_hz(sat.system, sig[0]);
          const double dc = noisy[k].obs.at(sat).at("C" + sig).value - codes.at("C" + sig).value;
          const double dl = (noisy[k].obs.at(sat).at("L" + sig).value - codes.at("L" + sig).value) * lambda;
          z['C'].push_back(dc * sin_el / noise.code_sigma_m);
          z['L'].push_back(dl * sin_el / noise.phase_sigma_m);
        }
      }
    }
  }
  for (const auto& [kind, values] : z) {
    const double n = static_cast<double>(values.size());
    double mean = 0.0, sq = 0.0;
    for (double v : values) mean += v / n;
    for (double v : values) sq += (v - mean) * (v - mean) / (n - 1.0);
    const double sd = std::sqrt(sq);
    std::printf("%c noise: %zu values, mean %.4f sigma, sd %.4f of the configured\n", kind, values.size(), mean, sd);
    EXPECT_GT(n, 5000.0);
    EXPECT_LE(std::abs(mean), 5.0 / std::sqrt(n)) << kind;
    EXPECT_LE(std::abs(sd - 1.0), 5.0 / std::sqrt(2.0 * n)) << kind;
  }
}

// The multipath written: the same scenario with and without it differ by it alone; divided by
// sigma / sin(el) it is the unit Gauss-Markov u of each antenna, satellite and signal, with
// variance 1 and lag-1 autocorrelation phi = exp(-dt / tau). With tau = 5 s (phi = 0.819) and
// 120 epochs per series, the pooled sample variance's standard error is sqrt(2 (1 + phi^2) /
// (1 - phi^2) / N) for N values (the AR(1) variance inflation), the lag-1 estimate's
// sqrt((1 - phi^2) / N): tolerance 5 of them. Each series starts in the stationary state
// (u_0 ~ N(0, 1)), so no burn-in.
TEST(RinexSimulation, MultipathIsAGaussMarkovProcess) {
  const std::string quiet_dir = fresh_dir("-quiet"), mp_dir = fresh_dir("-multipath");
  RinexErrors quiet, multipath{0.0, 0.0, 0.5, 0.003, 0};
  quiet.multipath_correlation_time_s = multipath.multipath_correlation_time_s = 5.0;
  const SimulationSummary s = simulate(rinex_scenario(120.0, quiet), quiet_dir);
  simulate(rinex_scenario(120.0, multipath), mp_dir);
  const gnss::NavData nav = gnss::read_rinex_nav(nav_path());
  const gnss::EphemerisStore store(nav);
  const auto reception = read_reception(quiet_dir);
  // Per kind ('C', 'L'): the series of u per antenna, satellite and signal, epoch by epoch.
  std::map<char, std::map<std::tuple<std::string, gnss::SatelliteId, std::string>, std::vector<double>>> series;
  for (const auto& a : s.antennas) {
    const std::vector<ReadEpoch> q = read_obs(quiet_dir + "/" + a.file), m = read_obs(mp_dir + "/" + a.file);
    ASSERT_EQ(q.size(), m.size());
    for (std::size_t k = 0; k < q.size(); ++k) {
      const Reception& r = reception.at({format_iso(q[k].tag, 3), a.name});
      const Time t = q[k].tag.plus_seconds(-r.clock_s);
      const geodesy::Geodetic p = geodesy::geodetic_from_ecef(r.x);
      for (const auto& [sat, codes] : q[k].obs) {
        const Geometry g = light_time(store.select(sat, '1', t), t, r.x);
        const double sin_el = (geodesy::enu_from_ecef(p.lat_rad, p.lon_rad) * g.unit).z();
        for (const std::string& sig : signals_of(sat.system)) {
          const double lambda = kC / *gnss::carrier_frequency_hz(sat.system, sig[0]);
          const double dc = m[k].obs.at(sat).at("C" + sig).value - codes.at("C" + sig).value;
          const double dl = (m[k].obs.at(sat).at("L" + sig).value - codes.at("L" + sig).value) * lambda;
          series['C'][{a.name, sat, sig}].push_back(dc * sin_el / multipath.code_multipath_m);
          series['L'][{a.name, sat, sig}].push_back(dl * sin_el / multipath.phase_multipath_m);
        }
      }
    }
  }
  const double phi = std::exp(-1.0 / 5.0);
  for (const auto& [kind, by_track] : series) {
    double sq = 0.0, lag = 0.0, n = 0.0, pairs = 0.0;
    for (const auto& [track, u] : by_track) {
      for (std::size_t k = 0; k < u.size(); ++k) {
        sq += u[k] * u[k];
        n += 1.0;
        if (k > 0) {
          lag += u[k] * u[k - 1];
          pairs += 1.0;
        }
      }
    }
    const double variance = sq / n, rho = (lag / pairs) / variance;
    std::printf("%c multipath: %zu series, %.0f values, variance %.4f (1), lag-1 autocorrelation %.4f (%.4f)\n", kind,
                by_track.size(), n, variance, rho, phi);
    EXPECT_GT(n, 10000.0);
    EXPECT_LE(std::abs(variance - 1.0), 5.0 * std::sqrt(2.0 * (1.0 + phi * phi) / (1.0 - phi * phi) / n)) << kind;
    EXPECT_LE(std::abs(rho - phi), 5.0 * std::sqrt((1.0 - phi * phi) / pairs)) << kind;
  }
}

// Doppler against the phase: without errors, consecutive phases differ by minus the mean of the
// two Dopplers times 1 s, up to the trapezoid rule's error dt^3 / 12 |d3 rho / dt3| / lambda:
// the antenna's lever arm |b| times the sea state's angular jerk (0.11 rad/s^3, as above) plus
// the track's abrupt change of acceleration entering a turn (v w = 5.7 m/s x 0.026 rad/s:
// 0.15 m/s^2, dt^2 / 8 of it, 0.019 m), plus 0.002 cycles of F14.3 rounding. A Doppler of the
// wrong sign or without the clock drift (16 Hz at 1e-8) would miss by thousands or tens of cycles.
TEST(RinexSimulation, DopplerIsThePhaseRate) {
  const std::string dir = fresh_dir();
  const SimulationSummary s = simulate(rinex_scenario(120.0, {}), dir);
  std::size_t compared = 0;
  for (const auto& a : s.antennas) {
    const double bound_m = a.true_xyz_m.norm() * 0.11 / 12.0 + 0.019;
    const std::vector<ReadEpoch> e = read_obs(dir + "/" + a.file);
    double worst = 0.0;
    for (std::size_t k = 1; k < e.size(); ++k) {
      for (const auto& [sat, codes] : e[k].obs) {
        const auto prev = e[k - 1].obs.find(sat);
        if (prev == e[k - 1].obs.end()) continue;
        for (const std::string& sig : signals_of(sat.system)) {
          const double lambda = kC / *gnss::carrier_frequency_hz(sat.system, sig[0]);
          const double miss = (codes.at("L" + sig).value - prev->second.at("L" + sig).value) +
                              0.5 * (codes.at("D" + sig).value + prev->second.at("D" + sig).value);
          EXPECT_LE(std::abs(miss), bound_m / lambda + 0.002) << a.name << " " << format_iso(e[k].tag) << " "
                                                              << gnss::to_string(sat) << sig;
          worst = std::max(worst, std::abs(miss) * lambda);
          ++compared;
        }
      }
    }
    std::printf("%s: phase change against the mean Doppler, worst %.1f mm (bound %.1f mm)\n", a.name.c_str(),
                worst * 1e3, bound_m * 1e3);
  }
  EXPECT_GT(compared, 4U * 119U * 4U * 6U);
}

// The same scenario gives the same bytes (random.hpp's streams, keyed draws).
TEST(RinexSimulation, SameScenarioSameFiles) {
  const std::string one = fresh_dir("-1"), two = fresh_dir("-2");
  const Scenario sc = rinex_scenario(20.0, {0.3, 0.002, 0.5, 0.003, 2});
  const SimulationSummary s = simulate(sc, one);
  simulate(sc, two);
  EXPECT_EQ(s.files.size(), 9U);  // survey.toml, 4 .obs, reception.csv, truth.csv, the sensor log, truth.json
  for (const std::string& f : s.files) EXPECT_EQ(read_text(one + "/" + f), read_text(two + "/" + f)) << f;
}

// data/scenarios/rinex.toml: the paper's antennas (paper.toml's), its navigation file the
// shared mosaic-X5 base.nav beside the checkout, and its trial inside that file's window
// (simulated here for its first 20 s).
TEST(RinexSimulation, ExampleScenarioRuns) {
  Scenario sc = read_scenario(std::string(ATTCAL_SOURCE_DIR) + "/data/scenarios/rinex.toml");
  const Scenario paper = read_scenario(std::string(ATTCAL_SOURCE_DIR) + "/data/scenarios/paper.toml");
  EXPECT_TRUE(sc.rinex.enabled);
  EXPECT_EQ(sc.antennas.antennas, paper.antennas.antennas);
  ASSERT_TRUE(std::filesystem::exists(sc.rinex.navigation)) << sc.rinex.navigation;
  EXPECT_TRUE(std::filesystem::equivalent(sc.rinex.navigation, nav_path()));
  sc.trial.duration_s = 20.0;
  const SimulationSummary s = simulate(sc, fresh_dir());
  EXPECT_EQ(s.gnss_epochs, 21U);
  EXPECT_EQ(s.rinex.slips.size(), 4U * 3U);
}

TEST(RinexSimulation, ScenarioKeysAreValidated) {
  EXPECT_THROW(parse_scenario("[rinex]\ncode_sigma_m = 0.3\n", "x.toml"), InputError);  // no navigation
  try {
    parse_scenario("[rinex]\nnavigation = \"a.nav\"\nsignals = [\"G1C\", \"R1C\"]\n", "x.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.toml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rinex.signals[2] = \"R1C\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_scenario("[rinex]\nnavigation = \"a.nav\"\nphase_sigma_m = -1\n", "x.toml"), InputError);
  EXPECT_THROW(parse_scenario("[rinex]\nnavigation = \"a.nav\"\nclock_bias_max_s = 0.01\n", "x.toml"), InputError);
  EXPECT_THROW(parse_scenario("[rinex]\nnavigation = \"a.nav\"\nsatellites = 3\n", "x.toml"), InputError);
  // A relative navigation path is taken from the scenario's folder.
  const Scenario sc = parse_scenario("[rinex]\nnavigation = \"nav/b.nav\"\n", "/some/where/s.toml");
  EXPECT_EQ(sc.rinex.navigation, "/some/where/nav/b.nav");
  EXPECT_TRUE(sc.rinex.enabled);
  EXPECT_FALSE(parse_scenario("", "x.toml").rinex.enabled);
}

TEST(RinexSimulation, TrialOutsideTheNavigationWindowIsRefused) {
  Scenario sc = rinex_scenario(30.0, {});
  sc.trial.start_utc = Time::from_calendar({2024, 6, 25, 8, 0, 0.0}, TimeScale::utc);  // a day later
  try {
    simulate(sc, fresh_dir());
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("base.nav"), std::string::npos) << m;
    EXPECT_NE(m.find("2024-06-25T08:00:18"), std::string::npos) << m;
    EXPECT_NE(m.find("valid broadcast ephemeris"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace attcal::sim
