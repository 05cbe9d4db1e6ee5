// SPDX-License-Identifier: MIT
#include "attcal/gnss/spp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>

#include "attcal/core/chi_square.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/atmosphere.hpp"
#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/emission.hpp"
#include "attcal/gnss/signals.hpp"

namespace attcal::gnss {
namespace {

constexpr double kC = constants::kSpeedOfLight;
// Below this distance from the Earth's centre the position is not yet known well enough for
// elevations and atmospheric delays (the iteration starts at the centre), m.
constexpr double kPositionedRadius = 6.0e6;
constexpr double kConvergedStep = 1e-4;  // m

// One satellite ready for the adjustment: what does not depend on the receiver's position.
struct Candidate {
  std::size_t record = 0;  // index in SppSolution::satellites
  int system = 0;          // system_index()
  double pseudorange_m = 0.0;
  Eigen::Vector3d position_m;  // at emission, ECEF at emission
  double clock_m = 0.0;        // c (dt_s - T_s)
  double variance_eph_m2 = 0.0;
  double iono_scale = 1.0;     // (f_L1 / f)^2
  double omega_e = 0.0;
};

// The geometry and corrections of one candidate at a receiver position.
struct Row {
  bool used = false;
  bool below_mask = false;
  Eigen::Vector3d unit;  // receiver to satellite, ECEF
  double computed_m = 0.0;  // without the receiver clock
  double variance_m2 = 0.0;
  double elevation = 0.0, azimuth = 0.0, iono = 0.0, tropo = 0.0;
};

struct Estimate {
  bool ok = false;
  std::string status;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  std::array<double, kSystemCount> clock_m{};
  std::array<int, kSystemCount> column{};  // -1: system not in the solution
  Eigen::MatrixXd n_inverse;
  std::vector<Row> rows;
  std::vector<double> residual_m;
  int n = 0, p = 0, iterations = 0;
  double wssr = 0.0;
};

class Adjustment {
 public:
  Adjustment(const SppOptions& o, const std::optional<KlobucharCoefficients>& klobuchar, const Time& tag)
      : o_(o), klobuchar_(klobuchar), tag_(tag) {}

  Estimate run(const std::vector<Candidate>& cands, const Eigen::Vector3d& start, std::ptrdiff_t excluded) const {
    Estimate e;
    e.x = start;
    e.clock_m.fill(0.0);
    for (e.iterations = 1; e.iterations <= o_.max_iterations; ++e.iterations) {
      if (!linearise(cands, excluded, e)) return e;
      const Eigen::VectorXd dx = step(cands, e);
      if (!e.ok) return e;
      e.x += dx.head<3>();
      for (int s = 0; s < kSystemCount; ++s) {
        if (e.column[static_cast<std::size_t>(s)] >= 0) e.clock_m[static_cast<std::size_t>(s)] += dx(e.column[static_cast<std::size_t>(s)]);
      }
      if (dx.head<3>().norm() < kConvergedStep) break;
    }
    if (e.iterations > o_.max_iterations) {
      e.ok = false;
      e.status = "did not converge in " + std::to_string(o_.max_iterations) + " iterations";
      return e;
    }
    // Residuals, Omega and N^-1 at the solution.
    if (!linearise(cands, excluded, e)) return e;
    step(cands, e);
    return e;
  }

 private:
  bool linearise(const std::vector<Candidate>& cands, std::ptrdiff_t excluded, Estimate& e) const {
    const bool positioned = e.x.norm() > kPositionedRadius;
    geodesy::Geodetic g;
    Eigen::Matrix3d enu;
    if (positioned) {
      g = geodesy::geodetic_from_ecef(e.x);
      enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
    }
    e.rows.assign(cands.size(), Row{});
    e.column.fill(-1);
    e.n = 0;
    std::array<bool, kSystemCount> present{};
    for (std::size_t i = 0; i < cands.size(); ++i) {
      if (static_cast<std::ptrdiff_t>(i) == excluded) continue;
      const Candidate& c = cands[i];
      Row& r = e.rows[i];
      const double tau = (c.position_m - e.x).norm() / kC;
      const Eigen::Vector3d xs = rotate_for_flight(c.position_m, c.omega_e, tau);
      const Eigen::Vector3d los = xs - e.x;
      const double range = los.norm();
      r.unit = los / range;
      double sin_el = 1.0;
      if (positioned) {
        const Eigen::Vector3d l = enu * r.unit;
        r.elevation = std::asin(std::clamp(l.z(), -1.0, 1.0));
        r.azimuth = std::atan2(l.x(), l.y());
        if (r.elevation < o_.elevation_mask_rad) {
          r.below_mask = true;
          continue;
        }
        sin_el = std::sin(r.elevation);
        if (o_.ionosphere && klobuchar_) {
          r.iono = c.iono_scale * klobuchar_delay_m(*klobuchar_, g.lat_rad, g.lon_rad, r.azimuth, r.elevation, tag_);
        }
        if (o_.troposphere) r.tropo = saastamoinen_delay_m(g.lat_rad, g.height_m, r.elevation);
      } else {
        r.elevation = kPi / 2;
      }
      const double a2 = o_.code_sigma_m * o_.code_sigma_m;
      const double trop_sigma = o_.tropo_zenith_sigma_m / sin_el;
      r.variance_m2 = a2 + a2 / (sin_el * sin_el) + c.variance_eph_m2 +
                      std::pow(o_.iono_residual_fraction * r.iono, 2) + (positioned && o_.troposphere ? trop_sigma * trop_sigma : 0.0);
      r.computed_m = range - c.clock_m + r.iono + r.tropo;
      r.used = true;
      present[static_cast<std::size_t>(c.system)] = true;
      ++e.n;
    }
    e.p = 3;
    for (int s = 0; s < kSystemCount; ++s) {
      if (present[static_cast<std::size_t>(s)]) e.column[static_cast<std::size_t>(s)] = e.p++;
    }
    if (e.n <= e.p) {
      e.ok = false;
      e.status = "too few satellites: " + std::to_string(e.n) + " for " + std::to_string(e.p) + " unknowns";
      return false;
    }
    return true;
  }

  // Forms and solves the normal equations; sets residuals, Omega, N^-1.
  Eigen::VectorXd step(const std::vector<Candidate>& cands, Estimate& e) const {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(e.n, e.p);
    Eigen::VectorXd v(e.n), w(e.n);
    e.residual_m.assign(cands.size(), 0.0);
    int k = 0;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const Row& r = e.rows[i];
      if (!r.used) continue;
      const int col = e.column[static_cast<std::size_t>(cands[i].system)];
      a.block<1, 3>(k, 0) = -r.unit.transpose();
      a(k, col) = 1.0;
      v(k) = cands[i].pseudorange_m - (r.computed_m + e.clock_m[static_cast<std::size_t>(cands[i].system)]);
      w(k) = 1.0 / r.variance_m2;
      e.residual_m[i] = v(k);
      ++k;
    }
    const Eigen::MatrixXd n = a.transpose() * w.asDiagonal() * a;
    const Eigen::LLT<Eigen::MatrixXd> llt(n);
    if (llt.info() != Eigen::Success) {
      e.ok = false;
      e.status = "singular geometry";
      return Eigen::VectorXd::Zero(e.p);
    }
    e.ok = true;
    e.wssr = v.dot(w.asDiagonal() * v);
    e.n_inverse = llt.solve(Eigen::MatrixXd::Identity(e.p, e.p));
    return llt.solve(a.transpose() * (w.asDiagonal() * v));
  }

  const SppOptions& o_;
  const std::optional<KlobucharCoefficients>& klobuchar_;
  Time tag_;
};

Dops dops_of(const Estimate& e, const std::vector<Candidate>& cands, int reference_column) {
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(e.x);
  const Eigen::Matrix3d enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(e.n, e.p);
  int k = 0;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (!e.rows[i].used) continue;
    h.block<1, 3>(k, 0) = -(enu * e.rows[i].unit).transpose();
    h(k, e.column[static_cast<std::size_t>(cands[i].system)]) = 1.0;
    ++k;
  }
  const Eigen::MatrixXd q = (h.transpose() * h).inverse();
  Dops d;
  d.hdop = std::sqrt(q(0, 0) + q(1, 1));
  d.vdop = std::sqrt(q(2, 2));
  d.pdop = std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
  d.tdop = std::sqrt(q(reference_column, reference_column));
  d.gdop = std::sqrt(d.pdop * d.pdop + d.tdop * d.tdop);
  return d;
}

}  // namespace

std::string_view to_string(SppUse u) {
  switch (u) {
    case SppUse::used: return "used";
    case SppUse::excluded_by_raim: return "excluded by RAIM";
    case SppUse::below_elevation_mask: return "below the elevation mask";
    case SppUse::system_not_used: return "system not used";
    case SppUse::no_pseudorange: return "no pseudorange";
    case SppUse::no_ephemeris: return "no ephemeris";
    case SppUse::no_group_delay: return "no group delay";
    case SppUse::no_frequency: return "no carrier frequency";
  }
  return "?";
}

std::string SppOptions::validate() const {
  if (!(elevation_mask_rad >= 0.0 && elevation_mask_rad < kPi / 2)) return "the elevation mask must be in [0, 90) degrees";
  if (!(code_sigma_m > 0.0)) return "the code sigma must be positive";
  if (!(glonass_ephemeris_sigma_m >= 0.0)) return "the GLONASS ephemeris sigma must not be negative";
  if (!(iono_residual_fraction >= 0.0)) return "the ionosphere residual fraction must not be negative";
  if (!(tropo_zenith_sigma_m >= 0.0)) return "the troposphere sigma must not be negative";
  if (!(false_alarm_probability > 0.0 && false_alarm_probability < 1.0)) return "the false-alarm probability must be in (0, 1)";
  if (max_iterations < 1) return "at least one iteration";
  if (!(max_gdop > 0.0)) return "the GDOP limit must be positive";
  return {};
}

SinglePointPositioning::SinglePointPositioning(const EphemerisStore& store, SppOptions options)
    : store_(store), options_(options) {
  const std::string problem = options_.validate();
  if (!problem.empty()) throw InputError("single-point positioning options: " + problem);
}

SppSolution SinglePointPositioning::solve(const ObsHeader& header, const ObsEpoch& epoch,
                                          const std::optional<Eigen::Vector3d>& start) const {
  SppSolution sol;
  sol.tag = epoch.time;
  sol.time = epoch.time;
  if (!epoch.has_observations() || !epoch.has_time) {
    sol.status = "not an observation epoch";
    return sol;
  }
  // The satellites of the epoch, and what does not depend on the receiver's position.
  std::vector<Candidate> cands;
  sol.satellites.reserve(epoch.satellites.size());
  for (const SatelliteObservations& so : epoch.satellites) {
    SppSatellite rec;
    rec.sat = so.sat;
    const System sys = so.sat.system;
    const std::size_t record = sol.satellites.size();
    auto reject = [&](SppUse why) {
      rec.use = why;
      sol.satellites.push_back(rec);
    };
    if (!options_.systems[static_cast<std::size_t>(system_index(sys))]) {
      reject(SppUse::system_not_used);
      continue;
    }
    double pr = 0.0;
    for (std::string_view code : spp_codes(sys)) {
      const ObsValue* v = epoch.value(so, header.code_index(sys, code));
      if (v != nullptr && v->present() && v->value > 0.0) {
        rec.code = code;
        pr = v->value;
        break;
      }
    }
    if (rec.code.empty()) {
      reject(SppUse::no_pseudorange);
      continue;
    }
    // RINEX 3.00 and 3.01 wrote BeiDou B1I as band 1 ("C1I"); it is band 2 from 3.02 on.
    const char band = sys == System::beidou && rec.code == "C1I" ? '2' : rec.code[1];
    const Ephemeris eph = store_.select(so.sat, band, epoch.time, &rec.no_ephemeris);
    if (!eph) {
      reject(SppUse::no_ephemeris);
      continue;
    }
    const std::optional<double> tgd = EphemerisStore::group_delay_s(eph, band);
    if (!tgd) {
      reject(SppUse::no_group_delay);
      continue;
    }
    std::optional<int> k;
    if (eph.glonass != nullptr) k = eph.glonass->frequency_number;
    const std::optional<double> f = carrier_frequency_hz(sys, band, k);
    if (!f) {
      reject(SppUse::no_frequency);
      continue;
    }
    const Emission em = emission_from_pseudorange(eph, epoch.time, pr);
    Candidate c;
    c.record = record;
    c.system = system_index(sys);
    c.pseudorange_m = pr;
    c.position_m = em.state.position_m;
    c.clock_m = kC * (em.state.clock_s - *tgd);
    const double sigma_eph = eph.kepler != nullptr ? eph.kepler->accuracy_m : options_.glonass_ephemeris_sigma_m;
    c.variance_eph_m2 = sigma_eph * sigma_eph;
    c.iono_scale = std::pow(constants::kFreqL1 / *f, 2);
    c.omega_e = earth_rotation_rate(sys);
    cands.push_back(c);
    sol.satellites.push_back(rec);
  }

  const Adjustment adjustment(options_, store_.nav().gps_klobuchar, epoch.time);
  const Eigen::Vector3d x0 = start.value_or(Eigen::Vector3d::Zero());
  Estimate best = adjustment.run(cands, x0, -1);
  std::ptrdiff_t excluded = -1;
  auto threshold = [&](const Estimate& e) { return chi_square_quantile(1.0 - options_.false_alarm_probability, e.n - e.p); };
  if (best.ok && best.wssr > threshold(best)) {
    const Estimate all = best;
    bool repaired = false;
    if (options_.raim && all.n - all.p >= 2) {
      for (std::size_t i = 0; i < cands.size(); ++i) {
        if (!all.rows[i].used) continue;
        const Estimate e = adjustment.run(cands, all.x, static_cast<std::ptrdiff_t>(i));
        if (e.ok && e.wssr <= threshold(e) && (!repaired || e.wssr < best.wssr)) {
          best = e;
          excluded = static_cast<std::ptrdiff_t>(i);
          repaired = true;
        }
      }
    }
    if (!repaired) {
      best = all;
      best.ok = false;
      best.status = "failed the chi-square test";
    }
  }

  // The record of every satellite.
  for (std::size_t i = 0; i < cands.size(); ++i) {
    SppSatellite& s = sol.satellites[cands[i].record];
    const Row& r = i < best.rows.size() ? best.rows[i] : Row{};
    s.elevation_rad = r.elevation;
    s.azimuth_rad = r.azimuth;
    s.iono_m = r.iono;
    s.tropo_m = r.tropo;
    s.sigma_m = std::sqrt(r.variance_m2);
    s.residual_m = i < best.residual_m.size() ? best.residual_m[i] : 0.0;
    if (static_cast<std::ptrdiff_t>(i) == excluded) {
      s.use = SppUse::excluded_by_raim;
      sol.raim_excluded = s.sat;
    } else if (r.below_mask) {
      s.use = SppUse::below_elevation_mask;
    }
  }
  sol.iterations = best.iterations;
  sol.satellites_used = best.n;
  sol.unknowns = best.p;
  if (!best.ok) {
    sol.status = best.status;
    return sol;
  }
  sol.valid = true;
  sol.status = "ok";
  sol.position_ecef_m = best.x;
  sol.covariance_ecef_m2 = best.n_inverse.topLeftCorner<3, 3>();
  sol.wssr = best.wssr;
  sol.chi2_threshold = threshold(best);
  int reference_column = -1;
  for (System s : {System::gps, System::galileo, System::beidou, System::qzss, System::glonass, System::navic, System::sbas}) {
    const int col = best.column[static_cast<std::size_t>(system_index(s))];
    if (col < 0) continue;
    sol.receiver_clock_s[static_cast<std::size_t>(system_index(s))] = best.clock_m[static_cast<std::size_t>(system_index(s))] / kC;
    if (reference_column < 0) {
      reference_column = col;
      sol.reference_system = s;
    }
  }
  sol.time = epoch.time.plus_seconds(-*sol.receiver_clock_s[static_cast<std::size_t>(system_index(*sol.reference_system))]);
  sol.dops = dops_of(best, cands, reference_column);
  if (!(sol.dops.gdop <= options_.max_gdop)) {
    sol.valid = false;
    char buf[96];
    std::snprintf(buf, sizeof buf, "weak geometry: GDOP %.1f above %.1f", sol.dops.gdop, options_.max_gdop);
    sol.status = buf;
  }
  return sol;
}

}  // namespace attcal::gnss
