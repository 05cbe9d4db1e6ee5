// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// GPST - UTC from a leap-second table kept as data (data/leap_seconds.txt, compiled in).
/// UTC = GPST - (GPST - UTC); 18 s since 2017-01-01.

#include <string>
#include <string_view>
#include <vector>

#include "attcal/time/time.hpp"

namespace attcal {

class LeapSecondTable {
 public:
  struct Entry {
    Time utc_effective;     ///< UTC instant (scale utc) from which the value holds
    int gpst_minus_utc_s;   ///< GPST - UTC in whole seconds
  };

  /// Parses the text form of data/leap_seconds.txt: '#' comments, then lines
  /// "YYYY-MM-DD <seconds>", in increasing date order. Throws InputError naming source and line.
  static LeapSecondTable parse(std::string_view text, const std::string& source);

  /// The table compiled into attcal from data/leap_seconds.txt.
  static const LeapSecondTable& builtin();

  /// GPST - UTC (s) at a time on either scale; 0 before the first entry.
  int gpst_minus_utc_s(const Time& t) const;

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

/// The same instant on GPST. Identity for a GPST time.
Time to_gpst(const Time& t, const LeapSecondTable& table = LeapSecondTable::builtin());
/// The same instant on UTC. Identity for a UTC time.
Time to_utc(const Time& t, const LeapSecondTable& table = LeapSecondTable::builtin());

}  // namespace attcal
