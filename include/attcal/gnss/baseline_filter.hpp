// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Carrier-phase baselines from antenna 1 to every other antenna, all in one Kalman filter over
/// epochs (double_difference.hpp gives the measurements).
///
/// State: the baselines b_a = x_a - x_1 (ECEF, m, a = 2..N) and, per antenna a, satellite and
/// signal, the between-receiver single-difference ambiguity N_a^s (cycles); on baselines of a
/// kilometre and more also ionospheric delays (6). A phase DD of
/// (1) in double_difference.hpp is modelled as
///   DD_a^s = DD rho(b_a) + lambda_s N_a^s - lambda_r N_a^r + e                           (5)
/// (lambda_s = lambda_r but on GLONASS's FDMA carriers, where each satellite has its own) and a
/// code DD as DD rho(b_a) + e, linearised at the predicted baseline with (2). Single-
/// difference ambiguities make a change of reference satellite free of state changes (the DD
/// ambiguities are their differences, integers: the receivers' phase biases, in cycles, are
/// common to one signal's SD ambiguities); that common part is not observable with one
/// wavelength and stays at its initial value, and on FDMA carriers is seen only through
/// (lambda_s - lambda_r), under a millimetre a cycle. GLONASS DD ambiguities are integers when
/// the two receivers' inter-frequency phase biases are equal (receivers of one make and model,
/// RTKLIB's gloarmode "on"); unequal ones are not modelled.
///
/// Ionosphere (baselines of at least atmosphere_min_length_m): per antenna a and satellite s, the
/// between-receiver slant ionospheric delay of L1, I_a^s (m), is a state; a DD on a carrier of
/// wavelength lambda_s (lambda_r at the reference) gets, with kappa_s = (lambda_s / lambda_L1)^2,
///   code: + (kappa_s I_a^s - kappa_r I_a^r),  phase: - (kappa_s I_a^s - kappa_r I_a^r)         (6)
/// (first-order, 40.3 TEC / f^2 [IS-GPS-200 20.3.3.3.3.2], opposite on code and phase: the
/// ionosphere-weighted model of Schaffrin & Bock 1988, Odijk 2002). A new state starts at 0
/// with variance (ionosphere_sigma_m_per_km x length_km)^2 and walks with that variance per
/// ionosphere_random_walk_s; it is dropped with the satellite unseen for more than max_outage_s.
/// The part common to the antenna's satellites is not observable and stays at its prior.
///
/// Prediction: ambiguities are constant. Baselines: static, constant; kinematic, re-initialised
/// every epoch at the previous estimate with variance kinematic_sigma_m^2 per axis and no
/// correlation with the ambiguities (no knowledge of the motion); kinematic after a static
/// start, constant for the first static_start_s seconds and re-initialised from then on. A new ambiguity starts at
/// (SD phase - SD code / lambda) with the non-informative variance
/// ambiguity_prior_sigma_cycles^2; a phase without its code on the same signal is not used.
/// RINEX 2 phases "L1", "L2" (no tracking attribute) pair with C1, else P1, and with P2, else
/// C2, and take the code's attribute: signals G1C and G2P (process_baselines).
///
/// Update: the Kalman measurement update [Gelb 1974, Table 4.2-1] x+ = x + K (z - h),
/// K = P H^T (H P H^T + R)^-1, P+ = (I - K H) P (symmetrised; H has five non-zeros a row, seven with (6)), with R
/// the DD covariance (4), applied in turn to each block of DDs of one signal and kind (R is
/// block-diagonal in them: the same update in exact arithmetic, at less cost).
///
/// Cycle slips reset the ambiguities concerned (variance and value re-initialised): a slip
/// found on any signal of a satellite at a receiver resets every ambiguity of that satellite
/// with that receiver (antenna 1: with every antenna). The tests:
///   - loss of lock: LLI bit 0 at either receiver;
///   - geometry-free jump: per receiver and satellite, GF = lambda_1 L_1 - lambda_2 L_2 (m) of
///     its first two signals (in SignalId order; compared only when both epochs have the same two) changes by more than gf_slip_threshold_m between consecutive epochs
///     (the ionosphere changes GF by millimetres per second);
///   - phase jump: per receiver, satellite and signal, the phase change differs from the one the
///     mean Doppler predicts, |dL + (D_prev + D) / 2 dt| (cycles; RINEX phase grows with the
///     range, Doppler is positive approaching), by more than doppler_slip_threshold_cycles;
///   - an outage: a signal back after missing epochs whose phase neither test could check
///     across the gap (no Doppler at either end, no second frequency), or one unseen for
///     more than max_outage_s.
///
/// Integer resolution (lambda.hpp): the DD ambiguities a = T N of the epoch's phase DDs (T of
/// +-1), their float covariance Q_aa = T P_NN T^T; LAMBDA's best and second-best candidates
/// are accepted when the ratio of their squared norms is at least ratio_threshold and, with a
/// surveyed hull (rigid_body), the baselines fixed on the best pass the rigid-body test of
/// rigid_body_check.hpp. When the full set fails either, the ambiguity of largest float variance is left out and the rest tried
/// again (partial fixing), as long as every baseline with phases at the epoch keeps ambiguities
/// of 4 satellite pairs (s, r) (the fewest lines of sight whose fixed phases over-determine its
/// 3 coordinates; one pair's ambiguities on several signals fix a single direction, and a
/// baseline fixed in fewer directions takes the rest from the float solution); an epoch
/// where one has fewer is not fixed. The fixed
/// baselines are conditioned on the integers [Teunissen 1995, eq. 8]:
///   b_fixed = b - P_bN T^T Q_aa^-1 (a_float - a_fixed),
///   P_b,fixed = P_bb - P_bN T^T Q_aa^-1 T P_Nb.
///
/// What the accepted integers do next (ambiguity_mode, RTKLIB's pos2-armode):
///   - continuous: nothing; the float filter goes on alone;
///   - fix-and-hold: they are fed back as observations of the float filter, a_S = T_S N with
///     variance sigma_h^2 (hold_variance_cycles2) each, by the update above with H = T_S,
///     z = a_fixed, R = sigma_h^2 I:
///       x+ = x + P T_S^T (Q_s + R)^-1 (a_fixed - a_float),  P+ = P - P T_S^T (Q_s + R)^-1 T_S P.   (7)
///     The float ambiguities then carry the phases' precision instead of the code's, whose
///     multipath, correlated over tens of seconds, the filter weights as white noise: an
///     ambiguity reset after a slip is resolved against held neighbours, where in continuous
///     mode the whole set's float estimate, optimistic by that correlation, is searched again
///     and weak partial sets can pass the ratio test with a wrong baseline.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/core/tally.hpp"
#include "attcal/gnss/double_difference.hpp"
#include "attcal/gnss/read_report.hpp"
#include "attcal/gnss/rigid_body_check.hpp"
#include "attcal/time/time.hpp"

namespace attcal::gnss {

/// What becomes of accepted integers (the file's comment above; RTKLIB's pos2-armode).
enum class AmbiguityMode {
  continuous,    ///< not fed back to the float filter
  fix_and_hold,  ///< fed back as observations of the float filter, (7)
};

struct BaselineFilterOptions {
  DdWeighting weighting;
  /// Each antenna's line of sight above antenna 1's local level (its SPP position), [0, pi/2).
  double elevation_mask_rad = deg_to_rad(15.0);
  /// Systems used (system_index()); SBAS is not supported (validate() rejects it). GLONASS
  /// needs receivers with equal inter-frequency phase biases, (5).
  std::array<bool, kSystemCount> systems{true, true, true, true, true, false, false};
  /// Signals used, as to_string(SignalId) ("G1C", "E5Q"); empty: every signal with both code and
  /// phase in the files.
  std::vector<std::string> signals;
  bool kinematic = true;           ///< baselines re-initialised every epoch (else static)
  /// With kinematic: the antennas stand still for this long from the first epoch, s (>= 0): the
  /// baselines are static until then and kinematic after (the paper's 20 minutes at the dock,
  /// whose fixed integers, held, carry into the voyage).
  double static_start_s = 0.0;
  double kinematic_sigma_m = 30.0; ///< per axis, m (> 0)
  double ratio_threshold = 3.0;    ///< of the second-best to the best squared norm (>= 1)
  AmbiguityMode ambiguity_mode = AmbiguityMode::fix_and_hold;
  /// sigma_h^2 of (7), cycles^2 (> 0): RTKLIB's VAR_HOLDAMB.
  double hold_variance_cycles2 = 0.001;
  double gf_slip_threshold_m = 0.05;           ///< > 0
  double doppler_slip_threshold_cycles = 1.0;  ///< > 0
  /// An ambiguity unobserved for longer is dropped; one back sooner is kept when the slip tests
  /// ran across the gap, s (> 0).
  double max_outage_s = 5.0;
  /// Standard deviation of a new single-difference ambiguity about (SD phase - SD code /
  /// lambda), cycles (> 0): non-informative against the code DDs of its first epoch, which
  /// would otherwise count twice (RTKLIB's std-bias default).
  double ambiguity_prior_sigma_cycles = 30.0;
  /// Epochs of two receivers are partners when their tags differ by at most this, s (> 0).
  double pairing_tolerance_s = 0.1;
  /// process_baselines models the troposphere (Saastamoinen, each antenna at its own height and
  /// elevation) when the longest baseline of the first epoch with every single-point position
  /// is at least this long, m (>= 0; 0 always, infinity never). Below 1 km the differential
  /// delay of antennas at similar heights is under a millimetre and the model is left out.
  double atmosphere_min_length_m = 1000.0;
  /// On a baseline at least atmosphere_min_length_m long (its initial length at the antenna's
  /// first epoch with observations), the between-receiver ionospheric delays are states (6):
  /// their prior standard deviation per km of baseline, m/km (>= 0). The default, 2 mm/km,
  /// is the 2 ppm of a mid-latitude differential ionosphere in quiet conditions (Wanninger
  /// 1993, 1-2 ppm; RTKLIB's relative mode leaves it unmodelled).
  double ionosphere_sigma_m_per_km = 0.002;
  /// The ionospheric states' random walk: their variance grows by the prior's every this many
  /// seconds, s (> 0): the differential ionosphere of a static pair drifts over hours.
  double ionosphere_random_walk_s = 3600.0;
  /// The surveyed hull (rigid_body_check.hpp): a candidate set that passes the ratio test is
  /// accepted only when its fixed baselines also pass the rigid-body test; one that fails it is
  /// counted (BaselineEpoch::rigid_body_rejections) and partial fixing goes on as after a failed
  /// ratio. Absent: no such test. Its bf_m must have one entry per antenna.
  std::optional<RigidBody> rigid_body;

  std::string validate() const;
};

/// The slips found and ambiguities reset so far.
struct SlipCounts {
  std::size_t lli = 0, geometry_free = 0, doppler = 0, outage = 0;
};

/// One epoch's solution.
struct BaselineEpoch {
  Time time;  ///< antenna 1's time tag, GPST
  /// Antenna 1's single-point position at this epoch, ECEF, m (process_baselines; zero from
  /// BaselineFilter::update, which is given the geometry instead).
  Eigen::Vector3d antenna1_ecef_m = Eigen::Vector3d::Zero();
  /// Per antenna (index 0 antenna 1): the 1-based line of its epoch record in its observation
  /// file, 0 where it has none at this epoch (process_baselines; empty from update).
  std::vector<std::size_t> lines;
  /// Per antenna 2..N (index 0 is antenna 2): whether it had observations at this epoch.
  std::vector<bool> present;
  std::vector<Eigen::Vector3d> float_ecef_m;   ///< b_a, ECEF, m
  Eigen::MatrixXd float_covariance_m2;         ///< joint, 3(N-1) square, ECEF, m^2
  /// A set of integers was accepted; the baselines of the antennas with phases at this epoch
  /// (baseline_fixed) are conditioned on them.
  bool fixed = false;
  std::vector<bool> baseline_fixed;            ///< per antenna 2..N
  /// When fixed, b_fixed of every baseline (those not in baseline_fixed keep their float
  /// value up to their correlation with the fixed ones).
  std::vector<Eigen::Vector3d> fixed_ecef_m;
  Eigen::MatrixXd fixed_covariance_m2;         ///< when fixed
  double ratio = 0.0;   ///< of the full set: second-best / best squared norm (0 when no search)
  double fixed_ratio = 0.0;    ///< of the set fixed (when fixed)
  /// Candidate sets that passed the ratio test and failed the rigid-body test at this epoch.
  int rigid_body_rejections = 0;
  int ambiguities = 0;  ///< DD ambiguities of the epoch
  int ambiguities_fixed = 0;   ///< of which fixed (all of them, or a partial set)
  int phase_dd = 0, code_dd = 0;
  int unpaired_observations = 0;  ///< DoubleDifferences::unpaired

  /// Baseline of antenna index a (1..N-1): fixed when baseline_fixed, else float, ECEF, m.
  const Eigen::Vector3d& best(int a) const {
    const auto i = static_cast<std::size_t>(a - 1);
    return baseline_fixed[i] ? fixed_ecef_m[i] : float_ecef_m[i];
  }
  /// The joint covariance of the epoch's estimate: fixed when the epoch fixed, else float.
  const Eigen::MatrixXd& covariance() const { return fixed ? fixed_covariance_m2 : float_covariance_m2; }
};

class BaselineFilter {
 public:
  /// `antennas` >= 2. Throws InputError when the options are invalid.
  BaselineFilter(int antennas, BaselineFilterOptions options);

  /// Processes one epoch: observations per antenna (index 0 antenna 1; an antenna without data
  /// at this epoch has an empty list), each with the geometry at the antenna's position
  /// x_1 + predicted_baseline(a); `initial_baselines_ecef_m` (N-1, m) start baselines not yet
  /// estimated (e.g. from single-point positions).
  BaselineEpoch update(const Time& t, const std::vector<AntennaObservations>& antennas,
                       const std::vector<Eigen::Vector3d>& initial_baselines_ecef_m);

  /// The baseline of antenna index a (1..N-1) at which the next epoch's geometry is computed;
  /// nullopt before the first update.
  std::optional<Eigen::Vector3d> predicted_baseline(int a) const;

  const SlipCounts& slips() const { return slips_; }
  const BaselineFilterOptions& options() const { return options_; }

 private:
  struct AmbiguityKey {
    int antenna;
    SatelliteId sat;
    SignalId signal;
    friend auto operator<=>(const AmbiguityKey&, const AmbiguityKey&) = default;
  };
  struct History {  // of one receiver's signal at the previous epoch
    Time time;
    double phase_cycles, doppler_hz;
  };
  void detect_slips(const Time& t, const std::vector<AntennaObservations>& antennas,
                    std::vector<std::map<SatelliteId, bool>>& slipped,
                    std::vector<std::set<std::pair<SatelliteId, SignalId>>>& checked);
  int add_state(double value, double variance);
  /// (7) for the fixed subset: pt_s = P T_S^T (n x p), q_s = T_S P T_S^T, misclosure =
  /// a_fixed - T_S x (cycles).
  void hold(const Eigen::MatrixXd& pt_s, const Eigen::MatrixXd& q_s, const Eigen::VectorXd& misclosure);
  void remove_states(const std::vector<int>& indices);

  int antennas_;
  BaselineFilterOptions options_;
  bool started_ = false;
  Time start_;  // of the first epoch
  Eigen::VectorXd x_;
  Eigen::MatrixXd p_;
  std::map<AmbiguityKey, int> ambiguity_index_;  // state index
  std::map<AmbiguityKey, Time> last_seen_;
  std::vector<std::optional<double>> ionosphere_sigma_m_;  // per antenna index; 0: not estimated
  std::map<std::pair<int, SatelliteId>, int> ionosphere_index_;  // state index
  std::map<std::pair<int, SatelliteId>, Time> ionosphere_seen_;
  std::map<std::pair<int, std::pair<SatelliteId, SignalId>>, History> history_;
  struct GfHistory {  // of one receiver's satellite at the previous epoch
    Time time;
    SignalId first, second;
    double gf_m;
  };
  std::map<std::pair<int, SatelliteId>, GfHistory> gf_history_;
  std::optional<Time> previous_;
  SlipCounts slips_;
};

/// Why an epoch record of an observation file gave the filter nothing (BaselineRunCounts::unused).
inline constexpr std::string_view kEventRecord = "event record (no observations)";
inline constexpr std::string_view kNoAntenna1Partner = "no antenna-1 epoch within the pairing tolerance";
inline constexpr std::string_view kNoPosition = "no single-point position";
inline constexpr std::string_view kNoAntenna1Position = "antenna 1 has no single-point position at this epoch";
inline constexpr std::string_view kNoUsableObservation = "no usable observation (elevation mask, systems, signals)";

/// What became of the epochs of a set of RINEX observation files.
struct BaselineRunCounts {
  std::vector<std::size_t> observation_epochs;  ///< per antenna, epochs with observations read
  std::vector<std::size_t> event_epochs;        ///< per antenna, event / cycle-slip records (no observations)
  /// Per antenna 2..N: its epochs with no antenna-1 epoch within the pairing tolerance, and
  /// antenna 1's epochs with no epoch of it.
  std::vector<std::size_t> without_antenna1_partner, antenna1_without_partner;
  std::size_t processed = 0;             ///< antenna-1 epochs given to the filter
  std::size_t no_position_antenna1 = 0;  ///< antenna-1 epochs without a single-point solution
  std::vector<std::size_t> no_position;  ///< per antenna 2..N: paired epochs without its SPP (left out)
  /// Per antenna (index 0 antenna 1): its epoch records that are in no BaselineEpoch (antenna 1:
  /// in none; antenna a: not present in any), by reason (kEventRecord ...), with their lines.
  /// With the readers' reports every record is accounted for: records read = epochs used +
  /// unused + the report's rejected records.
  std::vector<RejectionTally> unused;
  std::vector<ReadReport> reports;  ///< per antenna: its reader's skipped records and messages
  SlipCounts slips;
};

struct BaselineRun {
  std::vector<BaselineEpoch> epochs;
  BaselineRunCounts counts;
  Eigen::Vector3d antenna1_mean_ecef_m = Eigen::Vector3d::Zero();  ///< mean SPP of antenna 1, m
  bool troposphere = false;  ///< modelled (BaselineFilterOptions::atmosphere_min_length_m)
};

/// Called after each antenna-1 epoch, and once when every file has been read, with the bytes of
/// the observation files read so far and their sizes (for a progress display); may be empty.
using ObservationProgress = std::function<void(std::uint64_t bytes_read, std::uint64_t bytes_total)>;

/// The baselines of antennas 2..N (observation files obs[1..]) to antenna 1 (obs[0]) with the
/// broadcast ephemerides of `nav` (merged), epoch by epoch; the single-point solutions (antenna
/// 1's position, the receivers' clocks) use the options' systems and elevation mask. Throws
/// InputError for unreadable files or invalid options.
BaselineRun process_baselines(const std::vector<std::string>& obs, const std::vector<std::string>& nav,
                              const BaselineFilterOptions& options = {}, const ObservationProgress& progress = {});

}  // namespace attcal::gnss
