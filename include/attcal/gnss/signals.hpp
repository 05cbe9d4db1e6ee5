// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Carrier frequencies of the RINEX bands of each system [RNX 3.04 section 5.1], and the
/// pseudoranges single-point positioning prefers on each system.

#include <optional>
#include <string_view>
#include <vector>

#include "attcal/gnss/satellite.hpp"

namespace attcal::gnss {

/// Carrier frequency (Hz) of band `band` ('1'..'9') of a system; GLONASS FDMA bands 1 and 2 need
/// the satellite's frequency number k. nullopt for a band the system does not have (or a GLONASS
/// FDMA band without k).
std::optional<double> carrier_frequency_hz(System s, char band, std::optional<int> glonass_k = std::nullopt);

/// The pseudorange codes used for single-frequency positioning, best first: the open signal on
/// the band the Klobuchar model and the broadcast clocks refer to.
///   GPS: C1C (RINEX 2 C1), C1W, C1P (RINEX 2 P1), C1X, C1L. QZSS: C1C, C1X, C1L.
///   Galileo: C1C, C1X, C1B (E1). BeiDou: C2I, C2X (B1I; RINEX 3.01's C1I too).
///   GLONASS: C1C (RINEX 2 C1), C1P (RINEX 2 P1). NavIC: C5A, C5X.
const std::vector<std::string_view>& spp_codes(System s);

}  // namespace attcal::gnss
