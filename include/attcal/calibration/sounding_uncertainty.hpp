// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What the attitude sensor's errors mean for soundings (issue 6, item 5): the depth and
/// horizontal position error they cause at one depth and beam angle, as installed and after
/// the correction, against the IHO S-44 limits of each order.
///
/// Geometry. A beam in the athwartships plane of the transducer at angle theta from the
/// vertical (to starboard; a port beam gives the same magnitudes), over a flat bottom at depth
/// z below the transducer: slant range r = z / cos(theta), beam vector in the body frame
/// (x starboard, y forward, z up) b = r (sin theta, 0, -cos theta).
///
/// Small-angle propagation. An attitude error is a small rotation of the body frame by
/// delta = (delta_x, delta_y, delta_z) about (starboard, forward, up); the footprint moves by
/// delta x b (first order in delta):
///     delta x b = r (-cos(theta) delta_y,  sin(theta) delta_z + cos(theta) delta_x,  -sin(theta) delta_y).
/// Marine angles (conventions.md): pitch bow up is +delta_x, roll starboard down is +delta_y,
/// heading clockwise is -delta_z. Hence, per angle error (radians):
///   roll    d_roll:    depth     dz = z tan(theta) d_roll      (the beam swings to a deeper or
///                                                              shallower sounding: the formula)
///                      across-track  dx = z d_roll
///   pitch   d_pitch:   along-track   dy = z d_pitch            (depth: second order, z d_pitch^2 / 2)
///   heading d_heading: along-track   dy = z tan(theta) d_heading (the footprint, tan(theta) z
///                                                              off the track, turns about the vertical;
///                      no depth error)
/// The neglected terms are second order: |exact - linear| <= r |delta|^2 (the remainder of
/// R(delta) b = b + delta x b + O(|delta|^2 r)). With independent errors of 1 sigma s_h, s_p, s_r:
///     sigma_depth  = z tan(theta) s_r
///     sigma_across = z s_r
///     sigma_along  = z sqrt(s_p^2 + tan^2(theta) s_h^2)
/// Lever arms (GNSS antenna to transducer) turned by the same errors, heave and refraction are
/// not included: this is the attitude sensor's share of the error budget only.
///
/// 95 % (S-44 states its limits at the 95 % confidence level): the depth, one-dimensional
/// normal, is 1.96 sigma; the horizontal error is two-dimensional, and its 95 % radius is the R
/// with P(x^2 + y^2 <= R^2) = 0.95 for x ~ N(0, sigma_across^2), y ~ N(0, sigma_along^2)
/// independent, computed exactly (horizontal_radius_95): 2.4477 sigma when both are sigma,
/// 1.96 sigma when one is zero.
///
/// Which sigma. As installed: each angle's RMSE of sensor - GNSS (Table 3), the bias included
/// and taken as if it were random (a bias gives a systematic shift of every sounding of that
/// beam, worse than a random error of the same RMS for a survey's statistics, but the same
/// size). After the correction: sqrt(std^2 + u^2), the differences' std (what remains once the
/// mean is removed) and the correction's combined uncertainty u (correction_uncertainty.hpp).
/// Both include the GNSS attitude's own noise in the differences, so they overstate the sensor's
/// error by that much (the comparison cannot separate the two).
///
/// IHO S-44, "IHO Standards for Hydrographic Surveys", Edition 6.0.0, September 2020, Table 1
/// (minimum standards for hydrographic surveys), 95 % confidence level, d the depth in metres:
///   TVU_max(d) = sqrt(a^2 + (b d)^2)
///     Exclusive a = 0.15 m, b = 0.0075;  Special a = 0.25 m, b = 0.0075;
///     Order 1a  a = 0.5 m,  b = 0.013;   Order 2  a = 1.0 m,  b = 0.023
///   THU_max(d) = c + f d
///     Exclusive 1 m;  Special 2 m;  Order 1a 5 m + 5 % of depth;  Order 2 20 m + 10 % of depth
/// (Order 1b has Order 1a's TVU and THU; it differs in feature detection only, not modelled.)

#include <array>
#include <limits>
#include <string>

#include "attcal/calibration/comparison.hpp"
#include "attcal/calibration/correction_uncertainty.hpp"

namespace attcal::calibration {

/// The sounding the errors are propagated to.
struct SoundingGeometry {
  double depth_m = 20.0;         ///< z, below the transducer, metres, > 0
  double beam_angle_rad = 1.0471975511965976;  ///< theta from the vertical, radians, [0, 85 deg]
};

/// 1 sigma attitude errors (radians, >= 0), assumed independent.
struct AttitudeErrorSigma {
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};

/// The sounding errors of one set of attitude errors (metres).
struct SoundingError {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double depth_m = kNaN;    ///< 1 sigma of the depth
  double across_m = kNaN;   ///< 1 sigma across track (athwartships)
  double along_m = kNaN;    ///< 1 sigma along track
  double tvu95_m = kNaN;    ///< 1.96 depth_m
  double thu95_m = kNaN;    ///< horizontal_radius_95(across_m, along_m)
};

/// Propagates the errors (the formulas above). Throws std::invalid_argument for a geometry
/// outside its range.
SoundingError propagate_to_sounding(const SoundingGeometry& g, const AttitudeErrorSigma& s);

/// The 95 % radius of a two-dimensional normal error with independent components of standard
/// deviations sx, sy (>= 0, same unit): P(x^2 + y^2 <= R^2) = 0.95, by bisection on the exact
/// probability (a one-dimensional integral, composite Simpson), relative accuracy 1e-9.
double horizontal_radius_95(double sx, double sy);

/// One S-44 order (Table 1, above).
struct S44Order {
  const char* name;
  double tvu_a_m;
  double tvu_b;
  double thu_constant_m;
  double thu_depth_fraction;
};

/// Exclusive, Special, 1a, 2, in that order.
const std::array<S44Order, 4>& s44_orders();
double s44_tvu_m(const S44Order& o, double depth_m);  ///< sqrt(a^2 + (b d)^2), 95 %
double s44_thu_m(const S44Order& o, double depth_m);  ///< c + f d, 95 %

/// One order against the sensor's share.
struct SoundingOrderCheck {
  const char* order = "";
  double tvu_limit_m = 0.0;
  double thu_limit_m = 0.0;
  /// The sensor's 95 % value over the limit (as installed, after correction); NaN when unknown.
  double installed_tvu_share = SoundingError::kNaN, installed_thu_share = SoundingError::kNaN;
  double corrected_tvu_share = SoundingError::kNaN, corrected_thu_share = SoundingError::kNaN;
};

struct SoundingAssessment {
  SoundingGeometry geometry;
  AttitudeErrorSigma installed_sigma;   ///< RMSE per angle
  AttitudeErrorSigma corrected_sigma;   ///< sqrt(std^2 + u^2) per angle (u: NaN treated as 0)
  SoundingError installed, corrected;
  std::array<SoundingOrderCheck, 4> orders{};
};

/// The assessment of a trial's comparison and correction uncertainties. An angle not compared
/// (NaN statistics) gives NaN errors in what it reaches.
SoundingAssessment assess_soundings(const SoundingGeometry& g, const Comparison& c, const CorrectionUncertainty& u);

}  // namespace attcal::calibration
