// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// `attcal plan` as one library call: the survey's model, the precision table across headings
/// and attitudes, and the smallest bias the trial resolves (renderings: plan_rendering.hpp).

#include "attcal/io/survey.hpp"
#include "attcal/plan/bias_resolution.hpp"
#include "attcal/plan/plan_model.hpp"
#include "attcal/plan/precision_table.hpp"
#include "attcal/plan/predicted_precision.hpp"

namespace attcal::plan {

struct TrialPlan {
  PlanModel model;
  io::PlanSection section;
  PrecisionTable table;
  /// From the RMS over headings of the level sd (a trial spending equal time on each heading).
  BiasResolution bias;
};

/// The plan of a survey. Throws InputError "file:line: ..." without [plan] or when the geometry
/// gives no attitude.
TrialPlan plan_trial(const io::Survey& survey);

}  // namespace attcal::plan
