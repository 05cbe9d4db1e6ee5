// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What `attcal plan` needs of a survey: the antennas' surveyed body-frame coordinates and the
/// stochastic model of the observations the trial will have (method.md eq. 15-18 and item 6).
///
///   LL observations l_i (east, north, up at antenna 1, metres): each antenna's GNSS position
///   has covariance C_a = diag(e^2, n^2, u^2) (survey [plan] gnss_sigma_enu_m), independent
///   between antennas. The baselines l_i = x_i - x_1 then have
///     correlated  (default):  C(l_i, l_j) = C_1 + [i = j] C_i,
///     independent (paper):    C(l_i, l_j) = [i = j] (C_1 + C_i),
///   as [gnss] covariance says, exactly as `attcal run` forms them (trial/epoch_observations.hpp).
///   BF observations b_i (x starboard, y forward, z up, metres): sigma_m^2 I ([antennas] sigma_m),
///   independent between antennas.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/io/survey.hpp"

namespace attcal::plan {

struct PlanModel {
  std::vector<std::string> names;     ///< antenna names, antenna 1 first
  std::vector<Eigen::Vector3d> bf_m;  ///< surveyed coordinates, BF frame, metres, antenna 1 first
  double survey_sigma_m = 0.005;      ///< sd of each BF coordinate, metres
  Eigen::Vector3d gnss_sigma_enu_m =
      Eigen::Vector3d::Constant(0.005);  ///< sd per antenna, LL (e, n, u), metres
  io::BaselineCovariance covariance = io::BaselineCovariance::correlated;
  attitude::GaussHelmertOptions adjustment;  ///< only max_iterations matters for a prediction
  std::string file;                          ///< the survey file, for messages
  std::size_t antennas_line = 0;             ///< line of antenna 1's table in it, for messages
};

/// The model of a survey file. Throws InputError "file:line: ..." when the survey has no [plan]
/// section (the line is the file's last, where [plan] would go).
PlanModel plan_model(const io::Survey& survey);

/// The survey's [plan] section; throws InputError as plan_model does when it is missing.
const io::PlanSection& plan_section(const io::Survey& survey);

}  // namespace attcal::plan
