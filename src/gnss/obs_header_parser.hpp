// SPDX-License-Identifier: MIT
#pragma once
// The labelled records of a RINEX observation header, one line at a time (continuation lines
// of the type lists and GLONASS slots included). Used for the header and for the header
// records that follow event epochs (flags 2..5), which update it.

#include <cstddef>
#include <string>
#include <string_view>

#include "attcal/gnss/observation.hpp"
#include "attcal/gnss/read_report.hpp"

namespace attcal::gnss::detail {

class ObsHeaderParser {
 public:
  ObsHeaderParser(ObsHeader& header, const std::string& source) : h_(header), source_(source) {}

  /// The first line: RINEX VERSION / TYPE. Throws InputError unless an observation file of
  /// version 2 or 3.
  void first_line(std::string_view line, std::size_t number);
  /// A header line after the first. Returns true at END OF HEADER. Throws InputError for a
  /// record that makes the data unreadable (type lists); other malformed records go to
  /// `report`. In `in_data` mode (event records) every error goes to `report`.
  bool line(std::string_view line, std::size_t number, ReadReport& report, bool in_data);
  /// After END OF HEADER: throws InputError when no system has observation types.
  void finish(std::size_t number) const;

 private:
  void fail(std::size_t number, const std::string& what, ReadReport& report, bool in_data) const;
  void count_other(std::string_view label);
  bool obs_types_v3(std::string_view line, bool continuation);
  bool obs_types_v2(std::string_view line, bool continuation);
  bool glonass_slots(std::string_view line, bool continuation);

  ObsHeader& h_;
  const std::string& source_;
  // Continuation state of the multi-line records.
  System types_system_ = System::gps;
  int types_expected_ = 0;  // codes still to come in a type list
  int slots_expected_ = 0;  // GLONASS slots still to come
};

}  // namespace attcal::gnss::detail
