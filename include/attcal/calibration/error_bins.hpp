// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Error diagnostics (issue 6, item 4): the sensor - GNSS differences of the compared epochs
/// (comparison.hpp, EpochDifference) binned against what the vessel was doing, so that an error
/// that depends on the motion shows: a gyrocompass's speed or heading dependent error, an MRU's
/// dynamic error in turns or at large roll.
///
/// Variables, per compared epoch (all from the GNSS side, not from the sensor under test):
///   heading     the GNSS heading, degrees [0, 360), bins wrapping across north;
///   turn_rate   |heading rate| of the GNSS attitude, degrees per second, by central
///               differences (gnss_series.hpp attitude_rate: the sea-state yaw is in it);
///   speed       speed over ground of antenna 1, knots, from its positions (see trial_run.hpp
///               vessel_speed_mps: central differences of the ECEF positions, horizontal part
///               in the local ENU frame of the record);
///   roll, pitch |roll| and |pitch| of the GNSS attitude at the epoch, degrees: the
///               instantaneous amplitude of the motion, not an envelope.
/// Bins are centred on whole multiples of the width: bin k holds round(v / width) = k, i.e.
/// [ (k - 1/2) width, (k + 1/2) width ). For speed with 1 kn bins that is "at 8 kn" = [7.5, 8.5);
/// for heading with 30 degree bins the first bin is [345, 15) across north. Empty bins are left
/// out.
///
/// Per bin and angle: n, mean, std (population, as Table 3), and two standard errors of the
/// mean:
///   se_white = std / sqrt(n), which holds only for independent values, and
///   se       = std / sqrt(n_eff), n_eff from the autocorrelation of the bin's own values on the
///              epoch grid (autocorrelation.hpp: Geyer's truncation, holes allowed).
/// Limitation of se: the members of a bin are not a contiguous stretch of the series. For a
/// variable that changes slowly (heading, speed: whole legs fall in one bin) the bin is a few
/// long runs and n_eff is meaningful. For a variable that oscillates with the sea (|roll|,
/// |pitch|, turn rate) a bin takes a few epochs of every wave; lags across the gaps give no
/// pair, autocovariances keep the divisor n, so the correlation between nearby members is
/// under-counted and se is optimistic, towards se_white. The autocorrelation of the sensor's
/// error across a bin's members is not observable from within the bin; treat a bin mean as
/// significant only well beyond its se there.

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "attcal/calibration/comparison.hpp"
#include "attcal/calibration/gnss_series.hpp"

namespace attcal::calibration {

/// Bin widths, in each variable's unit (degrees, degrees per second, knots), each > 0.
struct ErrorBinOptions {
  double heading_width_deg = 30.0;     ///< must divide 360 into a whole number of bins
  double turn_rate_width_deg_s = 0.5;
  double speed_width_kn = 1.0;
  double roll_width_deg = 1.0;
  double pitch_width_deg = 0.5;
};

/// One angle's differences in one bin (radians).
struct BinAngleStatistics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;
  double mean_rad = kNaN;
  double std_rad = kNaN;       ///< population standard deviation
  double se_white_rad = kNaN;  ///< std / sqrt(n): as if independent (NaN when n < 2)
  double n_eff = kNaN;         ///< effective number of independent values (autocorrelation.hpp)
  double se_rad = kNaN;        ///< std / sqrt(n_eff) (NaN when n < 2)
};

/// One bin of one variable.
struct ErrorBin {
  double low = 0.0, high = 0.0;  ///< [low, high) in the variable's unit; heading: low may be negative (across north), others >= 0
  double centre = 0.0;           ///< k * width (heading in [0, 360))
  std::size_t epochs = 0;        ///< compared epochs in the bin
  double variable_mean = 0.0;    ///< mean of the variable over them (heading: circular mean, [0, 360))
  BinAngleStatistics heading, pitch, roll;  ///< of sensor - GNSS
};

/// The bins of one variable.
struct BinnedVariable {
  std::string name;  ///< "heading", "turn_rate", "speed", "roll", "pitch"
  std::string unit;  ///< "deg", "deg/s", "kn"
  double width = 0.0;
  std::size_t epochs_without_value = 0;  ///< compared epochs where the variable is unknown
  std::vector<ErrorBin> bins;            ///< increasing centre, empty bins left out
};

struct ErrorBins {
  BinnedVariable heading, turn_rate, speed, roll, pitch;
  std::string speed_source;  ///< where the speed came from, in words (empty: no speed)
};

/// Bins the differences. `differences`: the compared epochs, in time order, their times among
/// the series' times (on the series' scale); `series`: the solved GNSS epochs (for the turn
/// rate); `speed_mps`: per epoch of the series, antenna 1's speed over ground (m/s), NaN
/// where unknown (an empty span: no speed at all). Throws std::invalid_argument for a width
/// that is not positive, or a heading width that does not divide 360.
ErrorBins bin_errors(const Differences& differences, const GnssSeries& series,
                     std::span<const double> speed_mps, const ErrorBinOptions& options = {},
                     std::string speed_source = {});

/// The statistics of values (radians) on grid indices `index` (strictly increasing), as one
/// bin: n, mean, std, se_white, n_eff, se. NaN values are not allowed.
BinAngleStatistics bin_statistics(std::span<const double> values, std::span<const std::int64_t> index);

}  // namespace attcal::calibration
