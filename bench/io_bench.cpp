// SPDX-License-Identifier: MIT
// Reading speed of antenna-position files (floor: 1 M RTKLIB .pos lines/s per core, llh -> ECEF
// and the covariance rotation included). The texts are generated in memory: 200 000 epochs of a
// vessel antenna at 10 Hz near 35 N 137 E, written as RTKLIB writes them (outpos/outecef/outenu
// formats), with realistic signed-square-root sd columns. items/s = data lines/s. Linked with the
// attcal executable's allocator (cmake/AttcalAllocator.cmake): with glibc's malloc the whole
// log's records of each iteration (about 30 MB) come from fresh pages once they pass its mmap
// threshold, and page faults are then most of what a reader's number measures.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "attcal/io/nmea_positions.hpp"
#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/position_csv.hpp"
#include "attcal/io/rtklib_pos.hpp"

namespace attcal::io {
namespace {

constexpr int kEpochs = 200'000;
constexpr double kRateHz = 10.0;

enum class PosForm { llh, llh_week_tow, llh_velocities, xyz, enu };

// Epoch i: time of day (s from 08:20:00), a slow track and a wobbling solution.
struct Epoch {
  int hh, mm;
  double ss, tow;
  double lat, lon, h, e, n, u, x, y, z;
  double sd_a, sd_b, sd_c, c_ab, c_bc, c_ca;
};

Epoch epoch(int i) {
  Epoch ep{};
  const double t = i / kRateHz;
  const double tod = 8 * 3600.0 + 20 * 60.0 + t;
  ep.hh = static_cast<int>(tod / 3600) % 24;
  ep.mm = static_cast<int>(tod / 60) % 60;
  ep.ss = std::fmod(tod, 60.0);
  ep.tow = 86400.0 + tod;
  ep.lat = 35.134699011 + 1e-6 * t;
  ep.lon = 136.977575483 + 1e-6 * std::sin(0.01 * t);
  ep.h = 104.8619 + 0.5 * std::sin(0.3 * t);
  ep.e = -0.2243 + 2e-3 * std::sin(0.7 * t);
  ep.n = -0.9642 + 2e-3 * std::cos(0.7 * t);
  ep.u = 0.0084 + 5e-3 * std::sin(0.2 * t);
  ep.x = -3817681.3786 + 0.3 * std::sin(0.01 * t);
  ep.y = 3562839.9780 + 0.2 * t * 1e-3;
  ep.z = 3650158.3752 + 0.1 * std::cos(0.02 * t);
  ep.sd_a = 0.0024 + 1e-4 * (i % 7);
  ep.sd_b = 0.0028 + 1e-4 * (i % 5);
  ep.sd_c = 0.0069 + 1e-4 * (i % 3);
  ep.c_ab = 0.0008;
  ep.c_bc = -0.0013;
  ep.c_ca = -0.0024;
  return ep;
}

std::string pos_text(PosForm form) {
  std::string text;
  text.reserve(static_cast<std::size_t>(kEpochs) * 200);
  text += "% program   : RTKPOST ver.2.4.3 b34\n";
  if (form == PosForm::enu) text += "% ref pos   : 35.134707705  136.977577939   104.8530\n";
  text += "%\n";
  switch (form) {
    case PosForm::llh:
    case PosForm::llh_week_tow:
    case PosForm::llh_velocities:
      text += form == PosForm::llh_week_tow ? "%  GPST          " : "%  GPST                  ";
      text += "latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) "
              "age(s)  ratio";
      if (form == PosForm::llh_velocities) {
        text += "    vn(m/s)    ve(m/s)    vu(m/s)      sdvn     sdve     sdvu    sdvne    sdveu    sdvun";
      }
      text += "\n";
      break;
    case PosForm::xyz:
      text += "%  GPST                      x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns   sdx(m)   sdy(m)   sdz(m)  "
              "sdxy(m)  sdyz(m)  sdzx(m) age(s)  ratio\n";
      break;
    case PosForm::enu:
      text += "%  GPST                  e-baseline(m)  n-baseline(m)  u-baseline(m)   Q  ns   sde(m)   sdn(m)   sdu(m)  "
              "sden(m)  sdnu(m)  sdue(m) age(s)  ratio\n";
      break;
  }
  char line[320];
  for (int i = 0; i < kEpochs; ++i) {
    const Epoch ep = epoch(i);
    char time[40];
    if (form == PosForm::llh_week_tow) {
      std::snprintf(time, sizeof time, "%4d %10.3f", 2320, ep.tow);
    } else {
      std::snprintf(time, sizeof time, "2024/06/24 %02d:%02d:%06.3f", ep.hh, ep.mm, ep.ss);
    }
    const char* sds = "%3d%4d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %6.2f %6.1f";
    int n = 0;
    if (form == PosForm::xyz) {
      n = std::snprintf(line, sizeof line, "%s %14.4f %14.4f %14.4f ", time, ep.x, ep.y, ep.z);
    } else if (form == PosForm::enu) {
      n = std::snprintf(line, sizeof line, "%s %14.4f %14.4f %14.4f ", time, ep.e, ep.n, ep.u);
    } else {
      n = std::snprintf(line, sizeof line, "%s %14.9f %14.9f %10.4f ", time, ep.lat, ep.lon, ep.h);
    }
    n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), sds, 1, 42, ep.sd_a, ep.sd_b, ep.sd_c,
                       ep.c_ab, ep.c_bc, ep.c_ca, 0.0, 12.0);
    if (form == PosForm::llh_velocities) {
      n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n),
                         " %10.5f %10.5f %10.5f %8.5f %8.5f %8.5f %8.5f %8.5f %8.5f", 0.00141, -0.00126, -0.01073,
                         0.05834, 0.05764, 0.15666, 0.01063, -0.03203, -0.04989);
    }
    text.append(line, static_cast<std::size_t>(n));
    text += '\n';
  }
  return text;
}

std::string sentence(const char* body) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "$%s*%02X\r\n", body, nmea_checksum(body));
  return buf;
}

// A ZDA, then per epoch a GGA and its GST.
std::string nmea_text() {
  std::string text = sentence("GPZDA,082000.00,24,06,2024,00,00");
  char body[160];
  for (int i = 0; i < kEpochs; ++i) {
    const Epoch ep = epoch(i);
    const double lat_min = (ep.lat - 35.0) * 60.0, lon_min = (ep.lon - 136.0) * 60.0;
    std::snprintf(body, sizeof body, "GPGGA,%02d%02d%05.2f,35%010.7f,N,136%010.7f,E,4,42,0.6,%.4f,M,36.7,M,1.0,0001",
                  ep.hh, ep.mm, ep.ss, lat_min, lon_min, ep.h - 36.7);
    text += sentence(body);
    std::snprintf(body, sizeof body, "GPGST,%02d%02d%05.2f,0.006,%.4f,%.4f,%.1f,%.4f,%.4f,%.4f", ep.hh, ep.mm, ep.ss,
                  ep.sd_b, ep.sd_a, 30.0 + i % 90, ep.sd_b, ep.sd_a, ep.sd_c);
    text += sentence(body);
  }
  return text;
}

std::string csv_text() {
  std::string text = "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,quality,satellites\n";
  char line[200];
  for (int i = 0; i < kEpochs; ++i) {
    const Epoch ep = epoch(i);
    const int n = std::snprintf(line, sizeof line, "2024-06-24T%02d:%02d:%06.3f,%.9f,%.9f,%.4f,%.4f,%.4f,%.4f,fixed,42\n",
                                ep.hh, ep.mm, ep.ss, ep.lat, ep.lon, ep.h, ep.sd_a, ep.sd_b, ep.sd_c);
    text.append(line, static_cast<std::size_t>(n));
  }
  return text;
}

template <typename Read>
void run(benchmark::State& state, const std::string& text, Read read, const PositionReadOptions& options = {}) {
  std::size_t records = 0;
  for (auto _ : state) {
    const PositionLog log = read(text, "bench", options);
    records = log.records.size();
    benchmark::DoNotOptimize(log.records.data());
  }
  if (records != static_cast<std::size_t>(kEpochs)) state.SkipWithError("not every generated epoch was read");
  state.SetItemsProcessed(state.iterations() * kEpochs);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}

void BM_ReadRtklibPosLlh(benchmark::State& state) {
  static const std::string text = pos_text(PosForm::llh);
  run(state, text, parse_rtklib_pos);
}
BENCHMARK(BM_ReadRtklibPosLlh)->Unit(benchmark::kMillisecond);

void BM_ReadRtklibPosLlhWeekTow(benchmark::State& state) {
  static const std::string text = pos_text(PosForm::llh_week_tow);
  run(state, text, parse_rtklib_pos);
}
BENCHMARK(BM_ReadRtklibPosLlhWeekTow)->Unit(benchmark::kMillisecond);

void BM_ReadRtklibPosLlhVelocities(benchmark::State& state) {
  static const std::string text = pos_text(PosForm::llh_velocities);
  run(state, text, parse_rtklib_pos);
}
BENCHMARK(BM_ReadRtklibPosLlhVelocities)->Unit(benchmark::kMillisecond);

void BM_ReadRtklibPosXyz(benchmark::State& state) {
  static const std::string text = pos_text(PosForm::xyz);
  run(state, text, parse_rtklib_pos);
}
BENCHMARK(BM_ReadRtklibPosXyz)->Unit(benchmark::kMillisecond);

void BM_ReadRtklibPosEnu(benchmark::State& state) {
  static const std::string text = pos_text(PosForm::enu);
  run(state, text, parse_rtklib_pos);
}
BENCHMARK(BM_ReadRtklibPosEnu)->Unit(benchmark::kMillisecond);

// items are epochs (a GGA and a GST line each).
void BM_ReadNmeaGgaGst(benchmark::State& state) {
  static const std::string text = nmea_text();
  run(state, text, parse_nmea_positions);
}
BENCHMARK(BM_ReadNmeaGgaGst)->Unit(benchmark::kMillisecond);

void BM_ReadPositionCsv(benchmark::State& state) {
  static const std::string text = csv_text();
  run(state, text, parse_position_csv);
}
BENCHMARK(BM_ReadPositionCsv)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attcal::io
