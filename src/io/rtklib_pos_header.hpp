// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What an RTKLIB .pos header says about the data lines below it (FORMATS.md §3.5): the
/// column-label line ("%  GPST  latitude(deg) ...") gives the time system, the position form
/// and where each column is; "% ref pos" gives the origin of e/n/u-baseline output.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace attcal::io::detail {

enum class RtklibForm {
  llh,  ///< latitude, longitude (degrees, or d m s), ellipsoidal height; sds in local ENU
  xyz,  ///< WGS84 ECEF x, y, z; sds in ECEF
  enu,  ///< east, north, up baseline from the reference position; sds in ENU there
};

enum class RtklibTimeSystem { gpst, utc, jst };

/// Field positions of a data line, counted over fields split at runs of space, tab or comma.
/// The time takes two fields in both of its forms ("yyyy/mm/dd hh:mm:ss.sss", "week tow").
struct RtklibLayout {
  static constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);

  RtklibForm form = RtklibForm::llh;
  bool dms = false;  ///< llh latitude and longitude printed as three fields each: d m s
  RtklibTimeSystem time_system = RtklibTimeSystem::gpst;
  std::size_t columns = 0;                  ///< fields in a data line
  std::array<std::size_t, 3> position{};    ///< first field of lat, lon, height | x, y, z | e, n, u
  std::size_t quality = kAbsent;
  std::size_t satellites = kAbsent;
  /// Covariance terms of the form's frame (axes e, n, u for llh and enu; x, y, z for xyz), in the
  /// order 00, 11, 22, 01, 12, 02: the field holding each, kAbsent for an absent off-diagonal.
  std::array<std::size_t, 6> covariance{};
};

/// The layout a column-label line declares. `text` is the line after its '%'. nullopt when the
/// line is not a label line (its first field is not GPST, UTC or JST, or no other field is a
/// label this reader knows: a position, Q, ns or sd label). Throws InputError at
/// (source, line) when it is one but lacks what a reader needs: the three position columns of
/// one form, Q, and the three standard-deviation columns (off-diagonal terms may be absent).
std::optional<RtklibLayout> parse_rtklib_labels(std::string_view text, const std::string& source, std::size_t line);

/// The ECEF position (WGS84, metres) of a "% ref pos" value: the text after its ':'. Three
/// numbers are x y z when they are that far from the origin, else latitude, longitude (degrees)
/// and ellipsoidal height; seven are d m s d m s h. Numbers may run together
/// ("40.086179918-105.206044414 1575.6355", a fixed-width overflow). nullopt when unusable.
std::optional<Eigen::Vector3d> parse_rtklib_ref_pos(std::string_view value);

}  // namespace attcal::io::detail
