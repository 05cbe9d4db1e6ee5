// SPDX-License-Identifier: MIT
#include "attcal/plan/predicted_precision.hpp"

#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/plan/plan_observations.hpp"

namespace attcal::plan {

Eigen::Vector3d PredictedPrecision::sd_arcsec() const { return sd_rad() * kArcsecPerRad; }

PredictedPrecision predict_precision(const PlanModel& model,
                                     const attitude::MarineAttitude& attitude) {
  PredictedPrecision p;
  p.attitude = attitude;
  const attitude::GaussHelmertSolution s = attitude::solve_gauss_helmert(
      plan_observations(model, attitude::to_paper(attitude)), model.adjustment);
  if (s.rejection != attitude::Rejection::none) {
    p.status = std::string(attitude::to_string(s.rejection));
    return p;
  }
  if (s.termination != attitude::Termination::converged) {
    p.status = std::string(attitude::to_string(s.termination));
    return p;
  }
  const Eigen::DiagonalMatrix<double, 3> turn_heading(-1.0, 1.0, 1.0);
  p.covariance_rad2 = turn_heading * s.covariance_rad2 * turn_heading;
  p.ok = true;
  p.status = "ok";
  return p;
}

}  // namespace attcal::plan
