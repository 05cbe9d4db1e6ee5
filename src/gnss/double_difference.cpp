// SPDX-License-Identifier: MIT
#include "attcal/gnss/double_difference.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace attcal::gnss {
namespace {

struct GroupKey {
  SignalId signal;
  DdKind kind;
  friend auto operator<=>(const GroupKey&, const GroupKey&) = default;
};

double value_of(const UndifferencedObservation& o, DdKind kind) {
  return kind == DdKind::code ? o.code_m : o.wavelength_m * o.phase_cycles;
}

double variance_of(const UndifferencedObservation& o, DdKind kind, const DdWeighting& w) {
  return kind == DdKind::code ? undifferenced_variance_m2(w.code_a_m, w.code_b_m, o.elevation_rad)
                              : undifferenced_variance_m2(w.phase_a_m, w.phase_b_m, o.elevation_rad);
}

}  // namespace

std::string to_string(const SignalId& s) { return std::string{system_letter(s.system), s.band, s.attribute}; }

double undifferenced_variance_m2(double a_m, double b_m, double elevation_rad) {
  const double s = std::sin(elevation_rad);
  return a_m * a_m + b_m * b_m / (s * s);  // (3)
}

DoubleDifferences form_double_differences(const std::vector<AntennaObservations>& antennas,
                                          const DdWeighting& weighting) {
  DoubleDifferences out;
  const int n = static_cast<int>(antennas.size());
  if (n < 2) return out;
  // Per group, per antenna: satellite -> index of its observation.
  std::map<GroupKey, std::vector<std::map<SatelliteId, int>>> groups;
  for (int k = 0; k < n; ++k) {
    const auto& obs = antennas[static_cast<std::size_t>(k)].observations;
    for (int i = 0; i < static_cast<int>(obs.size()); ++i) {
      const auto& o = obs[static_cast<std::size_t>(i)];
      for (DdKind kind : {DdKind::code, DdKind::phase}) {
        if (std::isnan(value_of(o, kind))) continue;
        auto& per_antenna = groups[{o.signal, kind}];
        per_antenna.resize(static_cast<std::size_t>(n));
        per_antenna[static_cast<std::size_t>(k)][o.sat] = i;
      }
    }
  }
  // Each group's DDs are contiguous in `out.dd`, with one reference: (4) couples only those.
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  for (const auto& [key, per_antenna] : groups) {
    const auto& base = per_antenna[0];
    const auto& obs1 = antennas[0].observations;
    // Reference: shared by the most antennas, then highest at antenna 1.
    SatelliteId ref{};  // none when antenna 1 has no satellite in the group
    int best_shared = -1;
    double best_el = -10.0;
    for (const auto& [sat, i] : base) {
      int shared = 0;
      for (int a = 1; a < n; ++a) shared += per_antenna[static_cast<std::size_t>(a)].count(sat) ? 1 : 0;
      const double el = obs1[static_cast<std::size_t>(i)].elevation_rad;
      if (shared > best_shared || (shared == best_shared && el > best_el)) {
        best_shared = shared;
        best_el = el;
        ref = sat;
      }
    }
    const std::size_t first = out.dd.size();
    for (int a = 1; a < n; ++a) {
      const auto& rover = per_antenna[static_cast<std::size_t>(a)];
      const auto& obsa = antennas[static_cast<std::size_t>(a)].observations;
      // The common reference, or, for an antenna without it, its own: the highest at antenna 1
      // of the satellites both have.
      SatelliteId ref_sat = ref;
      if (!rover.count(ref)) {
        double el = -10.0;
        for (const auto& [sat, ia] : rover) {
          const auto b = base.find(sat);
          if (b != base.end() && obs1[static_cast<std::size_t>(b->second)].elevation_rad > el) {
            el = obs1[static_cast<std::size_t>(b->second)].elevation_rad;
            ref_sat = sat;
          }
        }
      }
      const auto ref_a = rover.find(ref_sat);
      for (const auto& [sat, ia] : rover) {
        if (!base.count(sat) || ref_a == rover.end()) {
          ++out.unpaired;
          continue;
        }
        if (sat == ref_sat) continue;
        DoubleDifference d;
        d.antenna = a;
        d.signal = key.signal;
        d.kind = key.kind;
        d.sat = sat;
        d.reference = ref_sat;
        d.index_a_s = ia;
        d.index_1_s = base.at(sat);
        d.index_a_r = ref_a->second;
        d.index_1_r = base.at(ref_sat);
        const auto& as = obsa[static_cast<std::size_t>(d.index_a_s)];
        const auto& bs = obs1[static_cast<std::size_t>(d.index_1_s)];
        const auto& ar = obsa[static_cast<std::size_t>(d.index_a_r)];
        const auto& br = obs1[static_cast<std::size_t>(d.index_1_r)];
        d.wavelength_m = as.wavelength_m;
        d.reference_wavelength_m = ar.wavelength_m;
        // (1), phase differenced in cycles first: the values are 1e8 cycles, their DD a few;
        // on FDMA carriers each between-receiver difference in its own wavelength.
        if (key.kind == DdKind::phase && as.wavelength_m == ar.wavelength_m) {
          d.observed_m = as.wavelength_m * ((as.phase_cycles - bs.phase_cycles) - (ar.phase_cycles - br.phase_cycles));
        } else if (key.kind == DdKind::phase) {
          d.observed_m = as.wavelength_m * (as.phase_cycles - bs.phase_cycles) - ar.wavelength_m * (ar.phase_cycles - br.phase_cycles);
        } else {
          d.observed_m = (as.code_m - bs.code_m) - (ar.code_m - br.code_m);
        }
        d.computed_m = ((as.range_m + as.delay_m) - (bs.range_m + bs.delay_m)) -
                       ((ar.range_m + ar.delay_m) - (br.range_m + br.delay_m));
        d.design = -(as.unit_ecef - ar.unit_ecef);  // (2)
        out.dd.push_back(d);
      }
    }
    // Antenna-1 observations no other antenna shares.
    for (const auto& [sat, i] : base) {
      bool shared = false;
      for (int a = 1; a < n && !shared; ++a) shared = per_antenna[static_cast<std::size_t>(a)].count(sat) > 0;
      if (!shared) ++out.unpaired;
    }
    ranges.emplace_back(first, out.dd.size());
  }
  // (4), group by group, with each DD's own reference r_a (the group's, or its antenna's):
  //   antenna a and b:  delta_ab (delta_st v_a^s + v_a^r)   (one reference per antenna)
  //   antenna 1:        delta_st v_1^s - delta_s,rb v_1^s - delta_ra,t v_1^ra + delta_ra,rb v_1^ra
  const auto m = static_cast<Eigen::Index>(out.dd.size());
  out.covariance_m2 = Eigen::MatrixXd::Zero(m, m);
  const auto& obs1 = antennas[0].observations;
  auto v1 = [&](int index, DdKind kind) { return variance_of(obs1[static_cast<std::size_t>(index)], kind, weighting); };
  for (const auto& [first, last] : ranges) {
    for (std::size_t i = first; i < last; ++i) {
      const DoubleDifference& di = out.dd[i];
      const auto& obsa = antennas[static_cast<std::size_t>(di.antenna)].observations;
      for (std::size_t j = first; j < last; ++j) {
        const DoubleDifference& dj = out.dd[j];
        double c = 0.0;
        if (di.sat == dj.sat) c += v1(di.index_1_s, di.kind);
        if (di.sat == dj.reference) c -= v1(di.index_1_s, di.kind);
        if (di.reference == dj.sat) c -= v1(di.index_1_r, di.kind);
        if (di.reference == dj.reference) c += v1(di.index_1_r, di.kind);
        if (di.antenna == dj.antenna) {
          c += variance_of(obsa[static_cast<std::size_t>(di.index_a_r)], di.kind, weighting);
          if (di.sat == dj.sat) c += variance_of(obsa[static_cast<std::size_t>(di.index_a_s)], di.kind, weighting);
        }
        out.covariance_m2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = c;
      }
    }
  }
  return out;
}

}  // namespace attcal::gnss
