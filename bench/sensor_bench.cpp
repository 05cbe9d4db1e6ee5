// SPDX-License-Identifier: MIT
// Reading speed of attitude-sensor logs (floor: 2 M NMEA lines/s per core). The logs are
// generated: a 33 Hz sensor logged by an OpenRVDAS-style logger, every line time-tagged
// ("2014-08-01T00:00:00.030303Z $PSXN,23,..."), the attitude a slow roll/pitch/yaw motion.
// items/s = lines/s.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/sensor_correct.hpp"
#include "attcal/io/sensor_log.hpp"

namespace attcal::io {
namespace {

constexpr int kLines = 200'000;
constexpr double kRateHz = 33.0;

enum class Kind { psxn, pashr };

std::string sentence(const char* body) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "$%s*%02X", body, nmea_checksum(body));
  return buf;
}

// kLines tagged lines. PSXN: a $PSXN,20 quality line before every ten $PSXN,23.
std::string generated_log(Kind kind) {
  std::string text;
  text.reserve(static_cast<std::size_t>(kLines) * 80);
  for (int i = 0; i < kLines; ++i) {
    const double t = i / kRateHz;
    const double roll = 2.5 * std::sin(0.7 * t), pitch = 1.2 * std::sin(1.3 * t + 0.4);
    const double heading = std::fmod(218.0 + 5.0 * std::sin(0.01 * t) + 360.0, 360.0);
    const auto ms = static_cast<long>(std::llround(t * 1e6));
    char tag[48], body[128];
    std::snprintf(tag, sizeof tag, "2014-08-01T%02ld:%02ld:%02ld.%06ldZ ", ms / 3'600'000'000L % 24,
                  ms / 60'000'000L % 60, ms / 1'000'000L % 60, ms % 1'000'000L);
    if (kind == Kind::psxn && i % 11 == 0) {
      std::snprintf(body, sizeof body, "PSXN,20,1,0,0,0");
    } else if (kind == Kind::psxn) {
      std::snprintf(body, sizeof body, "PSXN,23,%.2f,%.2f,%.2f,%.2f", roll, pitch, heading, 0.3 * std::sin(t));
    } else {
      const double tod = std::fmod(t, 86400.0);
      const int hh = static_cast<int>(tod / 3600), mm = static_cast<int>(tod / 60) % 60;
      std::snprintf(body, sizeof body, "PASHR,%02d%02d%06.3f,%.2f,T,%.2f,%.2f,%.2f,0.020,0.020,0.012,2,1", hh, mm,
                    std::fmod(tod, 60.0), heading, roll, pitch, 0.3 * std::sin(t));
    }
    text += tag;
    text += sentence(body);
    text += '\n';
  }
  return text;
}

void read_log(benchmark::State& state, Kind kind) {
  const std::string text = generated_log(kind);
  const SensorReadOptions options;
  std::size_t samples = 0;
  for (auto _ : state) {
    const SensorLog log = parse_sensor_log(text, "generated", options);
    samples = log.samples.size();
    benchmark::DoNotOptimize(log.samples.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kLines);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.counters["samples"] = static_cast<double>(samples);
}

void BM_ReadPsxnLog(benchmark::State& state) { read_log(state, Kind::psxn); }
void BM_ReadPashrLog(benchmark::State& state) { read_log(state, Kind::pashr); }

void BM_CorrectPsxnLog(benchmark::State& state) {
  const std::string text = generated_log(Kind::psxn);
  const AngleCorrection add{1e-3, -2e-3, 3e-3};
  for (auto _ : state) benchmark::DoNotOptimize(correct_sensor_log(text, {}, add));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kLines);
}

BENCHMARK(BM_ReadPsxnLog)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPashrLog)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CorrectPsxnLog)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attcal::io
