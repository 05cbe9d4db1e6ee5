// SPDX-License-Identifier: MIT
// The fixed-point numbers of the long CSV tables (attitude.csv, comparison.csv: a dozen an
// epoch): to_chars_fixed against std::to_chars' fixed form, which it reproduces, on the values
// they print: angles in degrees with 7 decimals and arc seconds with 2. items/s = numbers/s.

#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdint>
#include <random>
#include <vector>

#include "attcal/core/fixed_decimal.hpp"

namespace attcal {
namespace {

struct Cell {
  double value;
  int decimals;
};

std::vector<Cell> table_cells() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> heading(0.0, 360.0), tilt(-10.0, 10.0), sd(0.5, 200.0);
  std::vector<Cell> cells;
  for (int i = 0; i < 100000; ++i) {
    cells.push_back({heading(rng), 7});
    cells.push_back({tilt(rng), 7});
    cells.push_back({tilt(rng), 7});
    cells.push_back({sd(rng), 2});
    cells.push_back({sd(rng), 2});
    cells.push_back({sd(rng), 2});
  }
  return cells;
}

template <typename Format>
void format_all(benchmark::State& state, Format format) {
  const std::vector<Cell> cells = table_cells();
  char buf[64];
  for (auto _ : state) {
    for (const Cell& c : cells) {
      const std::to_chars_result r = format(buf, buf + sizeof buf, c.value, c.decimals);
      benchmark::DoNotOptimize(r.ptr);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cells.size()));
}

void BM_ToCharsFixed(benchmark::State& state) { format_all(state, to_chars_fixed); }
BENCHMARK(BM_ToCharsFixed)->Unit(benchmark::kMillisecond);

void BM_StdToCharsFixed(benchmark::State& state) {
  format_all(state, [](char* first, char* last, double v, int decimals) {
    return std::to_chars(first, last, v, std::chars_format::fixed, decimals);
  });
}
BENCHMARK(BM_StdToCharsFixed)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attcal
