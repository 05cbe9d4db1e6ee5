// SPDX-License-Identifier: MIT
#include "attcal/sim/rinex_observation_model.hpp"

#include <algorithm>
#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/atmosphere.hpp"
#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/emission.hpp"
#include "attcal/gnss/signals.hpp"
#include "attcal/time/leap_seconds.hpp"

namespace attcal::sim {
namespace {

constexpr double kC = gnss::constants::kSpeedOfLight;
constexpr double kDopplerHalfSpanS = 0.1;  // (3): central difference over +-0.1 s

gnss::SignalId parse_signal(const std::string& s) {
  gnss::System sys = gnss::System::gps;
  gnss::system_from_letter(s[0], sys);
  return {sys, s[1], s[2]};
}

/// Elevation and azimuth (rad) of the unit line of sight `u` (ECEF) at geodetic `g`.
std::pair<double, double> elevation_azimuth(const geodesy::Geodetic& g, const Eigen::Vector3d& u) {
  const Eigen::Vector3d enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad) * u;
  return {std::asin(std::clamp(enu.z(), -1.0, 1.0)), std::atan2(enu.x(), enu.y())};
}

std::uint64_t key_hash(std::size_t antenna, gnss::SatelliteId sat, std::size_t signal, std::uint64_t what) {
  return (what << 48) ^ (static_cast<std::uint64_t>(antenna) << 32) ^
         (static_cast<std::uint64_t>(gnss::satellite_index(sat)) << 8) ^ static_cast<std::uint64_t>(signal);
}

}  // namespace

RinexObservationModel::RinexObservationModel(const Scenario& sc, const gnss::NavData& nav, std::size_t epochs)
    : config_(sc.rinex), seed_(sc.trial.seed), start_gpst_(to_gpst(sc.trial.start_utc)), store_(nav) {
  if (!nav.gps_klobuchar) {
    throw InputError(sc.rinex.navigation, 0, "no GPS ionosphere coefficients (GPSA/GPSB): the simulated ionosphere needs them");
  }
  klobuchar_ = *nav.gps_klobuchar;
  std::set<gnss::System> systems;
  for (const std::string& text : config_.signals) {
    SimulatedSignal s;
    s.id = parse_signal(text);
    s.frequency_hz = *gnss::carrier_frequency_hz(s.id.system, s.id.band);
    s.wavelength_m = kC / s.frequency_hz;
    signals_.push_back(s);
    systems.insert(s.id.system);
  }
  std::set<gnss::SatelliteId> sats;
  for (const gnss::KeplerEphemeris& e : nav.kepler) {
    if (systems.count(e.sat.system) != 0) sats.insert(e.sat);
  }
  satellites_.assign(sats.begin(), sats.end());
  const std::size_t n = sc.antennas.antennas.size();
  Random clock(seed_, stream_id(Stream::rinex_clock));
  for (std::size_t i = 0; i < n; ++i) {
    clock_bias_s_.push_back(config_.clock_bias_max_s * (2.0 * clock.uniform() - 1.0));
    clock_drift_.push_back(config_.clock_drift_max * (2.0 * clock.uniform() - 1.0));
    noise_.emplace_back(seed_, stream_id(Stream::rinex_noise, i));
    multipath_.emplace_back(seed_, stream_id(Stream::rinex_multipath, i));
    slip_draws_.emplace_back(seed_, stream_id(Stream::rinex_slips, i));
    std::set<std::size_t> when;
    const auto wanted = std::min<std::size_t>(static_cast<std::size_t>(config_.slips_per_antenna), epochs > 2 ? epochs - 2 : 0);
    while (when.size() < wanted) when.insert(2 + slip_draws_.back().below(epochs - 2));
    slip_epochs_.push_back(when);
  }
  previous_.assign(n, {});
}

double RinexObservationModel::receiver_clock_s(std::size_t antenna, double t_s) const {
  return clock_bias_s_[antenna] + clock_drift_[antenna] * t_s;
}

double RinexObservationModel::ambiguity_cycles(const Key& key) const {
  const auto& [antenna, sat, signal] = key;
  const std::uint64_t stream = stream_id(Stream::rinex_bias);
  const double n = std::floor(2001.0 * keyed_uniform(seed_, stream, key_hash(antenna, sat, signal, 1))) - 1000.0;
  const double receiver = keyed_uniform(seed_, stream, key_hash(antenna, gnss::SatelliteId{gnss::System::gps, 1}, signal, 2));
  const double satellite = keyed_uniform(seed_, stream, key_hash(0, sat, signal, 3));
  return n + receiver + satellite;
}

int RinexObservationModel::satellites_in_view(const Time& t, const Eigen::Vector3d& x) const {
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(x);
  int count = 0;
  for (const gnss::SatelliteId& sat : satellites_) {
    const auto sig = std::find_if(signals_.begin(), signals_.end(), [&](const auto& s) { return s.id.system == sat.system; });
    const gnss::Ephemeris eph = store_.select(sat, sig->id.band, t);
    if (!eph) continue;
    const gnss::LightTime lt = gnss::solve_light_time(eph, t, x);
    const double el = elevation_azimuth(g, (lt.position_m - x) / lt.range_m).first;
    if (el >= deg_to_rad(config_.elevation_mask_deg)) ++count;
  }
  return count;
}

std::vector<SimulatedSatellite> RinexObservationModel::observe(std::size_t antenna, std::size_t epoch, const Time& tag,
                                                               const Eigen::Vector3d& x, const Eigen::Vector3d& v) {
  const double t_s = seconds_between(tag, start_gpst_);
  const double dt_r = receiver_clock_s(antenna, t_s);
  const Time reception = tag.plus_seconds(-dt_r);
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(x);
  const double mask = deg_to_rad(config_.elevation_mask_deg);
  std::vector<SimulatedSatellite> out;
  for (const gnss::SatelliteId& sat : satellites_) {
    SimulatedSatellite s;
    s.sat = sat;
    s.values.resize(signals_.size());
    bool any = false;
    for (std::size_t f = 0; f < signals_.size(); ++f) {
      const SimulatedSignal& sig = signals_[f];
      if (sig.id.system != sat.system) continue;
      const gnss::Ephemeris eph = store_.select(sat, sig.id.band, reception);
      if (!eph) continue;
      const gnss::LightTime lt = gnss::solve_light_time(eph, reception, x);
      const auto [el, az] = elevation_azimuth(g, (lt.position_m - x) / lt.range_m);
      if (el < mask) break;  // the same for every signal of the satellite
      s.elevation_rad = el;
      // (3): the bracket rho + c (dt_r - dt^s) at reception +- h, the antenna moved along v.
      auto bracket = [&](double h) {
        const gnss::LightTime l = gnss::solve_light_time(eph, reception.plus_seconds(h), x + v * h);
        return l.range_m + kC * (receiver_clock_s(antenna, t_s + h) - l.clock_s);
      };
      const double range_rate = (bracket(kDopplerHalfSpanS) - bracket(-kDopplerHalfSpanS)) / (2.0 * kDopplerHalfSpanS);
      const double group_delay_s = gnss::EphemerisStore::group_delay_s(eph, sig.id.band).value_or(0.0);
      const double troposphere = gnss::saastamoinen_delay_m(g.lat_rad, g.height_m, el);
      const double scale = gnss::constants::kFreqL1 / sig.frequency_hz;
      const double ionosphere = gnss::klobuchar_delay_m(klobuchar_, g.lat_rad, g.lon_rad, az, el, reception) * scale * scale;
      const Key key{antenna, sat, f};
      Track& tr = tracks_[key];
      Random& mp = multipath_[antenna];
      if (!tr.last_s) {
        tr.code_u = mp.normal();
        tr.phase_u = mp.normal();
      } else {
        const double rho = std::exp(-(t_s - *tr.last_s) / config_.multipath_correlation_time_s);
        const double w = std::sqrt(1.0 - rho * rho);
        tr.code_u = rho * tr.code_u + w * mp.normal();
        tr.phase_u = rho * tr.phase_u + w * mp.normal();
      }
      tr.last_s = t_s;
      const double elevation_factor = 1.0 / std::sin(el);
      Random& noise = noise_[antenna];
      const double code_error = elevation_factor * (config_.code_multipath_m * tr.code_u + config_.code_sigma_m * noise.normal());
      const double phase_error =
          elevation_factor * (config_.phase_multipath_m * tr.phase_u + config_.phase_sigma_m * noise.normal());
      const double common = lt.range_m + kC * (dt_r - lt.clock_s) + troposphere;
      SimulatedValue val;
      val.code_m = common + kC * group_delay_s + ionosphere + code_error;                     // (1)
      val.phase_cycles = (common - ionosphere + phase_error) / sig.wavelength_m + ambiguity_cycles(key) +
                         tr.slipped_cycles;                                                   // (2)
      val.doppler_hz = -range_rate / sig.wavelength_m;                                        // (3)
      s.values[f] = val;
      any = true;
    }
    if (any) out.push_back(std::move(s));
  }
  // A slip at this epoch: a satellite seen at the previous epoch too, one of its signals.
  std::set<gnss::SatelliteId> now;
  for (const SimulatedSatellite& s : out) now.insert(s.sat);
  if (slip_epochs_[antenna].count(epoch) != 0) {
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (previous_[antenna].count(out[i].sat) != 0) candidates.push_back(i);
    }
    Random& r = slip_draws_[antenna];
    if (!candidates.empty()) {
      SimulatedSatellite& s = out[candidates[r.below(candidates.size())]];
      std::vector<std::size_t> present;
      for (std::size_t f = 0; f < s.values.size(); ++f) {
        if (s.values[f]) present.push_back(f);
      }
      const std::size_t f = present[r.below(present.size())];
      const int size = 1 + static_cast<int>(r.below(20));
      const int cycles = r.bernoulli(0.5) ? size : -size;
      const bool lli = r.bernoulli(config_.slip_lli_fraction);
      tracks_[Key{antenna, s.sat, f}].slipped_cycles += cycles;
      s.values[f]->phase_cycles += cycles;
      s.values[f]->lli = lli;
      slips_.push_back({antenna, epoch, s.sat, signals_[f].id, cycles, lli});
    }
  }
  previous_[antenna] = std::move(now);
  return out;
}

}  // namespace attcal::sim
