// SPDX-License-Identifier: MIT
#include "attcal/gnss/baseline_filter.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "attcal/core/error.hpp"
#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/lambda.hpp"
#include "attcal/gnss/rigid_body_check.hpp"
#include "attcal/gnss/signals.hpp"

namespace attcal::gnss {
namespace {

constexpr double kC = constants::kSpeedOfLight;
const double kLambdaL1 = kC / *carrier_frequency_hz(System::gps, '1');  // the L1 of (6), m

}  // namespace

std::string BaselineFilterOptions::validate() const {
  if (systems[static_cast<std::size_t>(system_index(System::sbas))]) return "SBAS is not supported";
  if (!(elevation_mask_rad >= 0.0 && elevation_mask_rad < kPi / 2)) return "elevation mask outside [0, 90) degrees";
  if (!(kinematic_sigma_m > 0.0)) return "kinematic_sigma_m must be > 0";
  if (!(static_start_s >= 0.0)) return "static_start_s must be >= 0";
  if (!(ratio_threshold >= 1.0)) return "ratio_threshold must be >= 1";
  if (!(hold_variance_cycles2 > 0.0)) return "hold_variance_cycles2 must be > 0";
  if (!(gf_slip_threshold_m > 0.0) || !(doppler_slip_threshold_cycles > 0.0)) return "slip thresholds must be > 0";
  if (!(pairing_tolerance_s > 0.0)) return "pairing_tolerance_s must be > 0";
  if (!(atmosphere_min_length_m >= 0.0)) return "atmosphere_min_length_m must be >= 0";
  if (!(ionosphere_sigma_m_per_km >= 0.0)) return "ionosphere_sigma_m_per_km must be >= 0";
  if (!(ionosphere_random_walk_s > 0.0)) return "ionosphere_random_walk_s must be > 0";
  if (!(max_outage_s > 0.0)) return "max_outage_s must be > 0";
  if (!(ambiguity_prior_sigma_cycles > 0.0)) return "ambiguity_prior_sigma_cycles must be > 0";
  if (rigid_body && !(rigid_body->sigma_m >= 0.0)) return "the rigid body's sigma_m must be >= 0";
  if (rigid_body && !(rigid_body->significance > 0.0 && rigid_body->significance < 1.0))
    return "the rigid body's significance must be in (0, 1)";
  for (const double v : {weighting.phase_a_m, weighting.phase_b_m, weighting.code_a_m, weighting.code_b_m})
    if (!(v >= 0.0)) return "weights must be >= 0";
  if (!(weighting.phase_a_m + weighting.phase_b_m > 0.0) || !(weighting.code_a_m + weighting.code_b_m > 0.0))
    return "weights give a zero variance";
  return {};
}

BaselineFilter::BaselineFilter(int antennas, BaselineFilterOptions options)
    : antennas_(antennas), options_(std::move(options)) {
  if (antennas_ < 2) throw InputError("baseline filter: at least 2 antennas are needed");
  const std::string problem = options_.validate();
  if (!problem.empty()) throw InputError("baseline filter options: " + problem);
  if (options_.rigid_body && options_.rigid_body->bf_m.size() != static_cast<std::size_t>(antennas_))
    throw InputError("baseline filter: the rigid body has " + std::to_string(options_.rigid_body->bf_m.size()) +
                     " antennas, the observations " + std::to_string(antennas_));
  ionosphere_sigma_m_.resize(static_cast<std::size_t>(antennas_));
}

// (7): the fixed a_S as observations of T_S x with variance sigma_h^2 I, a Kalman update
// (Gelb Table 4.2-1) with H P H^T = Q_s and P H^T = P T_S^T; with Q_s + R = L L^T and
// W = L^-1 T_S P: x += W^T L^-1 (a_fixed - a_s), P -= W^T W.
void BaselineFilter::hold(const Eigen::MatrixXd& pt_s, const Eigen::MatrixXd& q_s, const Eigen::VectorXd& misclosure) {
  Eigen::MatrixXd s = q_s;
  s.diagonal().array() += options_.hold_variance_cycles2;
  const Eigen::LLT<Eigen::MatrixXd> sl(s);
  const Eigen::MatrixXd w = sl.matrixL().solve(pt_s.transpose());
  x_.noalias() += w.transpose() * sl.matrixL().solve(misclosure);
  p_.selfadjointView<Eigen::Lower>().rankUpdate(w.transpose(), -1.0);  // the lower half
  p_.triangularView<Eigen::StrictlyUpper>() = p_.transpose().eval();
}

std::optional<Eigen::Vector3d> BaselineFilter::predicted_baseline(int a) const {
  if (!started_ || a < 1 || a >= antennas_) return std::nullopt;
  return x_.segment<3>(3 * (a - 1));
}

int BaselineFilter::add_state(double value, double variance) {
  const auto n = x_.size();
  x_.conservativeResize(n + 1);
  x_(n) = value;
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n + 1, n + 1);
  p.topLeftCorner(n, n) = p_;
  p(n, n) = variance;
  p_ = std::move(p);
  return static_cast<int>(n);
}

void BaselineFilter::remove_states(const std::vector<int>& indices) {
  if (indices.empty()) return;
  const std::set<int> drop(indices.begin(), indices.end());
  std::vector<int> keep;
  std::vector<int> new_index(static_cast<std::size_t>(x_.size()), -1);
  for (int i = 0; i < static_cast<int>(x_.size()); ++i) {
    if (drop.count(i)) continue;
    new_index[static_cast<std::size_t>(i)] = static_cast<int>(keep.size());
    keep.push_back(i);
  }
  const auto m = static_cast<Eigen::Index>(keep.size());
  Eigen::VectorXd x(m);
  Eigen::MatrixXd p(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    x(i) = x_(keep[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < m; ++j) p(i, j) = p_(keep[static_cast<std::size_t>(i)], keep[static_cast<std::size_t>(j)]);
  }
  x_ = std::move(x);
  p_ = std::move(p);
  auto remap = [&](auto& index) {
    for (auto it = index.begin(); it != index.end();) {
      const int ni = new_index[static_cast<std::size_t>(it->second)];
      if (ni < 0) {
        it = index.erase(it);
      } else {
        it->second = ni;
        ++it;
      }
    }
  };
  remap(ambiguity_index_);
  remap(ionosphere_index_);
}

void BaselineFilter::detect_slips(const Time& t, const std::vector<AntennaObservations>& antennas,
                                  std::vector<std::map<SatelliteId, bool>>& slipped,
                                  std::vector<std::set<std::pair<SatelliteId, SignalId>>>& checked) {
  slipped.assign(antennas.size(), {});
  checked.assign(antennas.size(), {});
  auto recent = [&](const Time& then) { return seconds_between(t, then) <= options_.max_outage_s; };
  for (int k = 0; k < static_cast<int>(antennas.size()); ++k) {
    auto& flags = slipped[static_cast<std::size_t>(k)];
    std::map<SatelliteId, std::vector<const UndifferencedObservation*>> by_sat;
    for (const auto& o : antennas[static_cast<std::size_t>(k)].observations) {
      if (std::isnan(o.phase_cycles)) continue;
      by_sat[o.sat].push_back(&o);
      // Loss of lock.
      if (o.lli & 1) {
        if (!flags[o.sat]) ++slips_.lli;
        flags[o.sat] = true;
      }
      // Phase jump against the Doppler.
      const auto key = std::make_pair(k, std::make_pair(o.sat, o.signal));
      const auto h = history_.find(key);
      if (h != history_.end() && recent(h->second.time) && !std::isnan(o.doppler_hz) &&
          !std::isnan(h->second.doppler_hz)) {
        checked[static_cast<std::size_t>(k)].insert({o.sat, o.signal});
        const double dt = seconds_between(t, h->second.time);
        const double jump = (o.phase_cycles - h->second.phase_cycles) + 0.5 * (o.doppler_hz + h->second.doppler_hz) * dt;
        if (std::abs(jump) > options_.doppler_slip_threshold_cycles) {
          if (!flags[o.sat]) ++slips_.doppler;
          flags[o.sat] = true;
        }
      }
      history_[key] = {t, o.phase_cycles, o.doppler_hz};
    }
    // Geometry-free jump, on the satellite's first two phases (by signal), compared only with
    // the same two signals at the previous epoch.
    for (auto& [sat, list] : by_sat) {
      if (list.size() < 2) continue;
      std::sort(list.begin(), list.end(), [](const auto* x, const auto* y) { return x->signal < y->signal; });
      const double gf = list[0]->wavelength_m * list[0]->phase_cycles - list[1]->wavelength_m * list[1]->phase_cycles;
      const GfHistory now{t, list[0]->signal, list[1]->signal, gf};
      const auto key = std::make_pair(k, sat);
      const auto h = gf_history_.find(key);
      if (h != gf_history_.end() && recent(h->second.time) && h->second.first == now.first &&
          h->second.second == now.second) {
        checked[static_cast<std::size_t>(k)].insert({sat, now.first});
        checked[static_cast<std::size_t>(k)].insert({sat, now.second});
        if (std::abs(gf - h->second.gf_m) > options_.gf_slip_threshold_m) {
          if (!flags[sat]) ++slips_.geometry_free;
          flags[sat] = true;
        }
      }
      gf_history_[key] = now;
    }
  }
}

BaselineEpoch BaselineFilter::update(const Time& t, const std::vector<AntennaObservations>& antennas,
                                     const std::vector<Eigen::Vector3d>& initial_baselines_ecef_m) {
  if (static_cast<int>(antennas.size()) != antennas_ ||
      static_cast<int>(initial_baselines_ecef_m.size()) != antennas_ - 1)
    throw InputError("baseline filter: an epoch needs one observation list per antenna and N-1 initial baselines");
  const int nb = 3 * (antennas_ - 1);
  // Prediction.
  if (!started_) {
    x_ = Eigen::VectorXd::Zero(nb);
    for (int a = 1; a < antennas_; ++a) x_.segment<3>(3 * (a - 1)) = initial_baselines_ecef_m[static_cast<std::size_t>(a - 1)];
    p_ = Eigen::MatrixXd::Identity(nb, nb) * options_.kinematic_sigma_m * options_.kinematic_sigma_m;
    started_ = true;
    start_ = t;
  } else if (options_.kinematic && !(seconds_between(t, start_) < options_.static_start_s)) {
    p_.topRows(nb).setZero();
    p_.leftCols(nb).setZero();
    p_.topLeftCorner(nb, nb) = Eigen::MatrixXd::Identity(nb, nb) * options_.kinematic_sigma_m * options_.kinematic_sigma_m;
  }

  // Ionosphere (6): decided per antenna at its first epoch with observations; the random walk.
  for (int a = 1; a < antennas_; ++a) {
    auto& sigma = ionosphere_sigma_m_[static_cast<std::size_t>(a)];
    if (sigma || antennas[static_cast<std::size_t>(a)].observations.empty()) continue;
    const double length_m = initial_baselines_ecef_m[static_cast<std::size_t>(a - 1)].norm();
    sigma = length_m >= options_.atmosphere_min_length_m ? options_.ionosphere_sigma_m_per_km * length_m / 1000.0 : 0.0;
  }
  if (previous_) {
    const double dt = seconds_between(t, *previous_);
    for (const auto& [key, index] : ionosphere_index_) {
      const double sigma = *ionosphere_sigma_m_[static_cast<std::size_t>(key.first)];
      p_(index, index) += sigma * sigma * dt / options_.ionosphere_random_walk_s;
    }
  }

  std::vector<std::map<SatelliteId, bool>> slipped;
  std::vector<std::set<std::pair<SatelliteId, SignalId>>> checked;
  detect_slips(t, antennas, slipped, checked);
  const DoubleDifferences dds = form_double_differences(antennas, options_.weighting);

  BaselineEpoch out;
  out.time = t;
  out.unpaired_observations = dds.unpaired;
  out.present.resize(static_cast<std::size_t>(antennas_ - 1));
  out.baseline_fixed.assign(static_cast<std::size_t>(antennas_ - 1), false);
  for (int a = 1; a < antennas_; ++a)
    out.present[static_cast<std::size_t>(a - 1)] = !antennas[static_cast<std::size_t>(a)].observations.empty();

  // Ambiguity states: those of this epoch's phase DDs (satellite and reference) are kept or
  // created; a slip at either receiver re-initialises them; one back after an outage is kept
  // when both receivers' signals passed a slip test across it, else re-initialised; one unseen
  // for more than max_outage_s is dropped.
  const auto& obs1 = antennas[0].observations;
  std::set<AmbiguityKey> wanted;
  std::map<AmbiguityKey, std::pair<const UndifferencedObservation*, const UndifferencedObservation*>> pair_of;
  for (const DoubleDifference& d : dds.dd) {
    if (d.kind != DdKind::phase) continue;
    const auto& obsa = antennas[static_cast<std::size_t>(d.antenna)].observations;
    const AmbiguityKey ks{d.antenna, d.sat, d.signal}, kr{d.antenna, d.reference, d.signal};
    wanted.insert(ks);
    wanted.insert(kr);
    pair_of[ks] = {&obsa[static_cast<std::size_t>(d.index_a_s)], &obs1[static_cast<std::size_t>(d.index_1_s)]};
    pair_of[kr] = {&obsa[static_cast<std::size_t>(d.index_a_r)], &obs1[static_cast<std::size_t>(d.index_1_r)]};
  }
  std::vector<int> drop;
  std::set<std::pair<int, SatelliteId>> ionosphere_wanted;
  for (const DoubleDifference& d : dds.dd) {
    if (ionosphere_sigma_m_[static_cast<std::size_t>(d.antenna)].value_or(0.0) <= 0.0) continue;
    ionosphere_wanted.insert({d.antenna, d.sat});
    ionosphere_wanted.insert({d.antenna, d.reference});
  }
  for (const auto& key : ionosphere_wanted) ionosphere_seen_[key] = t;
  for (auto it = ionosphere_seen_.begin(); it != ionosphere_seen_.end();) {
    if (seconds_between(t, it->second) > options_.max_outage_s) {
      const auto index = ionosphere_index_.find(it->first);
      if (index != ionosphere_index_.end()) drop.push_back(index->second);
      it = ionosphere_seen_.erase(it);
    } else {
      ++it;
    }
  }
  for (const auto& [key, index] : ambiguity_index_) {
    const Time& seen = last_seen_.at(key);
    if (!wanted.count(key)) {
      if (seconds_between(t, seen) > options_.max_outage_s) drop.push_back(index);
      continue;
    }
    const bool slip = slipped[0][key.sat] || slipped[static_cast<std::size_t>(key.antenna)][key.sat];
    const bool bridged = previous_ && seen == *previous_;
    const bool tested = checked[0].count({key.sat, key.signal}) && checked[static_cast<std::size_t>(key.antenna)].count({key.sat, key.signal});
    if (slip) {
      drop.push_back(index);
    } else if (!bridged && !tested) {
      drop.push_back(index);
      ++slips_.outage;
    }
  }
  remove_states(drop);
  for (const auto& key : wanted) last_seen_[key] = t;
  for (auto it = last_seen_.begin(); it != last_seen_.end();) {  // forget the dropped
    if (ambiguity_index_.count(it->first) || wanted.count(it->first)) {
      ++it;
    } else {
      it = last_seen_.erase(it);
    }
  }
  for (const auto& key : wanted) {
    if (ambiguity_index_.count(key)) continue;
    const auto [oa, o1] = pair_of.at(key);
    const double lambda = oa->wavelength_m;
    // (SD phase - SD code / lambda): the receivers' clocks cancel; the variance is the
    // non-informative prior (this epoch's code DDs then bring the code's information once).
    const double value = (oa->phase_cycles - o1->phase_cycles) - (oa->code_m - o1->code_m) / lambda;
    const double variance = options_.ambiguity_prior_sigma_cycles * options_.ambiguity_prior_sigma_cycles;
    ambiguity_index_[key] = add_state(value, variance);
  }
  for (const auto& key : ionosphere_wanted) {
    if (ionosphere_index_.count(key)) continue;
    const double sigma = *ionosphere_sigma_m_[static_cast<std::size_t>(key.first)];
    ionosphere_index_[key] = add_state(0.0, sigma * sigma);
  }

  // Measurement update (5), one block of DDs at a time: DDs of different signals or kinds are
  // uncorrelated (double_difference.hpp), and the sequential update by uncorrelated groups of
  // measurements is the batch update [Gelb 1974, sec. 4.2] in n^2 m + n sum m_b^2 operations
  // instead of n m^2 (m DDs in blocks of m_b, n states).
  const auto m = static_cast<Eigen::Index>(dds.dd.size());
  const auto n = x_.size();
  if (m > 0) {
    // H has at most seven non-zeros a row (the baseline's three, +-lambda for two ambiguities,
    // +-kappa for two ionospheric delays (6)):
    // P H^T and H P H^T are formed from them.
    struct Row {
      int col = 0, is = -1, ir = -1, io_s = -1, io_r = -1;
      double lambda_s = 0.0, lambda_r = 0.0;  // of (5)
      double kappa_s = 0.0, kappa_r = 0.0;    // +-kappa of (6), code +, phase -
      Eigen::Vector3d design;
      // The ambiguity and ionosphere part of H's row times a state vector, and the whole row.
      double ambiguities_and_ionosphere(const Eigen::VectorXd& x) const {
        double h = 0.0;
        if (is >= 0) h += lambda_s * x(is) - lambda_r * x(ir);
        if (io_s >= 0) h += kappa_s * x(io_s) - kappa_r * x(io_r);
        return h;
      }
      double times(const Eigen::VectorXd& x) const { return design.dot(x.segment<3>(col)) + ambiguities_and_ionosphere(x); }
    };
    std::vector<Row> rows(static_cast<std::size_t>(m));
    Eigen::VectorXd v(m);  // innovations at the predicted state
    std::map<std::pair<DdKind, SignalId>, std::vector<Eigen::Index>> blocks;
    for (Eigen::Index i = 0; i < m; ++i) {
      const DoubleDifference& d = dds.dd[static_cast<std::size_t>(i)];
      Row& r = rows[static_cast<std::size_t>(i)];
      r.col = 3 * (d.antenna - 1);
      r.design = d.design;
      if (d.kind == DdKind::phase) {
        r.is = ambiguity_index_.at({d.antenna, d.sat, d.signal});
        r.ir = ambiguity_index_.at({d.antenna, d.reference, d.signal});
        r.lambda_s = d.wavelength_m;
        r.lambda_r = d.reference_wavelength_m;
        ++out.phase_dd;
      } else {
        ++out.code_dd;
      }
      const auto io_s = ionosphere_index_.find({d.antenna, d.sat});
      if (io_s != ionosphere_index_.end()) {
        r.io_s = io_s->second;
        r.io_r = ionosphere_index_.at({d.antenna, d.reference});
        const double sign = d.kind == DdKind::code ? 1.0 : -1.0;
        r.kappa_s = sign * std::pow(d.wavelength_m / kLambdaL1, 2);
        r.kappa_r = sign * std::pow(d.reference_wavelength_m / kLambdaL1, 2);
      }
      // computed_m is the range at the predicted baseline: H's baseline part adds nothing there.
      v(i) = d.observed_m - (d.computed_m + r.ambiguities_and_ionosphere(x_));
      blocks[{d.kind, d.signal}].push_back(i);
    }
    const Eigen::VectorXd x_predicted = x_;
    for (const auto& [kind_signal, index] : blocks) {
      const auto mb = static_cast<Eigen::Index>(index.size());
      const Eigen::VectorXd dx = x_ - x_predicted;
      Eigen::VectorXd vb(mb);
      Eigen::MatrixXd ph(n, mb);  // P H_b^T
      for (Eigen::Index k = 0; k < mb; ++k) {
        const Row& r = rows[static_cast<std::size_t>(index[static_cast<std::size_t>(k)])];
        vb(k) = v(index[static_cast<std::size_t>(k)]) - r.times(dx);  // at the state the blocks before left
        ph.col(k) = p_.middleCols<3>(r.col) * r.design;
        if (r.is >= 0) ph.col(k) += r.lambda_s * p_.col(r.is) - r.lambda_r * p_.col(r.ir);
        if (r.io_s >= 0) ph.col(k) += r.kappa_s * p_.col(r.io_s) - r.kappa_r * p_.col(r.io_r);
      }
      Eigen::MatrixXd s = dds.covariance_m2(index, index);  // H_b P H_b^T + R_b
      for (Eigen::Index k = 0; k < mb; ++k) {
        const Row& r = rows[static_cast<std::size_t>(index[static_cast<std::size_t>(k)])];
        Eigen::RowVectorXd hp = r.design.transpose() * ph.middleRows<3>(r.col);
        if (r.is >= 0) hp += r.lambda_s * ph.row(r.is) - r.lambda_r * ph.row(r.ir);
        if (r.io_s >= 0) hp += r.kappa_s * ph.row(r.io_s) - r.kappa_r * ph.row(r.io_r);
        s.row(k) += hp;
      }
      s = (0.5 * (s + s.transpose())).eval();  // eval: the sum must not read what it overwrites
      const Eigen::LLT<Eigen::MatrixXd> sl(s);
      x_ += ph * sl.solve(vb);  // K v, K = P H_b^T S_b^-1
      // The state columns C the block's rows touch: a block of code DDs has only its baselines'
      // (and ionospheric) ones, fewer than its rows, and then K H_b P = P_C G P_C^T with H_b =
      // H_C E_C and G = H_C^T S_b^-1 H_C, of rank |C| instead of m_b.
      std::vector<Eigen::Index> columns;
      for (const Eigen::Index i : index) {
        const Row& r = rows[static_cast<std::size_t>(i)];
        for (int c = 0; c < 3; ++c) columns.push_back(r.col + c);
        for (const int c : {r.is, r.ir, r.io_s, r.io_r})
          if (c >= 0) columns.push_back(c);
      }
      std::sort(columns.begin(), columns.end());
      columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
      const auto nc = static_cast<Eigen::Index>(columns.size());
      if (nc < mb) {
        Eigen::MatrixXd hc = Eigen::MatrixXd::Zero(mb, nc);
        const auto at = [&](Eigen::Index state) {
          return std::lower_bound(columns.begin(), columns.end(), state) - columns.begin();
        };
        for (Eigen::Index k = 0; k < mb; ++k) {
          const Row& r = rows[static_cast<std::size_t>(index[static_cast<std::size_t>(k)])];
          hc.block<1, 3>(k, at(r.col)) = r.design.transpose();
          if (r.is >= 0) hc(k, at(r.is)) += r.lambda_s, hc(k, at(r.ir)) -= r.lambda_r;
          if (r.io_s >= 0) hc(k, at(r.io_s)) += r.kappa_s, hc(k, at(r.io_r)) -= r.kappa_r;
        }
        const Eigen::MatrixXd pc = p_(Eigen::all, columns);
        const Eigen::MatrixXd g = hc.transpose() * sl.solve(hc);
        p_.noalias() -= (pc * g) * pc.transpose();
      } else {
        p_.noalias() -= sl.solve(ph.transpose()).transpose() * ph.transpose();  // (I - K H_b) P
      }
    }
    p_ = (0.5 * (p_ + p_.transpose())).eval();
  }

  out.float_ecef_m.resize(static_cast<std::size_t>(antennas_ - 1));
  for (int a = 1; a < antennas_; ++a) out.float_ecef_m[static_cast<std::size_t>(a - 1)] = x_.segment<3>(3 * (a - 1));
  out.float_covariance_m2 = p_.topLeftCorner(nb, nb);

  // Integer resolution of the epoch's DD ambiguities a = T N.
  std::vector<std::pair<int, int>> t_rows;  // (state of N_s, state of N_r)
  std::vector<int> t_antenna;                // the antenna of each
  std::vector<std::pair<SatelliteId, SatelliteId>> t_pair;  // its (satellite, reference)
  for (const DoubleDifference& d : dds.dd)
    if (d.kind == DdKind::phase)
      t_antenna.push_back(d.antenna), t_pair.emplace_back(d.sat, d.reference), t_rows.emplace_back(ambiguity_index_.at({d.antenna, d.sat, d.signal}), ambiguity_index_.at({d.antenna, d.reference, d.signal}));
  out.ambiguities = static_cast<int>(t_rows.size());
  if (t_rows.size() >= 4) {
    const auto na = static_cast<Eigen::Index>(t_rows.size());
    // T has +1 and -1 a row: a = T x, Q_aa = T P T^T and P_bN T^T from P's elements.
    Eigen::VectorXd a_float(na);
    Eigen::MatrixXd q_aa(na, na), pt(n, na);
    for (Eigen::Index i = 0; i < na; ++i) {
      const auto [si, ri] = t_rows[static_cast<std::size_t>(i)];
      a_float(i) = x_(si) - x_(ri);
      pt.col(i) = p_.col(si) - p_.col(ri);
    }
    for (Eigen::Index j = 0; j < na; ++j) {
      const auto [sj, rj] = t_rows[static_cast<std::size_t>(j)];
      q_aa.row(j) = pt.row(sj) - pt.row(rj);
    }
    q_aa = (0.5 * (q_aa + q_aa.transpose())).eval();
    // The full set first; while it fails the ratio test, the ambiguity of largest float
    // variance is left out (partial fixing), down to 4: the fewest whose fixed phases still
    // over-determine a baseline's 3 coordinates.
    std::vector<Eigen::Index> subset(static_cast<std::size_t>(na));
    for (Eigen::Index i = 0; i < na; ++i) subset[static_cast<std::size_t>(i)] = i;
    while (true) {
      const auto ns = static_cast<Eigen::Index>(subset.size());
      Eigen::VectorXd a_s(ns);
      Eigen::MatrixXd q_s(ns, ns), p_ba(nb, ns);  // P_bN T^T of the subset
      for (Eigen::Index i = 0; i < ns; ++i) {
        a_s(i) = a_float(subset[static_cast<std::size_t>(i)]);
        p_ba.col(i) = pt.col(subset[static_cast<std::size_t>(i)]).head(nb);
        for (Eigen::Index j = 0; j < ns; ++j) q_s(i, j) = q_aa(subset[static_cast<std::size_t>(i)], subset[static_cast<std::size_t>(j)]);
      }
      const IntegerCandidates c = lambda_search(a_s, q_s, 2);
      const double ratio = c.squared_norms[0] > 0.0 ? c.squared_norms[1] / c.squared_norms[0]
                                                    : std::numeric_limits<double>::infinity();
      if (subset.size() == t_rows.size()) out.ratio = ratio;
      // Accepted when the ratio passes and every antenna with phases at this epoch keeps fixed
      // ambiguities of 4 satellite pairs: 4 lines of sight whose fixed phases over-determine
      // its 3 coordinates (ambiguities of one pair on several signals fix one direction only).
      std::vector<std::set<std::pair<SatelliteId, SatelliteId>>> pairs(static_cast<std::size_t>(antennas_));
      std::vector<int> present_antenna(static_cast<std::size_t>(antennas_), 0);
      for (const Eigen::Index i : subset)
        pairs[static_cast<std::size_t>(t_antenna[static_cast<std::size_t>(i)])].insert(t_pair[static_cast<std::size_t>(i)]);
      for (const int a : t_antenna) present_antenna[static_cast<std::size_t>(a)] = 1;
      bool every_baseline = true;
      for (int a = 1; a < antennas_; ++a)
        if (present_antenna[static_cast<std::size_t>(a)] && pairs[static_cast<std::size_t>(a)].size() < 4) every_baseline = false;
      if (!every_baseline) break;
      if (ratio >= options_.ratio_threshold) {
        const Eigen::LDLT<Eigen::MatrixXd> ql(q_s);
        const Eigen::VectorXd b_fixed = x_.head(nb) - p_ba * ql.solve(a_s - c.candidates[0]);
        std::vector<Eigen::Vector3d> baselines(static_cast<std::size_t>(antennas_ - 1));
        std::vector<bool> with_phases(static_cast<std::size_t>(antennas_ - 1));
        for (int a = 1; a < antennas_; ++a) {
          baselines[static_cast<std::size_t>(a - 1)] = b_fixed.segment<3>(3 * (a - 1));
          with_phases[static_cast<std::size_t>(a - 1)] = present_antenna[static_cast<std::size_t>(a)] != 0;
        }
        Eigen::MatrixXd p_fixed = p_.topLeftCorner(nb, nb) - p_ba * ql.solve(p_ba.transpose());
        p_fixed = (0.5 * (p_fixed + p_fixed.transpose())).eval();
        // The candidate must also put the antennas where the hull has them (rigid_body_check.hpp).
        if (!options_.rigid_body || test_rigid_body(*options_.rigid_body, baselines, p_fixed, with_phases).passed) {
          out.fixed = true;
          out.baseline_fixed = std::move(with_phases);
          out.fixed_ratio = ratio;
          out.ambiguities_fixed = static_cast<int>(ns);
          out.fixed_covariance_m2 = std::move(p_fixed);
          out.fixed_ecef_m = std::move(baselines);
          if (options_.ambiguity_mode == AmbiguityMode::fix_and_hold) {
            Eigen::MatrixXd pt_s(n, ns);
            for (Eigen::Index i = 0; i < ns; ++i) pt_s.col(i) = pt.col(subset[static_cast<std::size_t>(i)]);
            hold(pt_s, q_s, c.candidates[0] - a_s);
          }
          break;
        }
        ++out.rigid_body_rejections;
      }
      if (subset.size() <= 4) break;
      Eigen::Index worst = 0;
      for (Eigen::Index i = 1; i < ns; ++i)
        if (q_s(i, i) > q_s(worst, worst)) worst = i;
      subset.erase(subset.begin() + static_cast<std::ptrdiff_t>(worst));
    }
  }
  previous_ = t;
  return out;
}

}  // namespace attcal::gnss
