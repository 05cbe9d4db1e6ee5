// SPDX-License-Identifier: MIT
// RINEX observation readers on texts built column by column from the format's definition:
// values, LLI and SSI, every epoch flag, and each kind of malformed record.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "attcal/core/error.hpp"
#include "attcal/gnss/rinex_obs_reader.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::epoch_line_v2;
using testing::epoch_line_v3;
using testing::header_line;
using testing::header_v2;
using testing::header_v3;
using testing::obs_field;

std::vector<ObsEpoch> read_all(RinexObsReader& r) {
  std::vector<ObsEpoch> out;
  ObsEpoch e;
  while (r.next(e)) out.push_back(e);
  return out;
}

TEST(RinexObs3, ValuesLliSsiAndBlanks) {
  const std::string text = header_v3() + epoch_line_v3(2024, 6, 24, 8, 20, 0.5, 0, 2, "-0.000123456789") +
                           "G05" + obs_field(20000000.123, ' ', '7') + obs_field(105000000.125, '1', '6') +
                           obs_field(0, ' ', ' ', true) + obs_field(45.25) + "\n" +
                           "R01" + obs_field(-21000000.5, '4', ' ') + "\n";  // L1C dropped: trailing blanks
  RinexObsReader r(text, "mem.obs");
  EXPECT_DOUBLE_EQ(r.header().version, 3.04);
  EXPECT_EQ(r.header().marker_name, "TEST");
  ASSERT_EQ(r.header().codes_of(System::gps).size(), 4u);
  EXPECT_EQ(r.header().codes_of(System::gps)[1].text, "L1C");
  EXPECT_EQ(r.header().codes_of(System::gps)[1].type, 'L');
  EXPECT_EQ(r.header().codes_of(System::gps)[1].band, '1');
  EXPECT_EQ(r.header().codes_of(System::gps)[1].attribute, 'C');
  ObsEpoch e;
  ASSERT_TRUE(r.next(e));
  EXPECT_EQ(format_iso(e.time, 3), "2024-06-24T08:20:00.500");
  EXPECT_EQ(e.flag, EpochFlag::ok);
  EXPECT_DOUBLE_EQ(e.receiver_clock_offset_s, -0.000123456789);
  ASSERT_EQ(e.satellites.size(), 2u);
  const auto& g = e.satellites[0];
  EXPECT_EQ(to_string(g.sat), "G05");
  EXPECT_EQ(g.line, 8u);
  EXPECT_DOUBLE_EQ(e.value(g, 0)->value, 20000000.123);
  EXPECT_EQ(e.value(g, 0)->ssi, 7);
  EXPECT_EQ(e.value(g, 0)->lli, 0);
  EXPECT_DOUBLE_EQ(e.value(g, 1)->value, 105000000.125);
  EXPECT_EQ(e.value(g, 1)->lli, 1);
  EXPECT_FALSE(e.value(g, 2)->present());
  EXPECT_DOUBLE_EQ(e.value(g, 3)->value, 45.25);
  const auto& glo = e.satellites[1];
  EXPECT_DOUBLE_EQ(e.value(glo, 0)->value, -21000000.5);
  EXPECT_EQ(e.value(glo, 0)->lli, 4);
  EXPECT_FALSE(e.value(glo, 1)->present());
  EXPECT_EQ(e.value(glo, 2), nullptr);  // GLONASS has two types
  EXPECT_FALSE(r.next(e));
  EXPECT_EQ(r.stats().observation_epochs, 1u);
  EXPECT_EQ(r.stats().report.rejected.total(), 0u);
}

TEST(RinexObs3, EpochFlagsAsTheFormatSays) {
  const std::string g = "G05" + obs_field(20000000.0) + "\n";
  const std::string text =
      header_v3() +
      epoch_line_v3(2024, 6, 24, 8, 20, 0, 1, 1) + g +                    // power failure, with data
      epoch_line_v3(2024, 6, 24, 8, 20, 1, 2, 0) +                        // start moving antenna
      epoch_line_v3(2024, 6, 24, 8, 20, 2, 3, 2) +                        // new site, 2 records
      header_line("SITE2", "MARKER NAME") + header_line(" 1.0 2.0 3.0", "COMMENT") +
      ">" + std::string(30, ' ') + "4  2\n" +                                // header records, blank epoch
      header_line("G    2 C1C S1C", "SYS / # / OBS TYPES") + header_line("new types", "COMMENT") +
      epoch_line_v3(2024, 6, 24, 8, 20, 3, 5, 0) +                        // external event
      epoch_line_v3(2024, 6, 24, 8, 20, 4, 0, 1) + "G05" + obs_field(1.0) + obs_field(40.0) + "\n" +
      epoch_line_v3(2024, 6, 24, 8, 20, 5, 6, 1) + "G05" + obs_field(0, ' ', ' ', true) + obs_field(1.0) + "\n";
  RinexObsReader r(text, "flags.obs");
  const auto epochs = read_all(r);
  ASSERT_EQ(epochs.size(), 7u);
  EXPECT_EQ(epochs[0].flag, EpochFlag::power_failure);
  EXPECT_TRUE(epochs[0].has_observations());
  EXPECT_EQ(epochs[0].satellites.size(), 1u);
  EXPECT_EQ(epochs[1].flag, EpochFlag::moving_antenna);
  EXPECT_FALSE(epochs[1].has_observations());
  EXPECT_EQ(epochs[2].flag, EpochFlag::new_site);
  ASSERT_EQ(epochs[2].header_records.size(), 2u);
  EXPECT_EQ(epochs[3].flag, EpochFlag::header_info);
  EXPECT_FALSE(epochs[3].has_time);
  EXPECT_EQ(epochs[4].flag, EpochFlag::external_event);
  EXPECT_EQ(format_iso(epochs[4].time, 0), "2024-06-24T08:20:03");
  // The new GPS type list applies from the header records on.
  EXPECT_EQ(r.header().marker_name, "SITE2");
  ASSERT_EQ(r.header().codes_of(System::gps).size(), 2u);
  EXPECT_EQ(epochs[5].satellites[0].count, 2u);
  EXPECT_DOUBLE_EQ(epochs[5].values[1].value, 40.0);
  EXPECT_EQ(epochs[5].flag, EpochFlag::ok);
  // Flag 6: cycle-slip records in the observation layout, kept apart from observations.
  EXPECT_EQ(epochs[6].flag, EpochFlag::cycle_slip);
  EXPECT_EQ(r.stats().cycle_slip_epochs, 1u);
  EXPECT_EQ(r.stats().observation_epochs, 2u);
  EXPECT_EQ(r.stats().power_failure_epochs, 1u);
  EXPECT_EQ(r.stats().event_epochs, 4u);
  EXPECT_EQ(r.stats().report.rejected.total(), 0u);
}

TEST(RinexObs3, CycleSlipRecords) {
  const std::string text = header_v3() + epoch_line_v3(2024, 6, 24, 8, 20, 5, 6, 1) + "G05" +
                           obs_field(0, ' ', ' ', true) + obs_field(1.0) + "\n";
  RinexObsReader r(text, "slip.obs");
  ObsEpoch e;
  ASSERT_TRUE(r.next(e));
  EXPECT_EQ(e.flag, EpochFlag::cycle_slip);
  EXPECT_FALSE(e.has_observations());
  EXPECT_DOUBLE_EQ(e.value(e.satellites[0], 1)->value, 1.0);
  EXPECT_EQ(r.stats().cycle_slip_epochs, 1u);
}

TEST(RinexObs3, MalformedRecordsAreSkippedCountedAndNamed) {
  const std::string good = "G05" + obs_field(20000000.0) + "\n";
  const std::string text =
      header_v3() +                                        // lines 1-6
      epoch_line_v3(2024, 6, 24, 8, 20, 0, 0, 3) + good +  // 7, 8
      "G07" + "  2000x000.000" + "\n" +                    // 9: bad value
      "X01" + obs_field(1.0) + "\n" +                      // 10: unknown system
      "> 2024 13 24 08 20  1.0000000  0  1\n" + good +     // 11: month 13; 12 skipped with it
      epoch_line_v3(2024, 6, 24, 8, 20, 2, 0, 2) + good +  // 13: 2 announced, 1 follows (14)
      epoch_line_v3(2024, 6, 24, 8, 20, 3, 0, 1) + good +  // 15, 16
      "\n" +                                               // 17: blank
      "garbage\n" +                                        // 18: outside an epoch
      epoch_line_v3(2024, 6, 24, 8, 20, 4, 0, 2) + good;   // 19, 20: truncated last epoch
  RinexObsReader r(text, "bad.obs");
  const auto epochs = read_all(r);
  ASSERT_EQ(epochs.size(), 2u);
  EXPECT_EQ(epochs[0].satellites.size(), 1u);  // G07 and X01 skipped, the epoch kept
  EXPECT_EQ(format_iso(epochs[1].time, 0), "2024-06-24T08:20:03");
  const ReadReport& rep = r.stats().report;
  EXPECT_EQ(rep.rejected.count("malformed observation"), 1u);
  EXPECT_EQ(rep.rejected.count("malformed satellite record"), 1u);
  EXPECT_EQ(rep.rejected.count("malformed epoch line"), 1u);
  EXPECT_EQ(rep.rejected.count("line outside an epoch"), 1u);
  EXPECT_EQ(rep.rejected.count("missing satellite records"), 1u);
  EXPECT_EQ(rep.rejected.count("blank line"), 1u);
  EXPECT_EQ(rep.rejected.count("truncated last epoch"), 1u);
  EXPECT_EQ(rep.rejected.total(), 7u);
  EXPECT_TRUE(r.stats().truncated_last_epoch);
  EXPECT_EQ(rep.rejected.reasons().at("malformed observation").examples.at(0), 9u);
  EXPECT_EQ(rep.rejected.reasons().at("malformed satellite record").examples.at(0), 10u);
  EXPECT_EQ(rep.rejected.reasons().at("malformed epoch line").examples.at(0), 11u);
  EXPECT_EQ(rep.rejected.reasons().at("missing satellite records").examples.at(0), 13u);
  EXPECT_EQ(rep.rejected.reasons().at("blank line").examples.at(0), 17u);
  EXPECT_EQ(rep.rejected.reasons().at("line outside an epoch").examples.at(0), 18u);
  EXPECT_EQ(rep.rejected.reasons().at("truncated last epoch").examples.at(0), 19u);
  EXPECT_EQ(rep.skipped_lines, 1u);  // the record of the month-13 epoch
  ASSERT_FALSE(rep.messages.empty());
  EXPECT_EQ(rep.messages[0], "bad.obs:9: malformed observation: G07: value '2000x000.000' at column 4");
}

TEST(RinexObs3, LastLineWithoutLineEndIsACutEpoch) {
  // A file cut in the middle of its last line: "G05  20000000.1" reads like a short record,
  // but without its line end the epoch cannot be known whole.
  const std::string good = "G05" + obs_field(20000000.0) + "\n";
  const std::string text = header_v3() + epoch_line_v3(2024, 6, 24, 8, 20, 0, 0, 1) + good +
                           epoch_line_v3(2024, 6, 24, 8, 20, 1, 0, 1) + "G05  20000000.1";
  RinexObsReader r(text, "cut.obs");
  const auto epochs = read_all(r);
  ASSERT_EQ(epochs.size(), 1u);
  EXPECT_TRUE(r.stats().truncated_last_epoch);
  EXPECT_EQ(r.stats().report.rejected.reasons().at("truncated last epoch").examples.at(0), 9u);
}

// The bytes read, for a progress display: the header's once it is read, every byte of the text
// at the end, LF and CRLF line ends and a last line without one (a cut epoch) alike.
TEST(RinexObs3, BytesReadCountEveryByte) {
  const std::string header = header_v3();
  const std::string text = header + epoch_line_v3(2024, 6, 24, 8, 20, 0, 0, 1) + "G05" + obs_field(20000000.0) +
                           "\r\n" + epoch_line_v3(2024, 6, 24, 8, 20, 1, 0, 1) + "G05" + obs_field(20000001.0);
  RinexObsReader r(text, "bytes.obs");
  EXPECT_EQ(r.bytes_read(), header.size());
  EXPECT_EQ(read_all(r).size(), 1u);
  EXPECT_TRUE(r.stats().truncated_last_epoch);
  EXPECT_EQ(r.bytes_read(), text.size());
}

TEST(RinexObs3, HeaderErrorsNameFileAndLine) {
  auto message = [](const std::string& text) {
    try {
      RinexObsReader r(text, "h.obs");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("hello\n"), "h.obs:1: not a RINEX file: the first line is not RINEX VERSION / TYPE");
  EXPECT_EQ(message(header_line("     3.04           N: GNSS NAV DATA    M: MIXED", "RINEX VERSION / TYPE")),
            "h.obs:1: not an observation file (file type 'N')");
  EXPECT_EQ(message(header_line("     4.00           OBSERVATION DATA    M", "RINEX VERSION / TYPE")),
            "h.obs:1: RINEX version '4.00' is not 2.xx or 3.xx");
  EXPECT_EQ(message(header_line("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE") +
                    header_line("G    4 C1C L1C D1C S1C", "SYS / # / OBS TYPES")),
            "h.obs:2: the file ends before END OF HEADER");
  EXPECT_EQ(message(header_line("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE") +
                    header_line("", "END OF HEADER")),
            "h.obs:2: the header declares no observation types");
  EXPECT_EQ(message(header_line("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE") +
                    header_line("G    4 C1C L1C Q1C S1C", "SYS / # / OBS TYPES")),
            "h.obs:2: malformed observation type list 'G    4 C1C L1C Q1C S1C'");
  EXPECT_EQ(message(header_line("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE") +
                    header_line("G   15 C1C L1C D1C S1C C2W L2W D2W S2W C2L L2L D2L S2L C5Q", "SYS / # / OBS TYPES") +
                    header_line("", "END OF HEADER")),
            "h.obs:3: observation type list ends 2 codes early");
}

TEST(RinexObs2, ContinuationLinesBlankSystemAndEvents) {
  const std::vector<std::string> types = {"L1", "C1", "L2", "P2", "D1", "S1"};  // two lines per satellite
  std::vector<std::string> sats;
  for (int prn = 1; prn <= 14; ++prn) {
    char id[4];
    std::snprintf(id, sizeof id, "%c%2d", prn == 3 ? 'R' : (prn % 2 ? ' ' : 'G'), prn);
    sats.push_back(id);
  }
  std::string text = header_v2(types) + epoch_line_v2(5, 4, 2, 0, 0, 30.0, 0, sats);
  for (int prn = 1; prn <= 14; ++prn) {
    text += obs_field(1e8 + prn, '1', '5') + obs_field(2e7 + prn) + obs_field(0, ' ', ' ', true) + obs_field(2e7 + prn + 0.5) +
            obs_field(-1000.0 - prn) + "\n";
    text += obs_field(40.0 + prn) + "\n";
  }
  text += "                            4  2\n" + header_line("     2    C1    S1", "# / TYPES OF OBSERV") +
          header_line("types changed", "COMMENT");
  text += epoch_line_v2(5, 4, 2, 0, 1, 0.0, 0, {"G01"}) + obs_field(2.0e7) + obs_field(41.0) + "\n";
  RinexObsReader r(text, "mem.05o");
  // The header's types before the event redefines them.
  ASSERT_EQ(r.header().codes_of(System::gps).size(), types.size());
  EXPECT_EQ(r.header().codes_of(System::gps)[3].type, 'C');  // P2: a pseudorange
  EXPECT_EQ(r.header().codes_of(System::gps)[3].attribute, 'P');
  const auto epochs = read_all(r);
  ASSERT_EQ(epochs.size(), 3u);
  const ObsEpoch& e = epochs[0];
  EXPECT_EQ(format_iso(e.time, 0), "2005-04-02T00:00:30");
  ASSERT_EQ(e.satellites.size(), 14u);
  EXPECT_EQ(to_string(e.satellites[0].sat), "G01");  // blank system letter: GPS
  EXPECT_EQ(to_string(e.satellites[2].sat), "R03");
  EXPECT_EQ(to_string(e.satellites[13].sat), "G14");  // from the continuation line
  const auto& s14 = e.satellites[13];
  EXPECT_DOUBLE_EQ(e.value(s14, 0)->value, 1e8 + 14);
  EXPECT_EQ(e.value(s14, 0)->lli, 1);
  EXPECT_EQ(e.value(s14, 0)->ssi, 5);
  EXPECT_FALSE(e.value(s14, 2)->present());
  EXPECT_DOUBLE_EQ(e.value(s14, 3)->value, 2e7 + 14.5);
  EXPECT_DOUBLE_EQ(e.value(s14, 5)->value, 54.0);  // the second line of the record
  EXPECT_EQ(epochs[1].flag, EpochFlag::header_info);
  EXPECT_FALSE(epochs[1].has_time);
  ASSERT_EQ(r.header().codes_of(System::gps).size(), 2u);  // redefined by the event
  EXPECT_DOUBLE_EQ(epochs[2].values[1].value, 41.0);
  EXPECT_EQ(r.stats().report.rejected.total(), 0u);
}

TEST(RinexObs2, MalformedAndTruncated) {
  const std::vector<std::string> types = {"C1", "L1"};
  const std::string rec = obs_field(2.0e7) + obs_field(1.0e8) + "\n";
  const std::string text = header_v2(types) +
                           epoch_line_v2(5, 4, 2, 0, 0, 0.0, 0, {"G01", "G02"}) + rec +
                           "   2.0e7x          \n" +                              // line 7: bad value, G02 skipped
                           " 05  4  2  0  0 3x.0000000  0  1G01\n" + rec +        // line 8: bad seconds
                           epoch_line_v2(5, 4, 2, 0, 1, 0.0, 0, {"G01"}) + rec +  // resynchronised here
                           epoch_line_v2(5, 4, 2, 0, 1, 30.0, 0, {"G01", "G02"}) + rec;  // truncated
  RinexObsReader r(text, "bad.05o");
  const auto epochs = read_all(r);
  ASSERT_EQ(epochs.size(), 2u);
  EXPECT_EQ(epochs[0].satellites.size(), 1u);
  EXPECT_EQ(format_iso(epochs[1].time, 0), "2005-04-02T00:01:00");
  const ReadReport& rep = r.stats().report;
  EXPECT_EQ(rep.rejected.count("malformed observation"), 1u);
  EXPECT_EQ(rep.rejected.reasons().at("malformed observation").examples.at(0), 7u);
  EXPECT_EQ(rep.rejected.count("malformed epoch line"), 1u);
  EXPECT_EQ(rep.rejected.reasons().at("malformed epoch line").examples.at(0), 8u);
  EXPECT_EQ(rep.skipped_lines, 1u);
  EXPECT_EQ(rep.rejected.count("truncated last epoch"), 1u);
  EXPECT_TRUE(r.stats().truncated_last_epoch);
}

}  // namespace
}  // namespace attcal::gnss
