// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Choosing the broadcast ephemeris of a satellite for an instant, and the group delay of a
/// signal in it.
///
/// Selection: among the satellite's ephemerides that are healthy for the signal and whose toe
/// lies within half the fit interval of t (|t - toe| <= fit / 2: GPS from the message's fit
/// interval, QZSS from its flag, Galileo, BeiDou and GLONASS from constants.hpp), the one with
/// the nearest toe; a tie goes to the later toe. Galileo: the ephemeris of the message that
/// carries the signal's clock (I/NAV for E1 and E5b, F/NAV for E5a), the other message when
/// there is none.
///
/// Health for the signal, as each system defines its health word:
///   GPS, NavIC: 0. QZSS: 0 but for bit 0 of the 6-bit health, which concerns L6, not L1 C/A
///   (RTKLIB masks it alike). Galileo: the signal's data-validity and signal-health bits are 0
///   (E1-B bits 0-2, E5a bits 3-5, E5b bits 6-8 of the RINEX 3.04 health field [GAL 5.1]). BeiDou: SatH1 = 0.
///   GLONASS: Bn = 0.
///
/// Group delays [GPS 20.3.3.3.3.2, GAL 5.1, BDS 5.2.4]: the satellite clock of a signal is
/// dt_sv - T with T: GPS/QZSS L1 TGD, L2 (f1/f2)^2 TGD; Galileo E1 BGD(E1,E5b) with I/NAV or
/// BGD(E1,E5a) with F/NAV, E5a (f1/f5a)^2 BGD(E1,E5a), E5b (f1/f5b)^2 BGD(E1,E5b); BeiDou B1I
/// TGD1, B2I TGD2, B3I 0 (the clock's reference); GLONASS 0 (not broadcast in RINEX 3.04).

#include <optional>
#include <string_view>
#include <vector>

#include "attcal/gnss/broadcast_orbit.hpp"
#include "attcal/gnss/navigation.hpp"
#include "attcal/gnss/satellite.hpp"

namespace attcal::gnss {

/// One chosen ephemeris: either kind.
struct Ephemeris {
  const KeplerEphemeris* kepler = nullptr;
  const GlonassEphemeris* glonass = nullptr;

  explicit operator bool() const { return kepler != nullptr || glonass != nullptr; }
  SatelliteId sat() const { return kepler ? kepler->sat : glonass->sat; }
  const Time& toe() const { return kepler ? kepler->toe : glonass->toe; }
  /// Position and clock at GPST t (broadcast_orbit.hpp).
  SatelliteState state(const Time& t) const { return kepler ? kepler_state(*kepler, t) : glonass_state(*glonass, t); }
};

/// Why no ephemeris was chosen.
enum class NoEphemeris { none, no_record, unhealthy, outside_fit_interval, no_group_delay };
std::string_view to_string(NoEphemeris why);

class EphemerisStore {
 public:
  /// Indexes the ephemerides of `nav`, which must outlive the store.
  explicit EphemerisStore(const NavData& nav);

  /// The ephemeris for a signal of band `band` (RINEX band digit '1'..'9') of `sat` at GPST t;
  /// empty with `why` set when there is none.
  Ephemeris select(SatelliteId sat, char band, const Time& t, NoEphemeris* why = nullptr) const;

  /// The group delay T (s) of the signal band in the chosen ephemeris (clock of the signal =
  /// clock_s - T); nullopt when the message does not give it for that band.
  static std::optional<double> group_delay_s(const Ephemeris& eph, char band);

  const NavData& nav() const { return nav_; }

 private:
  const NavData& nav_;
  std::vector<std::vector<const KeplerEphemeris*>> kepler_;   // by satellite_index()
  std::vector<std::vector<const GlonassEphemeris*>> glonass_;  // by GLONASS slot
};

/// True when the ephemeris is healthy for a signal of that band (the rules above).
bool healthy_for(const KeplerEphemeris& eph, char band);

}  // namespace attcal::gnss
