// SPDX-License-Identifier: MIT
#include "attcal/attitude/closed_form.hpp"

#include "fixed_epoch.hpp"
#include "wahba.hpp"

namespace attcal::attitude {

ClosedFormSolution solve_closed_form(const EpochObservations& obs) {
  ClosedFormSolution solution;
  solution.rejection = internal::check_shape(obs, /*with_covariance=*/true);
  if (solution.rejection != Rejection::none) return solution;
  internal::dispatch_on_baselines(obs.baselines(), [&](auto baselines) {
    constexpr int K = decltype(baselines)::value;
    internal::FixedEpoch<K> epoch;
    solution.rejection = internal::load_epoch(obs, &epoch);
    if (solution.rejection != Rejection::none) return;
    solution.r_ll_to_bf = internal::wahba_rotation(epoch);
    solution.angles = paper_angles_from_rotation(solution.r_ll_to_bf);
  });
  return solution;
}

}  // namespace attcal::attitude
