// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Raw GNSS observations of a simulated antenna: pseudorange, carrier phase and Doppler of
/// each signal of each satellite of a real broadcast navigation file ([rinex] of the scenario).
///
/// Receiver r (one per antenna) has the clock dt_r(t) = bias_r + drift_r t (t the tag's seconds
/// from the start of the trial; bias and drift drawn uniformly in +-clock_bias_max_s, +-clock_drift_max).
/// An epoch is tagged on the receiver's clock: the tag t_k (GPST, every 1 / gnss_rate_hz from
/// the start) is received at the true instant t_k - dt_r, where the antenna is (the caller's
/// position, the vessel's motion at that instant). For satellite s and signal f (frequency f,
/// wavelength lambda):
///   rho      the light-time range with the Earth's rotation (gnss::solve_light_time, the
///            satellite from the project's broadcast orbit at emission),
///   dt^s     the satellite clock at emission (polynomial + relativistic, broadcast_orbit.hpp),
///   T_f      the ephemeris's group delay of the signal (ephemeris_store.hpp; 0 if absent),
///   Tr       Saastamoinen at the antenna's latitude, height and elevation (atmosphere.hpp),
///   I_f      Klobuchar (the file's GPS coefficients) at the antenna, scaled (f_L1 / f)^2,
///   P   = rho + c (dt_r - dt^s + T_f) + Tr + I_f + m_P + e_P                           (1)
///   L   = (rho + c (dt_r - dt^s) + Tr - I_f + m_L + e_L) / lambda
///         + N_r^s,f + phi_r,f + phi^s,f + S_r^s,f                                          (2)
///   D   = -d/dt [rho + c (dt_r - dt^s)] / lambda   (Hz, positive approaching)             (3)
/// with N an integer in [-1000, 1000] per receiver, satellite and signal, phi_r,f and phi^s,f
/// fractional offsets in [0, 1) per receiver and signal and per satellite and signal (double
/// differences of L - N are free of them: their ambiguities are integers), S the slips so far.
/// (3) is the central difference over +-0.1 s of the bracket, with the antenna moved along its
/// velocity. The white noises e and the multipath m have standard deviations sigma / sin(el)
/// (sigma at the zenith: code_sigma_m, phase_sigma_m, code_multipath_m, phase_multipath_m);
/// each multipath is its own first-order Gauss-Markov process per receiver, satellite and
/// signal, m = sigma / sin(el) u, u_k = phi u_(k-1) + sqrt(1 - phi^2) w_k, phi =
/// exp(-dt / multipath_correlation_time_s), u of unit variance from the satellite's first epoch.
///
/// Written: the satellites above elevation_mask_deg at the antenna's local level with an
/// ephemeris selected for the signal at the reception instant (EphemerisStore::select).
/// Cycle slips: slips_per_antenna epochs per antenna drawn uniformly from the third epoch on
/// (distinct; the epoch before is then in every receiver's file, even one whose first tag is
/// not written, rinex_output.hpp); at each, one satellite observed at the previous epoch and this one, one of its
/// signals, a jump of +-(1..20) cycles from this epoch on, with the LLI bit 0 set at this epoch
/// with probability slip_lli_fraction (otherwise silent).

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "attcal/gnss/double_difference.hpp"
#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/gnss/navigation.hpp"
#include "attcal/sim/random.hpp"
#include "attcal/sim/scenario.hpp"

namespace attcal::sim {

struct SimulatedSignal {
  gnss::SignalId id;
  double frequency_hz = 0.0;
  double wavelength_m = 0.0;
};

/// One signal's observations.
struct SimulatedValue {
  double code_m = 0.0;
  double phase_cycles = 0.0;
  double doppler_hz = 0.0;
  bool lli = false;  ///< LLI bit 0
};

/// One satellite at one antenna and epoch.
struct SimulatedSatellite {
  gnss::SatelliteId sat;
  double elevation_rad = 0.0;
  /// Per signal of the model (RinexObservationModel::signals()); empty for signals of other
  /// systems or without an ephemeris.
  std::vector<std::optional<SimulatedValue>> values;
};

struct InjectedSlip {
  std::size_t antenna = 0;  ///< 0-based
  std::size_t epoch = 0;    ///< GNSS epoch index
  gnss::SatelliteId sat;
  gnss::SignalId signal;
  int cycles = 0;
  bool lli = false;
};

class RinexObservationModel {
 public:
  /// For a validated scenario with [rinex], `epochs` GNSS epochs; `nav` must outlive the model.
  /// Throws InputError naming the navigation file when it has no GPS Klobuchar coefficients.
  RinexObservationModel(const Scenario& scenario, const gnss::NavData& nav, std::size_t epochs);

  const std::vector<SimulatedSignal>& signals() const { return signals_; }
  /// dt_r of antenna `antenna` at the tag t seconds from the start, s.
  double receiver_clock_s(std::size_t antenna, double t_s) const;
  double clock_bias_s(std::size_t antenna) const { return clock_bias_s_[antenna]; }
  double clock_drift(std::size_t antenna) const { return clock_drift_[antenna]; }

  /// The observations of antenna `antenna` at epoch `epoch` tagged `tag` (GPST), received at
  /// the true instant tag - dt_r at ECEF position `x` (m) moving at `v` (m/s). Epochs of one
  /// antenna must come in increasing order.
  std::vector<SimulatedSatellite> observe(std::size_t antenna, std::size_t epoch, const Time& tag,
                                          const Eigen::Vector3d& x, const Eigen::Vector3d& v);

  /// Satellites with an ephemeris for the first signal of their system above the mask at
  /// position x (ECEF, m) at GPST t.
  int satellites_in_view(const Time& t, const Eigen::Vector3d& x) const;

  /// The slips injected so far.
  const std::vector<InjectedSlip>& slips() const { return slips_; }

 private:
  struct Track {  // one receiver's satellite and signal
    double code_u = 0.0, phase_u = 0.0;  // unit Gauss-Markov states
    std::optional<double> last_s;        // time of the last update, s from the start
    int slipped_cycles = 0;
  };
  using Key = std::tuple<std::size_t, gnss::SatelliteId, std::size_t>;  // antenna, satellite, signal

  double ambiguity_cycles(const Key& key) const;

  const RinexConfig& config_;
  std::uint64_t seed_;
  Time start_gpst_;
  gnss::EphemerisStore store_;
  gnss::KlobucharCoefficients klobuchar_;
  std::vector<SimulatedSignal> signals_;
  std::vector<gnss::SatelliteId> satellites_;
  std::vector<double> clock_bias_s_, clock_drift_;
  std::vector<Random> noise_, multipath_, slip_draws_;
  std::vector<std::set<std::size_t>> slip_epochs_;
  std::vector<std::set<gnss::SatelliteId>> previous_;
  std::map<Key, Track> tracks_;
  std::vector<InjectedSlip> slips_;
};

}  // namespace attcal::sim
