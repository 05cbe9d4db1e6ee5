// SPDX-License-Identifier: MIT
// The real observation files of shared/data/gnss-real read completely: epoch counts, the
// satellites of every epoch and the signal lists, against the files' own facts (README, the
// headers) and against a naive second reading of every value done here with std::stod.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "attcal/gnss/rinex_obs_reader.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::shared_path;

std::vector<std::string> file_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// What a naive reading of the data finds: per epoch the satellites; per (system letter, code)
// the number of non-blank values and their sum; the LLI digits' sum.
struct NaiveReading {
  std::vector<std::vector<std::string>> epoch_sats;  // observation epochs only
  std::map<std::pair<char, std::string>, std::pair<std::size_t, double>> per_code;
  long lli_sum = 0;
  std::size_t event_epochs = 0;
};

void add_field(NaiveReading& r, char sys, const std::string& code, const std::string& field) {
  const std::string value = field.substr(0, std::min<std::size_t>(14, field.size()));
  if (value.find_first_not_of(' ') != std::string::npos) {
    auto& [n, sum] = r.per_code[{sys, code}];
    ++n;
    sum += std::stod(value);
  }
  if (field.size() > 14 && field[14] != ' ') r.lli_sum += field[14] - '0';
}

NaiveReading naive_v3(const std::vector<std::string>& lines, const std::map<char, std::vector<std::string>>& types) {
  NaiveReading r;
  std::size_t i = 0;
  while (lines[i].find("END OF HEADER") == std::string::npos) ++i;
  for (++i; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty()) continue;
    if (l[0] == '>') {
      r.epoch_sats.emplace_back();
      continue;
    }
    r.epoch_sats.back().push_back(l.substr(0, 3));
    const auto& codes = types.at(l[0]);
    for (std::size_t k = 0; k < codes.size(); ++k) {
      const std::size_t at = 3 + 16 * k;
      if (at < l.size()) add_field(r, l[0], codes[k], l.substr(at, 16));
    }
  }
  return r;
}

NaiveReading naive_v2(const std::vector<std::string>& lines, const std::vector<std::string>& codes) {
  NaiveReading r;
  std::size_t i = 0;
  while (lines[i].find("END OF HEADER") == std::string::npos) ++i;
  const std::size_t per_sat = (codes.size() + 4) / 5;
  for (++i; i < lines.size();) {
    const std::string& l = lines[i];
    const int flag = l[28] - '0';
    const int n = std::stoi(l.substr(29, 3));
    if (flag >= 2 && flag <= 5) {
      ++r.event_epochs;
      i += 1 + static_cast<std::size_t>(n);
      continue;
    }
    std::vector<std::string> sats;
    std::string list = l;
    for (int k = 0; k < n; ++k) {
      if (k > 0 && k % 12 == 0) list = lines[++i];
      std::string id = list.substr(32 + 3 * static_cast<std::size_t>(k % 12), 3);
      if (id[0] == ' ') id[0] = 'G';
      if (id[1] == ' ') id[1] = '0';
      sats.push_back(id);
    }
    ++i;
    for (int k = 0; k < n; ++k) {
      for (std::size_t j = 0; j < per_sat; ++j, ++i) {
        const std::string& rec = lines[i];
        for (std::size_t f = 0; f < 5 && 5 * j + f < codes.size(); ++f) {
          if (16 * f < rec.size()) add_field(r, 'G', codes[5 * j + f], rec.substr(16 * f, 16));
        }
      }
    }
    r.epoch_sats.push_back(sats);
  }
  return r;
}

struct Reading {
  ObsHeader header;
  ObsReadStats stats;
  NaiveReading library;  // what the reader delivered, in the same form
};

Reading read_with_library(const std::string& path) {
  RinexObsReader reader = RinexObsReader::open(path);
  Reading out;
  ObsEpoch e;
  while (reader.next(e)) {
    if (!e.has_observations()) {
      ++out.library.event_epochs;
      continue;
    }
    std::vector<std::string> sats;
    for (const auto& s : e.satellites) {
      sats.push_back(to_string(s.sat));
      const auto& codes = reader.header().codes_of(s.sat.system);
      for (std::size_t k = 0; k < s.count; ++k) {
        const ObsValue& v = e.values[s.first + k];
        if (v.present()) {
          auto& [n, sum] = out.library.per_code[{system_letter(s.sat.system), codes[k].text}];
          ++n;
          sum += v.value;
        }
        out.library.lli_sum += v.lli;
      }
    }
    out.library.epoch_sats.push_back(sats);
  }
  out.header = reader.header();
  out.stats = reader.stats();
  return out;
}

std::vector<std::string> code_texts(const ObsHeader& h, System s) {
  std::vector<std::string> out;
  for (const auto& c : h.codes_of(s)) out.push_back(c.text);
  return out;
}

void expect_same_reading(const NaiveReading& lib, const NaiveReading& ref) {
  ASSERT_EQ(lib.epoch_sats.size(), ref.epoch_sats.size());
  for (std::size_t i = 0; i < ref.epoch_sats.size(); ++i) EXPECT_EQ(lib.epoch_sats[i], ref.epoch_sats[i]) << "epoch " << i;
  ASSERT_EQ(lib.per_code.size(), ref.per_code.size());
  for (const auto& [key, value] : ref.per_code) {
    const auto it = lib.per_code.find(key);
    ASSERT_NE(it, lib.per_code.end()) << key.first << key.second;
    EXPECT_EQ(it->second.first, value.first) << key.first << key.second;
    // Sums of up to 10^4 values of 10^8: the two readings round each value identically.
    EXPECT_DOUBLE_EQ(it->second.second, value.second) << key.first << key.second;
  }
  EXPECT_EQ(lib.lli_sum, ref.lli_sum);
  EXPECT_EQ(lib.event_epochs, ref.event_epochs);
}

const std::map<char, std::vector<std::string>> kMosaicTypes = {
    {'G', {"X1", "C1C", "L1C", "D1C", "S1C", "C2W", "L2W", "D2W", "S2W", "C2L", "L2L", "D2L", "S2L", "C5Q", "L5Q", "D5Q", "S5Q"}},
    {'E', {"X1", "C1C", "L1C", "D1C", "S1C", "C5Q", "L5Q", "D5Q", "S5Q", "C7Q", "L7Q", "D7Q", "S7Q"}},
    {'R', {"X1", "C1C", "L1C", "D1C", "S1C", "C2C", "L2C", "D2C", "S2C"}},
    {'C', {"X1", "C2I", "L2I", "D2I", "S2I", "C7I", "L7I", "D7I", "S7I", "C6I", "L6I", "D6I", "S6I"}},
    {'J', {"X1", "C1C", "L1C", "D1C", "S1C", "C2L", "L2L", "D2L", "S2L", "C5Q", "L5Q", "D5Q", "S5Q"}},
};

struct MosaicFacts {
  const char* file;
  std::size_t satellite_records;  // sum over epochs of the epoch lines' counts
  std::size_t values;             // non-blank observation fields
  std::size_t satellites;         // distinct satellites
};

class MosaicObs : public ::testing::TestWithParam<MosaicFacts> {};

TEST_P(MosaicObs, ReadCompletely) {
  const MosaicFacts f = GetParam();
  const std::string path = shared_path(std::string("data/gnss-real/mosaic-x5-1m-static/") + f.file);
  const Reading r = read_with_library(path);
  // Header: the signal lists of README.md (GPS L1C/L2W/L2L/L5Q, Galileo E1C/E5aQ/E5bQ, GLONASS
  // G1C/G2C, BeiDou B1I/B2I/B3I, QZSS), the receiver and the time span.
  EXPECT_DOUBLE_EQ(r.header.version, 3.04);
  EXPECT_EQ(r.header.receiver_type, "SEPT MOSAIC-X5");
  for (const auto& [letter, codes] : kMosaicTypes) {
    System s;
    ASSERT_TRUE(system_from_letter(letter, s));
    EXPECT_EQ(code_texts(r.header, s), codes) << letter;
  }
  EXPECT_TRUE(r.header.codes_of(System::sbas).empty());
  EXPECT_DOUBLE_EQ(r.header.interval_s, 1.0);
  ASSERT_TRUE(r.header.first_obs && r.header.last_obs);
  EXPECT_EQ(format_iso(*r.header.first_obs, 0), "2024-06-24T08:20:00");
  EXPECT_EQ(format_iso(*r.header.last_obs, 0), "2024-06-24T08:25:00");
  EXPECT_EQ(r.header.glonass_frequency[1], 1);
  EXPECT_EQ(r.header.glonass_frequency[24], 2);
  EXPECT_EQ(r.header.signal_strength_unit, "DBHZ");
  // Data: 301 epochs at 1 Hz, nothing rejected, every value as the naive reading finds it.
  EXPECT_EQ(r.stats.observation_epochs, 301u);
  EXPECT_EQ(r.stats.event_epochs, 0u);
  EXPECT_EQ(r.stats.satellite_records, f.satellite_records);
  EXPECT_EQ(r.stats.report.rejected.total(), 0u);
  EXPECT_FALSE(r.stats.truncated_last_epoch);
  const NaiveReading ref = naive_v3(file_lines(path), kMosaicTypes);
  expect_same_reading(r.library, ref);
  std::size_t values = 0;
  for (const auto& [key, v] : r.library.per_code) values += v.first;
  EXPECT_EQ(values, f.values);
  std::set<std::string> distinct;
  for (const auto& e : r.library.epoch_sats) distinct.insert(e.begin(), e.end());
  EXPECT_EQ(distinct.size(), f.satellites);
}

// Facts counted with a separate script over the files (awk/python, once).
INSTANTIATE_TEST_SUITE_P(RealFiles, MosaicObs,
                         ::testing::Values(MosaicFacts{"base.obs", 17051, 192442, 57},
                                           MosaicFacts{"rover.obs", 17103, 197171, 58}));

TEST(MosaicObs, FirstEpochSatellites) {
  RinexObsReader r = RinexObsReader::open(shared_path("data/gnss-real/mosaic-x5-1m-static/base.obs"));
  ObsEpoch e;
  ASSERT_TRUE(r.next(e));
  std::string sats;
  for (const auto& s : e.satellites) sats += to_string(s.sat) + " ";
  EXPECT_EQ(sats,
            "C01 C02 C03 C04 C05 C06 C07 C08 C10 C13 C16 C23 C24 C25 C27 C28 C30 C32 C33 C38 C39 C40 C41 C59 C60 "
            "E04 E09 E10 E11 E12 E19 E21 E27 E33 G05 G07 G11 G13 G14 G15 G18 G20 G22 G24 G29 G30 J03 J07 "
            "R01 R02 R03 R11 R12 R13 R17 R18 R24 ");
  // C01's first line, as printed in the file: C2I 36689218.704, SSI 7; L2I 191050392.041, LLI 0, SSI 7.
  const int c2i = r.header().code_index(System::beidou, "C2I");
  const int l2i = r.header().code_index(System::beidou, "L2I");
  EXPECT_DOUBLE_EQ(e.value(e.satellites[0], c2i)->value, 36689218.704);
  EXPECT_EQ(e.value(e.satellites[0], c2i)->ssi, 7);
  EXPECT_DOUBLE_EQ(e.value(e.satellites[0], l2i)->value, 191050392.041);
  // C07 has no L7I phase in the first epoch (blank field).
  EXPECT_FALSE(e.value(e.satellites[6], r.header().code_index(System::beidou, "L7I"))->present());
}

TEST(MosaicObs, FileAndMemoryReadAlike) {
  // The file is 3.4 MB: streamed in 1 MiB chunks it crosses chunk boundaries mid-line.
  const std::string path = shared_path("data/gnss-real/mosaic-x5-1m-static/rover.obs");
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  RinexObsReader from_file = RinexObsReader::open(path);
  RinexObsReader from_memory(text, path);
  ObsEpoch a, b;
  std::size_t n = 0;
  while (from_file.next(a)) {
    ASSERT_TRUE(from_memory.next(b));
    ASSERT_EQ(a.time, b.time);
    ASSERT_EQ(a.satellites.size(), b.satellites.size());
    ASSERT_EQ(a.values.size(), b.values.size());
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      ASSERT_TRUE((a.values[i].value == b.values[i].value) || (!a.values[i].present() && !b.values[i].present()));
      ASSERT_EQ(a.values[i].lli, b.values[i].lli);
      ASSERT_EQ(a.values[i].ssi, b.values[i].ssi);
    }
    ++n;
  }
  EXPECT_FALSE(from_memory.next(b));
  EXPECT_EQ(n, 301u);
  EXPECT_EQ(from_file.stats().lines, from_memory.stats().lines);
}

struct GeonetFacts {
  const char* file;
  const char* marker;
  std::size_t event_epochs;       // flag-4 records: the files' splice comments
  std::size_t satellite_records;
  int max_satellites;
};

class GeonetObs : public ::testing::TestWithParam<GeonetFacts> {};

TEST_P(GeonetObs, ReadCompletely) {
  const GeonetFacts f = GetParam();
  const std::string path = shared_path(std::string("data/gnss-real/geonet-0759-3040-3km/") + f.file);
  const Reading r = read_with_library(path);
  EXPECT_DOUBLE_EQ(r.header.version, 2.10);
  EXPECT_EQ(r.header.marker_name, f.marker);
  EXPECT_EQ(r.header.receiver_type, "TRIMBLE 5700");
  EXPECT_EQ(r.header.antenna_type, "TRM29659.00");
  const std::vector<std::string> codes = {"L1", "C1", "L2", "P2"};
  EXPECT_EQ(code_texts(r.header, System::gps), codes);
  EXPECT_DOUBLE_EQ(r.header.interval_s, 30.0);
  // 00:00:00 to 00:59:30 every 30 s: 120 epochs; plus the event records.
  EXPECT_EQ(r.stats.observation_epochs, 120u);
  EXPECT_EQ(r.stats.event_epochs, f.event_epochs);
  EXPECT_EQ(r.stats.satellite_records, f.satellite_records);
  EXPECT_EQ(r.stats.report.rejected.total(), 0u);
  EXPECT_EQ(r.stats.lines, file_lines(path).size());
  int max_sats = 0;
  for (const auto& e : r.library.epoch_sats) max_sats = std::max(max_sats, static_cast<int>(e.size()));
  EXPECT_EQ(max_sats, f.max_satellites);
  expect_same_reading(r.library, naive_v2(file_lines(path), codes));
}

INSTANTIATE_TEST_SUITE_P(RealFiles, GeonetObs,
                         ::testing::Values(GeonetFacts{"07590920.05o", "0759", 3, 948, 9},
                                           GeonetFacts{"30400920.05o", "3040", 1, 1039, 10}));

TEST(GeonetObs, EpochTimesAreTheReceiversTimeTags) {
  // The receiver's clock steps by milliseconds: "0 48  0.0040000" is 4 ms after the minute.
  RinexObsReader r = RinexObsReader::open(shared_path("data/gnss-real/geonet-0759-3040-3km/07590920.05o"));
  ObsEpoch e;
  bool found = false;
  while (r.next(e)) {
    if (e.has_observations() && e.line == 857) {
      EXPECT_EQ(format_iso(e.time, 4), "2005-04-02T00:48:00.0040");
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace attcal::gnss
