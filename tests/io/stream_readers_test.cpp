// SPDX-License-Identifier: MIT
// The incremental readers (PositionStream, SensorStream) against the whole-file ones on real
// files and on texts with bad lines: the same records or samples, bit for bit, in the same
// order, and the same accounting, however few lines each read() takes; the same error where the
// whole-file reader refuses a file.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "attcal/core/error.hpp"
#include "attcal/io/nmea_positions.hpp"
#include "attcal/io/position_csv.hpp"
#include "attcal/io/position_stream.hpp"
#include "attcal/io/rtklib_pos.hpp"
#include "attcal/io/sensor_log.hpp"
#include "io/position_test_support.hpp"

namespace attcal::io {
namespace {

using testing::shared_path;

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_same_tally(const RejectionTally& a, const RejectionTally& b) {
  EXPECT_EQ(a.total(), b.total());
  ASSERT_EQ(a.reasons().size(), b.reasons().size());
  for (auto i = a.reasons().begin(), j = b.reasons().begin(); i != a.reasons().end(); ++i, ++j) {
    EXPECT_EQ(i->first, j->first);
    EXPECT_EQ(i->second.count, j->second.count) << i->first;
    EXPECT_EQ(i->second.examples, j->second.examples) << i->first;
  }
}

PositionLog read_whole(const std::string& path, GnssFormat format, const PositionReadOptions& o) {
  switch (format) {
    case GnssFormat::rtklib_pos: return read_rtklib_pos(path, o);
    case GnssFormat::nmea: return read_nmea_positions(path, o);
    case GnssFormat::csv: return read_position_csv(path, o);
    case GnssFormat::rinex: break;  // observations, not positions
  }
  return {};
}

void expect_same_positions(const std::string& path, GnssFormat format, const PositionReadOptions& o = {}) {
  SCOPED_TRACE(path);
  const PositionLog whole = read_whole(path, format, o);
  EXPECT_GT(whole.data_lines, 0u);
  for (std::size_t lines : {1u, 5u, 4096u}) {
    PositionStream stream(path, format, o);
    std::vector<PositionRecord> records;
    while (stream.read(records, lines)) {
    }
    const PositionLog log = stream.finish();
    ASSERT_EQ(records.size(), whole.records.size()) << lines;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const PositionRecord &a = records[i], &b = whole.records[i];
      ASSERT_EQ(a.time, b.time) << i;
      for (int k = 0; k < 9; ++k) ASSERT_TRUE(same_bits(a.cov_ecef_m2(k), b.cov_ecef_m2(k))) << i;
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(same_bits(a.ecef_m[k], b.ecef_m[k])) << i;
      ASSERT_EQ(a.quality, b.quality);
      ASSERT_EQ(a.satellites, b.satellites);
      ASSERT_EQ(a.line, b.line);
    }
    EXPECT_TRUE(log.records.empty());
    EXPECT_EQ(log.source, whole.source);
    EXPECT_EQ(log.data_lines, whole.data_lines);
    EXPECT_EQ(log.variances_floored, whole.variances_floored);
    EXPECT_EQ(log.covariances_repaired, whole.covariances_repaired);
    EXPECT_EQ(log.auxiliary_lines, whole.auxiliary_lines);
    EXPECT_EQ(log.heights_above_geoid, whole.heights_above_geoid);
    expect_same_tally(log.rejected, whole.rejected);
  }
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("attcal_stream_readers_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(PositionStream, RealRtklibFilesAsTheWholeFileReader) {
  for (const char* f : {"data/gnss-real/rtklib-reference/geo_kin_cont.pos", "data/gnss-real/rtklib-reference/mat_kin_llh.pos",
                        "formats/examples/rtklib_pos_xyz.txt", "formats/examples/rtklib_pos_llh_weektow.txt",
                        "formats/examples/rtklib_pos_llh_matlab_zero_std.txt", "formats/examples/rtklib_pos_enu.txt"}) {
    expect_same_positions(shared_path(f), GnssFormat::rtklib_pos);
  }
}

TEST(PositionStream, RealNmeaLogsAsTheWholeFileReader) {
  PositionReadOptions o;
  o.has_date = true;
  o.year = 2014;
  o.month = 8;
  o.day = 1;
  expect_same_positions(shared_path("data/sensor-real/nbp1406-palmer/NBP1406_s330-2014-08-01"), GnssFormat::nmea, o);
  expect_same_positions(shared_path("formats/examples/gga.txt"), GnssFormat::nmea, o);
}

TEST(PositionStream, CsvWithByteOrderMarkAndBadLinesAsTheWholeFileReader) {
  const std::string path = temp_file("positions.csv",
                                     "\xEF\xBB\xBFtime_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,quality\n"
                                     "# a comment\n"
                                     "2024-06-24T08:20:00.0,35.1,136.9,100,0.01,0.01,0.02,fixed\n"
                                     "2024-06-24T08:20:00.1,35.1,136.9,100,0.01,0.01\n"
                                     "2024-06-24T08:20:00.2,35.1,nan,100,0.01,0.01,0.02,fix\n"
                                     "\r\n"
                                     "2024-06-24T08:20:00.3,35.1,136.9,100,0.01,0.01,0.02,float");
  expect_same_positions(path, GnssFormat::csv);
  const PositionLog whole = read_position_csv(path);
  EXPECT_EQ(whole.records.size(), 2u);  // the lines of 08:20:00.0 and 08:20:00.3
  EXPECT_EQ(whole.rejected.total(), 2u);
  std::filesystem::remove(path);
}

TEST(PositionStream, AFileWithoutColumnLabelsGivesTheWholeFileReadersError) {
  const std::string path = temp_file("nolabels.pos", "% header\n\n2018/11/20 06:30:19.600 1 2 3\n");
  std::string whole, streamed;
  try {
    read_rtklib_pos(path);
  } catch (const InputError& e) {
    whole = e.what();
  }
  try {
    PositionStream s(path, GnssFormat::rtklib_pos, {});
    s.finish();
  } catch (const InputError& e) {
    streamed = e.what();
  }
  EXPECT_NE(whole.find(":3: no column-label header line"), std::string::npos) << whole;
  EXPECT_EQ(streamed, whole);
  std::filesystem::remove(path);
}

void expect_same_samples(const std::string& path, const SensorReadOptions& o) {
  SCOPED_TRACE(path);
  const SensorLog whole = read_sensor_log(path, o);
  EXPECT_GT(whole.samples.size(), 0u);
  for (std::size_t lines : {1u, 7u, 4096u}) {
    SensorStream stream(path, o);
    std::vector<attitude::AttitudeSample> samples;
    while (stream.read(samples, lines)) {
    }
    const SensorLog log = stream.finish();
    ASSERT_EQ(samples.size(), whole.samples.size()) << lines;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const attitude::AttitudeSample &a = samples[i], &b = whole.samples[i];
      ASSERT_EQ(a.time, b.time) << i;
      ASSERT_TRUE(same_bits(a.heading_rad, b.heading_rad) && same_bits(a.pitch_rad, b.pitch_rad) &&
                  same_bits(a.roll_rad, b.roll_rad))
          << i;
      ASSERT_EQ(a.line, b.line);
    }
    EXPECT_TRUE(log.samples.empty());
    EXPECT_EQ(log.lines_read, whole.lines_read);
    EXPECT_EQ(log.lines_used, whole.lines_used);
    EXPECT_EQ(log.unchecked, whole.unchecked);
    EXPECT_EQ(log.angles_voided, whole.angles_voided);
    expect_same_tally(log.rejected, whole.rejected);
  }
}

TEST(SensorStream, RealLogsAsTheWholeFileReader) {
  for (const char* f : {"data/sensor-real/nbp1406-palmer/NBP1406_seap-2014-08-01",
                        "data/sensor-real/skq201822s-sikuliaq/SKQ201822S_gyro_1-2018-12-06",
                        "data/sensor-real/skq201822s-sikuliaq/SKQ201822S_ins_seapath_position-2018-12-06"}) {
    expect_same_samples(shared_path(f), {});
  }
}

}  // namespace
}  // namespace attcal::io
