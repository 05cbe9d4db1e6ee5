// SPDX-License-Identifier: MIT
#include "attcal/plan/plan_rendering.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "attcal/core/angle.hpp"

namespace attcal::plan {
namespace {

std::string covariance_words(io::BaselineCovariance c) {
  return c == io::BaselineCovariance::correlated
             ? "baselines correlated through antenna 1"
             : "baselines independent (the paper's block-diagonal model)";
}

std::string model_text(const PlanModel& m) {
  std::string s = fmt::format("{} antennas:", m.names.size());
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    const Eigen::Vector3d b = m.bf_m[i] - m.bf_m[0];
    s += fmt::format(" {}", m.names[i]);
    if (i > 0) s += fmt::format(" ({:.2f} m)", b.norm());
  }
  s += "\n";
  s += fmt::format("GNSS sd per antenna (east, north, up): {:.3g}, {:.3g}, {:.3g} mm; {}\n",
                   1e3 * m.gnss_sigma_enu_m.x(), 1e3 * m.gnss_sigma_enu_m.y(),
                   1e3 * m.gnss_sigma_enu_m.z(), covariance_words(m.covariance));
  s += fmt::format("BF survey sd: {:.3g} mm per coordinate\n", 1e3 * m.survey_sigma_m);
  return s;
}

std::string triple(const Eigen::Vector3d& rad) {
  const Eigen::Vector3d a = rad * kArcsecPerRad;
  return fmt::format("{:8.2f} {:8.2f} {:8.2f}", a.x(), a.y(), a.z());
}

nlohmann::ordered_json triple_json(const Eigen::Vector3d& rad) {
  const Eigen::Vector3d a = rad * kArcsecPerRad;
  return {{"heading", a.x()}, {"pitch", a.y()}, {"roll", a.z()}};
}

nlohmann::ordered_json summary_json(const SdSummary& s) {
  return {{"min", triple_json(s.min_rad)},
          {"max", triple_json(s.max_rad)},
          {"mean", triple_json(s.mean_rad)},
          {"rms", triple_json(s.rms_rad)}};
}

}  // namespace

std::string plan_text(const TrialPlan& plan) {
  const PrecisionTable& t = plan.table;
  const BiasResolution& b = plan.bias;
  std::string s = model_text(plan.model);
  s += "\nPredicted precision (1 sigma, arc seconds): a-priori covariance of the Gauss-Helmert "
       "adjustment\n";
  s +=
      fmt::format("{:>8}  {:^26}  {:^26}\n", "heading", "level",
                  fmt::format("worst of pitch +-{:g}, roll +-{:g} deg",
                              rad_to_deg(t.pitch_amplitude_rad), rad_to_deg(t.roll_amplitude_rad)));
  s += fmt::format("{:>8}  {:>8} {:>8} {:>8}  {:>8} {:>8} {:>8}\n", "deg", "heading", "pitch",
                   "roll", "heading", "pitch", "roll");
  for (const PrecisionRow& r : t.rows) {
    s += fmt::format("{:8.1f}  {}  {}\n", rad_to_deg(r.heading_rad), triple(r.level_sd_rad),
                     triple(r.tilted_sd_rad));
  }
  s += fmt::format("{:>8}  {}  {}\n", "min", triple(t.level.min_rad), triple(t.tilted.min_rad));
  s += fmt::format("{:>8}  {}  {}\n", "mean", triple(t.level.mean_rad), triple(t.tilted.mean_rad));
  s += fmt::format("{:>8}  {}  {}\n", "max", triple(t.level.max_rad), triple(t.tilted.max_rad));

  const Eigen::Vector3d bias = b.resolvable_rad * kArcsecPerRad;
  s += fmt::format(
      "\nSmallest sensor bias resolvable at {:g} % (two-sided), {:g} s at {:g} Hz: n = {:g} "
      "epochs, "
      "n_eff = {:.0f}\n",
      100.0 * plan.section.confidence, plan.section.duration_s, plan.section.rate_hz, b.epochs,
      b.effective_epochs);
  s += fmt::format("  heading {:.2f}\"   pitch {:.2f}\"   roll {:.2f}\"\n", bias.x(), bias.y(),
                   bias.z());
  s += fmt::format(
      "  model: bias = {:.3f} * sqrt(sd_gnss^2 + sd_sensor^2) / sqrt(n_eff), sd_gnss the RMS over "
      "headings (level),\n  sd_sensor (heading, pitch, roll, 1 sigma) = {:g}\", {:g}\", {:g}\"\n",
      b.z, plan.section.sensor_noise_heading_arcsec, plan.section.sensor_noise_pitch_arcsec,
      plan.section.sensor_noise_roll_arcsec);
  if (plan.section.correlation_time_s > 0.0) {
    s += fmt::format(
        "  errors correlated from epoch to epoch (Gauss-Markov, correlation time {:g} s)\n",
        plan.section.correlation_time_s);
  } else {
    s += "  white errors assumed: autocorrelated errors (multipath, sea-state-correlated sensor "
         "errors) leave\n"
         "  fewer independent epochs and need a longer trial ([plan] correlation_time_s)\n";
  }
  return s;
}

std::string plan_json(const TrialPlan& plan) {
  const PlanModel& m = plan.model;
  nlohmann::ordered_json j;
  j["model"] = {{"antennas", m.names},
                {"gnss_sigma_enu_m",
                 {m.gnss_sigma_enu_m.x(), m.gnss_sigma_enu_m.y(), m.gnss_sigma_enu_m.z()}},
                {"survey_sigma_m", m.survey_sigma_m},
                {"covariance", m.covariance == io::BaselineCovariance::correlated ? "correlated"
                                                                                  : "independent"}};
  j["pitch_amplitude_deg"] = rad_to_deg(plan.table.pitch_amplitude_rad);
  j["roll_amplitude_deg"] = rad_to_deg(plan.table.roll_amplitude_rad);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const PrecisionRow& r : plan.table.rows) {
    rows.push_back({{"heading_deg", rad_to_deg(r.heading_rad)},
                    {"level_sd_arcsec", triple_json(r.level_sd_rad)},
                    {"tilted_sd_arcsec", triple_json(r.tilted_sd_rad)}});
  }
  j["headings"] = rows;
  j["summary_arcsec"] = {{"level", summary_json(plan.table.level)},
                         {"tilted", summary_json(plan.table.tilted)}};
  const BiasResolution& b = plan.bias;
  j["bias"] = {{"duration_s", plan.section.duration_s},
               {"rate_hz", plan.section.rate_hz},
               {"correlation_time_s", plan.section.correlation_time_s},
               {"confidence", plan.section.confidence},
               {"epochs", b.epochs},
               {"effective_epochs", b.effective_epochs},
               {"z", b.z},
               {"gnss_sd_arcsec", triple_json(b.gnss_sd_rad)},
               {"sensor_sd_arcsec", triple_json(b.sensor_sd_rad)},
               {"standard_error_arcsec", triple_json(b.standard_error_rad)},
               {"resolvable_arcsec", triple_json(b.resolvable_rad)}};
  return j.dump(2) + "\n";
}

std::string precision_text(const PlanModel& model, const PredictedPrecision& p) {
  const Eigen::Vector3d sd = p.sd_arcsec();
  return model_text(model) +
         fmt::format(
             "\nAt heading {:g}, pitch {:g}, roll {:g} deg, predicted 1 sigma:\n"
             "  heading {:.2f}\"   pitch {:.2f}\"   roll {:.2f}\"\n",
             rad_to_deg(p.attitude.heading_rad), rad_to_deg(p.attitude.pitch_rad),
             rad_to_deg(p.attitude.roll_rad), sd.x(), sd.y(), sd.z());
}

std::string precision_json(const PredictedPrecision& p) {
  const Eigen::Vector3d sd = p.sd_arcsec();
  return fmt::format(
      "{{\"sd_heading_arcsec\": {:.3f}, \"sd_pitch_arcsec\": {:.3f}, \"sd_roll_arcsec\": "
      "{:.3f}}}\n",
      sd.x(), sd.y(), sd.z());
}

}  // namespace attcal::plan
