// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// attcal's attitude conventions, declared once. Everything else includes this header.
///
/// Frames (method.md):
///   LL  local level at antenna 1: x east, y north, z up (ellipsoid normal). Resolved per epoch.
///   BF  body frame: origin antenna 1, x starboard, y forward, z up (right-handed).
///
/// Internal convention: the paper's eq. 1-2,
///     b = R(h, p, r) l,   R(h, p, r) = R2(r) R1(p) R3(h)   (LL -> BF),
///   with R1 about x (pitch p), R2 about y (roll r), R3 about z (heading h):
///     R1(a) = [[1,0,0],[0,c,s],[0,-s,c]],  R2(a) = [[c,0,-s],[0,1,0],[s,0,c]],
///     R3(a) = [[c,s,0],[-s,c,0],[0,0,1]].
///   p > 0 bow up; r > 0 starboard down; h > 0 COUNTER-clockwise seen from above.
///   Angles in radians, ordered (h, p, r) everywhere (the order of eq. 12's columns; eq. 16's
///   printed order (h, r, p) is a misprint, method.md item 2).
///   The sequence is heading, then pitch about the rotated starboard axis, then roll about the
///   twice-rotated forward axis: the marine Tate-Bryant (z-y-x) sequence.
///
/// External convention (files, CLI, reports, sensors after their readers): marine.
///   heading clockwise from true north in [0, 360) degrees (= -h mod 360), pitch bow up, roll
///   starboard down, Tate-Bryant. Degrees at the boundary only.
///
/// Quaternions: Eigen's (Hamilton, w + xi + yj + zk), representing the same LL -> BF rotation as
///   R(h, p, r): q.toRotationMatrix() == R.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace attcal::attitude {

/// Attitude in the paper's convention (radians): heading h counter-clockwise, pitch p bow up,
/// roll r starboard down.
struct PaperAngles {
  double h_rad = 0.0;
  double p_rad = 0.0;
  double r_rad = 0.0;

  Eigen::Vector3d vector() const { return {h_rad, p_rad, r_rad}; }
  static PaperAngles from_vector(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
};

/// Attitude in the marine convention (radians): heading clockwise from true north in [0, 2 pi),
/// pitch bow up, roll starboard down (Tate-Bryant).
struct MarineAttitude {
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;

  friend bool operator==(const MarineAttitude&, const MarineAttitude&) = default;
};

/// Elementary rotations of eq. 2 (angle in radians).
Eigen::Matrix3d r1(double a);
Eigen::Matrix3d r2(double a);
Eigen::Matrix3d r3(double a);

/// R(h, p, r) = R2(r) R1(p) R3(h), LL -> BF (eq. 2).
Eigen::Matrix3d rotation_ll_to_bf(const PaperAngles& a);

/// Partial derivatives of R(h, p, r) with respect to h, p and r (for eq. 12's A matrix).
struct RotationDerivatives {
  Eigen::Matrix3d r;
  Eigen::Matrix3d d_h;
  Eigen::Matrix3d d_p;
  Eigen::Matrix3d d_r;
};
RotationDerivatives rotation_and_derivatives(const PaperAngles& a);

/// Angles of an LL -> BF rotation matrix (inverse of rotation_ll_to_bf): p in [-pi/2, pi/2],
/// h and r in (-pi, pi]. At |p| = pi/2 (gimbal lock) only h + r or h - r is defined; the
/// function then sets r = 0 and returns angles that reproduce the matrix.
PaperAngles paper_angles_from_rotation(const Eigen::Matrix3d& r_ll_to_bf);

/// Paper convention -> marine (heading = -h wrapped to [0, 2 pi)).
MarineAttitude to_marine(const PaperAngles& a);
/// Marine -> paper convention (h = -heading wrapped to (-pi, pi]).
PaperAngles to_paper(const MarineAttitude& m);

/// Quaternion of the LL -> BF rotation R(h, p, r).
Eigen::Quaterniond quaternion_ll_to_bf(const PaperAngles& a);
/// Angles of an LL -> BF quaternion (need not be normalised; q and -q give the same angles).
PaperAngles paper_angles_from_quaternion(const Eigen::Quaterniond& q);

/// Angle (radians, [0, pi]) of the rotation taking one LL -> BF rotation to another: the
/// geodesic distance on SO(3), angle of a^T b.
double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace attcal::attitude
