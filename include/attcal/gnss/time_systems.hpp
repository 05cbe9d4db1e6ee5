// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The GNSS time systems on attcal's Time (time/time.hpp), which is GPST or UTC. Every instant
/// in the gnss module is a GPST Time; the others are converted on reading:
///   GPST              as is; QZSST and NavIC time are steered to GPST and read as GPST.
///   GST (Galileo)     the same epoch and week count as GPST [GAL 5.1.2]; the difference GGTO
///                     (a few ns, broadcast) is left to the per-system receiver clock.
///   BDT (BeiDou)      GPST - 14 s, week 0 = GPS week 1356 [BDS 4]; the residual BDT-GPST
///                     offset (ns) also goes to the BeiDou receiver clock.
///   GLONASS time      UTC(SU) + 3 h [GLO 3.3]. RINEX writes GLONASS epochs (navigation toc,
///                     time system "GLO") on UTC, converted with the leap-second table.
///   UTC               through the leap-second table (time/leap_seconds.hpp).

#include <string_view>

#include "attcal/time/time.hpp"

namespace attcal::gnss {

/// RINEX 3 time-system identifiers [RNX]: GPS, GLO (UTC), GAL, QZS, BDT, IRN.
enum class TimeSystem { gps, glonass_utc, galileo, qzss, beidou, navic };

/// Parses "GPS", "GLO", "GAL", "QZS", "BDT", "IRN" (trailing blanks ignored); false otherwise.
bool parse_time_system(std::string_view text, TimeSystem& out);
/// The RINEX identifier.
std::string_view to_string(TimeSystem ts);

/// The GPST instant of a calendar date and time read on the given time system.
Time gpst_from_calendar(const CalendarTime& c, TimeSystem ts);

/// The GPST instant of a GPS week (continuous, no rollover) and seconds of week.
Time gpst_from_gps_week(int week, double seconds_of_week);
/// The GPST instant of a BDT week and seconds of BDT week.
Time gpst_from_bdt_week(int bdt_week, double seconds_of_week);

/// GPS week and seconds of week of a GPST instant.
struct WeekSeconds {
  int week = 0;
  double seconds = 0.0;  ///< [0, 604800)
};
WeekSeconds gps_week_seconds(const Time& gpst);
/// BDT week and seconds of BDT week of a GPST instant.
WeekSeconds bdt_week_seconds(const Time& gpst);

}  // namespace attcal::gnss
