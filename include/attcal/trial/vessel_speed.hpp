// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Speed over ground of the vessel (antenna 1, m/s) at the GNSS epochs, from antenna 1's
/// positions: the record at the epoch (within max_time_offset_s) and its neighbours in the log,
/// v = |horizontal part of (p_next - p_prev)| / (t_next - t_prev), the horizontal part in the
/// ENU frame at the record's own position. The position files carry no velocity columns (RTKLIB
/// .pos velocities are optional and not read), so the positions are differentiated. Position
/// noise sigma (per horizontal axis, white) gives a speed noise of sigma sqrt(2) / (2 spacing)
/// per axis: 7 mm/s (0.014 kn) for 1 cm at 1 Hz. No speed (NaN) where the record, or a
/// neighbour within 1.5 median spacings of the records, is missing or worse than the quality
/// asked for.

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <limits>
#include <span>
#include <vector>

#include "attcal/io/position_record.hpp"
#include "attcal/time/time.hpp"

namespace attcal::trial {

/// The speeds of vessel_speed_mps, formed while antenna 1's records and the epochs stream by:
/// it keeps the records between the epochs still waiting and the next two, and the spacing of
/// every pair (the median is over the whole log).
class VesselSpeed {
 public:
  /// max_time_offset_s: how far (s) the record used may lie from the epoch.
  explicit VesselSpeed(double max_time_offset_s) : max_time_offset_s_(max_time_offset_s) {}

  /// The next of antenna 1's records of the quality asked for: GPST, in time order (equal times
  /// in file order). Its ENU frame from the geodetic coordinates it was read as, where it has them.
  void add_record(const io::PositionRecord& r);
  /// The next epoch (GPST, increasing times).
  void add_epoch(const Time& time);
  /// Room for `epochs` epochs and as many records (no effect on the result).
  void reserve(std::size_t epochs) {
    candidates_.reserve(epochs);
    spacing_s_.reserve(epochs);
  }
  /// Ends both streams: per epoch, in the order added, its speed in m/s or NaN.
  std::vector<double> finish();

 private:
  struct Record {
    Time time;
    Eigen::Vector3d ecef_m;
    geodesy::Geodetic geodetic;  // io::geodetic_of the record: its ENU frame
  };
  // An epoch's speed before the median spacing is known: NaN without a record near the epoch
  // with a neighbour each side at a positive step, else the speed and the wider of the steps.
  struct Candidate {
    double speed_mps = std::numeric_limits<double>::quiet_NaN();
    double widest_step_s = 0.0;
  };

  const Record& record(std::size_t k) const { return window_[k - window_first_]; }
  // Resolves the waiting epochs that have what they need; at the end (`last`), all of them.
  void resolve(bool last);

  double max_time_offset_s_;
  std::deque<Record> window_;
  std::size_t window_first_ = 0;  // index in the log of window_.front()
  std::size_t records_ = 0;
  std::vector<double> spacing_s_;
  std::deque<Time> waiting_;
  std::size_t k_ = 0;  // the last record at or before the epoch being resolved (or 0)
  std::vector<Candidate> candidates_;
};

/// The speed at each of `epochs` (GPST, increasing) from the records of `antenna1` at
/// `min_quality` or better, in time order: m/s, NaN where unknown.
std::vector<double> vessel_speed_mps(const io::PositionLog& antenna1, std::span<const Time> epochs,
                                     double max_time_offset_s, io::PositionQuality min_quality);

}  // namespace attcal::trial
