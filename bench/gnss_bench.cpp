// SPDX-License-Identifier: MIT
// Reading RINEX and single-point positioning on the real files of shared/data/gnss-real: the
// 5-minute 1 Hz mosaic-X5 base file (RINEX 3.04, 3.4 MB, 301 epochs of 56-57 satellites) and the
// GEONET RINEX 2.10 file, from memory so that the disk is not what is measured.
//   BM_ReadRinex3Obs / BM_ReadRinex2Obs: items/s = epochs/s, bytes/s of text.
//   BM_ReadRinexNav: the mixed navigation file.
//   BM_SppMosaicBase: reading the observation and navigation texts and solving every epoch, the
//   work of `attcal spp` on the file (bench/gnss_vs_rtklib.sh times that against rnx2rtkp).

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/gnss/rinex_obs_reader.hpp"
#include "attcal/gnss/spp.hpp"

namespace attcal::gnss {
namespace {

std::string file_text(const std::string& relative) {
  std::ifstream in(std::string(ATTCAL_SHARED_DIR) + "/data/gnss-real/" + relative, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string& mosaic_obs() {
  static const std::string t = file_text("mosaic-x5-1m-static/base.obs");
  return t;
}
const std::string& mosaic_nav() {
  static const std::string t = file_text("mosaic-x5-1m-static/base.nav");
  return t;
}

void read_obs(benchmark::State& state, const std::string& text) {
  std::size_t epochs = 0;
  for (auto _ : state) {
    RinexObsReader r(text, "bench");
    ObsEpoch e;
    while (r.next(e)) ++epochs;
    benchmark::DoNotOptimize(e.values.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(epochs));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_ReadRinex3Obs(benchmark::State& state) { read_obs(state, mosaic_obs()); }
BENCHMARK(BM_ReadRinex3Obs)->Unit(benchmark::kMillisecond);

void BM_ReadRinex2Obs(benchmark::State& state) {
  static const std::string t = file_text("geonet-0759-3040-3km/07590920.05o");
  read_obs(state, t);
}
BENCHMARK(BM_ReadRinex2Obs)->Unit(benchmark::kMicrosecond);

void BM_ReadRinexNav(benchmark::State& state) {
  for (auto _ : state) {
    const NavData nav = parse_rinex_nav(mosaic_nav(), "bench");
    benchmark::DoNotOptimize(nav.kepler.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * mosaic_nav().size()));
}
BENCHMARK(BM_ReadRinexNav)->Unit(benchmark::kMicrosecond);

void BM_SppMosaicBase(benchmark::State& state) {
  std::size_t epochs = 0;
  for (auto _ : state) {
    const NavData nav = parse_rinex_nav(mosaic_nav(), "bench");
    const EphemerisStore store(nav);
    const SinglePointPositioning spp(store);
    RinexObsReader r(mosaic_obs(), "bench");
    std::optional<Eigen::Vector3d> start = r.header().approx_position_ecef_m;
    ObsEpoch e;
    while (r.next(e)) {
      const SppSolution s = spp.solve(r.header(), e, start);
      if (s.valid) start = s.position_ecef_m;
      ++epochs;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(epochs));
}
BENCHMARK(BM_SppMosaicBase)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attcal::gnss
