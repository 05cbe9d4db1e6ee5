// SPDX-License-Identifier: MIT
#include "attcal/plan/precision_table.hpp"

#include <fmt/format.h>

#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"

namespace attcal::plan {
namespace {

Eigen::Vector3d sd_or_throw(const PlanModel& model, const attitude::MarineAttitude& a) {
  const PredictedPrecision p = predict_precision(model, a);
  if (!p.ok) {
    throw InputError(model.file, model.antennas_line,
                     "the antennas' geometry gives no attitude at heading " +
                         fmt::format("{:g}", rad_to_deg(a.heading_rad)) + " deg: " + p.status);
  }
  return p.sd_rad();
}

SdSummary summarise(const std::vector<PrecisionRow>& rows, Eigen::Vector3d PrecisionRow::*column) {
  SdSummary s;
  s.min_rad = s.max_rad = rows.front().*column;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (const PrecisionRow& r : rows) {
    const Eigen::Vector3d& v = r.*column;
    s.min_rad = s.min_rad.cwiseMin(v);
    s.max_rad = s.max_rad.cwiseMax(v);
    sum += v;
    sum2 += v.cwiseAbs2();
  }
  const auto n = static_cast<double>(rows.size());
  s.mean_rad = sum / n;
  s.rms_rad = (sum2 / n).cwiseSqrt();
  return s;
}

}  // namespace

PrecisionTable precision_table(const PlanModel& model, const io::PlanSection& section) {
  PrecisionTable t;
  t.pitch_amplitude_rad = deg_to_rad(section.pitch_amplitude_deg);
  t.roll_amplitude_rad = deg_to_rad(section.roll_amplitude_deg);
  const int steps = static_cast<int>(std::ceil(360.0 / section.heading_step_deg - 1e-9));
  for (int i = 0; i < steps; ++i) {
    PrecisionRow row;
    row.heading_rad = deg_to_rad(i * section.heading_step_deg);
    row.level_sd_rad = sd_or_throw(model, {row.heading_rad, 0.0, 0.0});
    row.tilted_sd_rad = row.level_sd_rad;
    bool first = true;
    for (const double p : {-t.pitch_amplitude_rad, 0.0, t.pitch_amplitude_rad}) {
      for (const double r : {-t.roll_amplitude_rad, 0.0, t.roll_amplitude_rad}) {
        if (p == 0.0 && r == 0.0) continue;
        const Eigen::Vector3d sd = sd_or_throw(model, {row.heading_rad, p, r});
        row.tilted_sd_rad = first ? sd : row.tilted_sd_rad.cwiseMax(sd);
        first = false;
      }
    }
    t.rows.push_back(row);
  }
  t.level = summarise(t.rows, &PrecisionRow::level_sd_rad);
  t.tilted = summarise(t.rows, &PrecisionRow::tilted_sd_rad);
  return t;
}

}  // namespace attcal::plan
