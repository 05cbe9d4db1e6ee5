// SPDX-License-Identifier: MIT
#include "attcal/trial/vessel_speed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "attcal/geodesy/geodetic.hpp"

namespace attcal::trial {

void VesselSpeed::add_record(const io::PositionRecord& r) {
  if (records_ > 0) spacing_s_.push_back(seconds_between(r.time, window_.back().time));
  window_.push_back({r.time, r.ecef_m, io::geodetic_of(r)});
  ++records_;
  resolve(false);
}

void VesselSpeed::add_epoch(const Time& time) {
  waiting_.push_back(time);
  resolve(false);
}

void VesselSpeed::resolve(bool last) {
  while (!waiting_.empty()) {
    const Time& e = waiting_.front();
    Candidate c;
    if (records_ > 0) {
      while (k_ + 1 < records_ && seconds_between(record(k_ + 1).time, e) <= 0.0) ++k_;
      if (!last && k_ + 1 >= records_) return;  // a later record may still be at or before the epoch
      // The nearer of the record at or before the epoch and the one after it.
      std::size_t n = k_;
      if (k_ + 1 < records_ &&
          std::abs(seconds_between(record(k_ + 1).time, e)) < std::abs(seconds_between(record(k_).time, e))) {
        n = k_ + 1;
      }
      if (!last && n + 1 >= records_) return;  // its next neighbour has not come yet
      if (!(std::abs(seconds_between(record(n).time, e)) > max_time_offset_s_ || n == 0 || n + 1 >= records_)) {
        const Record& prev = record(n - 1);
        const Record& here = record(n);
        const Record& next = record(n + 1);
        const double step_before_s = seconds_between(here.time, prev.time);
        const double step_after_s = seconds_between(next.time, here.time);
        if (step_before_s > 0.0 && step_after_s > 0.0) {
          const double dt = seconds_between(next.time, prev.time);
          const geodesy::Geodetic& g = here.geodetic;
          const Eigen::Vector3d v_enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad) * (next.ecef_m - prev.ecef_m) / dt;
          c.speed_mps = v_enu.head<2>().norm();
          c.widest_step_s = std::max(step_before_s, step_after_s);
        }
      }
    } else if (!last) {
      return;
    }
    candidates_.push_back(c);
    waiting_.pop_front();
    // Later epochs need no record before k_ - 1 (the window always keeps the latest record).
    while (window_first_ + 1 < k_) {
      window_.pop_front();
      ++window_first_;
    }
  }
}

std::vector<double> VesselSpeed::finish() {
  resolve(true);
  std::vector<double> out(candidates_.size(), std::numeric_limits<double>::quiet_NaN());
  if (records_ < 3) return out;
  std::vector<double>& spacing = spacing_s_;  // the streams have ended: its order is not needed again
  std::nth_element(spacing.begin(), spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2), spacing.end());
  const double max_step = 1.5 * spacing[spacing.size() / 2];
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Candidate& c = candidates_[i];
    if (c.widest_step_s <= max_step) out[i] = c.speed_mps;  // NaN stays NaN
  }
  return out;
}

std::vector<double> vessel_speed_mps(const io::PositionLog& antenna1, std::span<const Time> epochs,
                                     double max_time_offset_s, io::PositionQuality min_quality) {
  // Antenna 1's usable records in time order.
  std::vector<const io::PositionRecord*> r;
  for (const io::PositionRecord& p : antenna1.records) {
    if (static_cast<int>(p.quality) <= static_cast<int>(min_quality)) r.push_back(&p);
  }
  std::stable_sort(r.begin(), r.end(), [](const io::PositionRecord* a, const io::PositionRecord* b) {
    return seconds_between(a->time, b->time) < 0.0;
  });
  VesselSpeed speed(max_time_offset_s);
  for (const io::PositionRecord* p : r) speed.add_record(*p);
  for (const Time& t : epochs) speed.add_epoch(t);
  return speed.finish();
}

}  // namespace attcal::trial
