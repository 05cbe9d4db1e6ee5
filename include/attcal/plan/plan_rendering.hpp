// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Renderings of a plan: text for people, JSON for scripts. Angles in arc seconds, headings in
/// degrees (marine convention); nothing is recomputed here.

#include <string>

#include "attcal/plan/plan_model.hpp"
#include "attcal/plan/predicted_precision.hpp"
#include "attcal/plan/trial_plan.hpp"

namespace attcal::plan {

/// A readable report: the model, the table across headings, its summary, and the resolvable
/// bias with the model behind it.
std::string plan_text(const TrialPlan& plan);

/// The plan as JSON: {"model": .., "headings": [..], "summary": .., "bias": ..}.
std::string plan_json(const TrialPlan& plan);

/// One attitude's prediction in words.
std::string precision_text(const PlanModel& model, const PredictedPrecision& p);

/// Exactly {"sd_heading_arcsec": .., "sd_pitch_arcsec": .., "sd_roll_arcsec": ..} (3 decimals).
std::string precision_json(const PredictedPrecision& p);

}  // namespace attcal::plan
