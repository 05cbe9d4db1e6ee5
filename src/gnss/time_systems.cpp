// SPDX-License-Identifier: MIT
#include "attcal/gnss/time_systems.hpp"

#include <cassert>
#include <cstdint>

#include "attcal/gnss/constants.hpp"
#include "attcal/time/leap_seconds.hpp"

namespace attcal::gnss {
namespace {

constexpr std::int64_t kNsPerWeek = 7 * Time::kNsPerDay;
constexpr std::int64_t kBdtMinusGpstNs =
    static_cast<std::int64_t>(constants::kBdtMinusGpstSeconds) * Time::kNsPerSecond;

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

WeekSeconds split_week(std::int64_t ns) {
  const std::int64_t week = floor_div(ns, kNsPerWeek);
  return {static_cast<int>(week), static_cast<double>(ns - week * kNsPerWeek) * 1e-9};
}

}  // namespace

bool parse_time_system(std::string_view text, TimeSystem& out) {
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  if (text == "GPS") out = TimeSystem::gps;
  else if (text == "GLO") out = TimeSystem::glonass_utc;
  else if (text == "GAL") out = TimeSystem::galileo;
  else if (text == "QZS") out = TimeSystem::qzss;
  else if (text == "BDT") out = TimeSystem::beidou;
  else if (text == "IRN") out = TimeSystem::navic;
  else return false;
  return true;
}

std::string_view to_string(TimeSystem ts) {
  switch (ts) {
    case TimeSystem::gps: return "GPS";
    case TimeSystem::glonass_utc: return "GLO";
    case TimeSystem::galileo: return "GAL";
    case TimeSystem::qzss: return "QZS";
    case TimeSystem::beidou: return "BDT";
    case TimeSystem::navic: return "IRN";
  }
  return "?";
}

Time gpst_from_calendar(const CalendarTime& c, TimeSystem ts) {
  switch (ts) {
    case TimeSystem::glonass_utc: return to_gpst(Time::from_calendar(c, TimeScale::utc));
    case TimeSystem::beidou: {
      const Time bdt_read_as_gpst = Time::from_calendar(c, TimeScale::gpst);
      return Time(bdt_read_as_gpst.ns() - kBdtMinusGpstNs, TimeScale::gpst);
    }
    default: return Time::from_calendar(c, TimeScale::gpst);
  }
}

Time gpst_from_gps_week(int week, double seconds_of_week) { return Time::from_gps_week_tow(week, seconds_of_week); }

Time gpst_from_bdt_week(int bdt_week, double seconds_of_week) {
  const Time t = Time::from_gps_week_tow(bdt_week + constants::kBdtWeekZeroInGpsWeeks, seconds_of_week);
  return Time(t.ns() - kBdtMinusGpstNs, TimeScale::gpst);
}

WeekSeconds gps_week_seconds(const Time& gpst) {
  assert(gpst.scale() == TimeScale::gpst);
  return split_week(gpst.ns());
}

WeekSeconds bdt_week_seconds(const Time& gpst) {
  assert(gpst.scale() == TimeScale::gpst);
  WeekSeconds w = split_week(gpst.ns() + kBdtMinusGpstNs);
  w.week -= constants::kBdtWeekZeroInGpsWeeks;
  return w;
}

}  // namespace attcal::gnss
