// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Satellite systems and satellite identifiers as RINEX writes them: a system letter and a
/// two-digit number ("G05", "R24", "C59"). In RINEX 2 a blank letter means GPS.

#include <compare>
#include <cstdint>
#include <string>
#include <string_view>

namespace attcal::gnss {

/// The satellite systems of RINEX 3.04 (Table 1 there: G, R, E, C, J, S, I).
enum class System : std::uint8_t { gps, glonass, galileo, beidou, qzss, sbas, navic };

inline constexpr int kSystemCount = 7;

/// The RINEX letter: G R E C J S I.
char system_letter(System s);
/// "GPS", "GLONASS", "Galileo", "BeiDou", "QZSS", "SBAS", "NavIC".
std::string_view system_name(System s);
/// The system of a RINEX letter; ' ' is GPS when `blank_is_gps` (RINEX 2). False for others.
bool system_from_letter(char letter, System& out, bool blank_is_gps = false);
/// Index 0..kSystemCount-1, for per-system tables.
constexpr int system_index(System s) { return static_cast<int>(s); }

struct SatelliteId {
  System system = System::gps;
  int prn = 0;  ///< 1..99: PRN (GPS, Galileo, BeiDou), slot (GLONASS), PRN - 192 (QZSS), PRN - 100 (SBAS)

  friend constexpr auto operator<=>(const SatelliteId&, const SatelliteId&) = default;
};

/// "G05".
std::string to_string(SatelliteId sat);
/// Parses the three characters "Lnn" (letter, two digits; a blank letter is GPS when
/// `blank_is_gps`; "G 5" is accepted as G05). False on anything else, or a number outside 1..99.
bool parse_satellite(std::string_view text, SatelliteId& out, bool blank_is_gps = false);

/// A dense index of a satellite, 0 .. kMaxSatellites-1, for per-satellite arrays.
inline constexpr int kMaxPrn = 99;
inline constexpr int kMaxSatellites = kSystemCount * kMaxPrn;
constexpr int satellite_index(SatelliteId s) { return system_index(s.system) * kMaxPrn + (s.prn - 1); }

}  // namespace attcal::gnss
