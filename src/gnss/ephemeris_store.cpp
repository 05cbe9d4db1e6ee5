// SPDX-License-Identifier: MIT
#include "attcal/gnss/ephemeris_store.hpp"

#include <cmath>

#include "attcal/gnss/constants.hpp"

namespace attcal::gnss {
namespace {

namespace c = constants;

// Galileo health bits of a signal band: E1-B bits 0-2, E5a bits 3-5, E5b bits 6-8.
int galileo_health_mask(char band) {
  switch (band) {
    case '5': return 0x38;
    case '7': return 0x1C0;
    case '8': return 0x38 | 0x1C0;  // E5 AltBOC: both halves
    default: return 0x7;
  }
}

// The message that carries the band's clock: F/NAV for E5a, I/NAV otherwise.
bool wants_fnav(char band) { return band == '5'; }

}  // namespace

std::string_view to_string(NoEphemeris why) {
  switch (why) {
    case NoEphemeris::none: return "none";
    case NoEphemeris::no_record: return "no ephemeris";
    case NoEphemeris::unhealthy: return "unhealthy";
    case NoEphemeris::outside_fit_interval: return "no ephemeris within its fit interval";
    case NoEphemeris::no_group_delay: return "no group delay for the signal";
  }
  return "?";
}

bool healthy_for(const KeplerEphemeris& eph, char band) {
  switch (eph.sat.system) {
    case System::qzss: return (eph.health & ~0x1) == 0;
    case System::galileo: return (eph.health & galileo_health_mask(band)) == 0;
    default: return eph.health == 0;
  }
}

EphemerisStore::EphemerisStore(const NavData& nav)
    : nav_(nav), kepler_(kMaxSatellites), glonass_(kMaxPrn + 1) {
  for (const auto& k : nav.kepler) kepler_[static_cast<std::size_t>(satellite_index(k.sat))].push_back(&k);
  for (const auto& g : nav.glonass) glonass_[static_cast<std::size_t>(g.sat.prn)].push_back(&g);
}

Ephemeris EphemerisStore::select(SatelliteId sat, char band, const Time& t, NoEphemeris* why) const {
  NoEphemeris reason = NoEphemeris::no_record;
  Ephemeris best;
  double best_dt = 0.0;
  auto consider = [&](double dt, double half_window_s, bool healthy, auto assign, const Time& toe) {
    if (reason == NoEphemeris::no_record) reason = NoEphemeris::outside_fit_interval;
    if (std::fabs(dt) > half_window_s) return;
    if (!healthy) {
      reason = NoEphemeris::unhealthy;
      return;
    }
    if (!best || std::fabs(dt) < std::fabs(best_dt) || (std::fabs(dt) == std::fabs(best_dt) && earlier(best.toe(), toe))) {
      assign();
      best_dt = dt;
    }
  };
  if (sat.system == System::glonass) {
    for (const GlonassEphemeris* g : glonass_[static_cast<std::size_t>(sat.prn)]) {
      consider(seconds_between(t, g->toe), 30.0 * c::kGlonassFitMinutes, g->health == 0,
               [&] { best = {nullptr, g}; }, g->toe);
    }
  } else {
    const auto& list = kepler_[static_cast<std::size_t>(satellite_index(sat))];
    for (int pass = 0; pass < 2 && !best; ++pass) {
      for (const KeplerEphemeris* k : list) {
        // Galileo: first the message that carries the band's clock, then the other.
        if (sat.system == System::galileo && (k->galileo_fnav() == wants_fnav(band)) != (pass == 0)) continue;
        if (sat.system != System::galileo && pass == 1) continue;
        consider(seconds_between(t, k->toe), 1800.0 * k->fit_interval_h, healthy_for(*k, band),
                 [&] { best = {k, nullptr}; }, k->toe);
      }
    }
  }
  if (why != nullptr) *why = best ? NoEphemeris::none : reason;
  return best;
}

std::optional<double> EphemerisStore::group_delay_s(const Ephemeris& eph, char band) {
  if (eph.glonass != nullptr) return 0.0;
  const KeplerEphemeris& k = *eph.kepler;
  const auto sq = [](double x) { return x * x; };
  switch (k.sat.system) {
    case System::gps:
    case System::qzss:
      if (band == '1') return k.group_delay_s[0];
      if (band == '2') return sq(c::kFreqL1 / c::kFreqL2) * k.group_delay_s[0];
      return std::nullopt;
    case System::galileo:
      if (band == '1') return k.galileo_fnav() ? k.group_delay_s[0] : k.group_delay_s[1];
      if (band == '5') return sq(c::kFreqL1 / c::kFreqL5) * k.group_delay_s[0];
      if (band == '7') return sq(c::kFreqL1 / c::kFreqE5b) * k.group_delay_s[1];
      return std::nullopt;
    case System::beidou:
      if (band == '2') return k.group_delay_s[0];  // B1I
      if (band == '7') return k.group_delay_s[1];  // B2I
      if (band == '6') return 0.0;                 // B3I
      return std::nullopt;
    case System::navic:
      if (band == '5') return k.group_delay_s[0];
      return std::nullopt;
    default: return std::nullopt;
  }
}

}  // namespace attcal::gnss
