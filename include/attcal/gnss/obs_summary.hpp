// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What an observation file holds, read once to its end: systems, satellites and signals with
/// their value counts, the time span and interval, gaps, flagged cycle slips and events, and the
/// reader's accounting.
///
/// Interval: the header's INTERVAL, else the most frequent spacing of consecutive observation
/// epochs. A gap is a spacing above 1.5 intervals. Slips flagged: phase values whose LLI has
/// bit 0 set (lost lock since the previous epoch), the satellite records of flag-6 epochs, and
/// the power-failure epochs (flag 1).

#include <array>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "attcal/gnss/rinex_obs_reader.hpp"

namespace attcal::gnss {

struct SignalSummary {
  std::string code;
  std::size_t values = 0;        ///< non-blank values
  std::size_t lli_slips = 0;     ///< values with LLI bit 0 (phase types)
};

struct SystemSummary {
  std::set<int> satellites;  ///< PRNs / slots seen
  std::size_t records = 0;   ///< satellite records in observation epochs
  std::vector<SignalSummary> signals;  ///< in the header's order
};

struct Gap {
  Time from, to;  ///< the observation epochs on either side, GPST
};

struct ObsSummary {
  ObsHeader header;  ///< as it stands at the end (event records applied)
  ObsReadStats stats;
  std::optional<Time> first, last;  ///< first and last observation epoch
  double interval_s = 0.0;          ///< header INTERVAL, else the most frequent spacing
  bool interval_from_header = false;
  std::vector<Gap> gaps;            ///< every gap
  std::size_t min_satellites = 0, max_satellites = 0;  ///< per observation epoch
  std::size_t lli_slips = 0;        ///< phase values with LLI bit 0
  std::size_t slip_records = 0;     ///< satellite records of flag-6 epochs
  std::array<SystemSummary, kSystemCount> systems;
};

/// Reads `reader` to its end.
ObsSummary summarize_observations(RinexObsReader& reader);

}  // namespace attcal::gnss
