// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Noise-free observations of one epoch at a given attitude, with the covariances the trial
/// would give them: l_k = R(h, p, r)^T b_k (LL, metres) from the surveyed BF coordinates b_k
/// (relative to antenna 1), and the covariance of plan_model.hpp.
///
/// The epoch is built the way `attcal run` builds one (trial::epoch_observations): each antenna
/// becomes an ECEF position record, with its (e, n, u) covariance rotated into ECEF, at a
/// nominal site (latitude 0, longitude 0, on the ellipsoid), and the trial's code forms the LL
/// frame at antenna 1, the baselines and their covariance. The covariance in LL does not depend
/// on the site; the round trip through ECEF costs about a nanometre of rounding in l.

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/observations.hpp"
#include "attcal/plan/plan_model.hpp"

namespace attcal::plan {

/// Observations at the attitude `angles` (paper convention, radians; conventions.hpp).
attitude::EpochObservations plan_observations(const PlanModel& model,
                                              const attitude::PaperAngles& angles);

}  // namespace attcal::plan
