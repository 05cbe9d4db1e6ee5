// SPDX-License-Identifier: MIT
#include "attcal/report/diagnostics_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "attcal/calibration/dms.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::report {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json arcsec(double rad) { return number(rad_to_arcsec(rad)); }
std::string dms(double rad) { return std::isfinite(rad) ? calibration::format_dms(rad) : std::string("-"); }
std::string ms(double s) { return std::isfinite(s) ? fmt::format("{:.2f} ms", s * 1e3) : std::string("-"); }

nlohmann::json uncertainty_json(const calibration::AngleUncertainty& u) {
  return {{"random", arcsec(u.random_rad)},
          {"systematic", arcsec(u.systematic_rad)},
          {"combined", arcsec(u.combined_rad)},
          {"ci95", nlohmann::json::array({arcsec(u.ci95_low_rad), arcsec(u.ci95_high_rad)})}};
}

nlohmann::json uncertainty_detail(const calibration::AngleUncertainty& u) {
  return {{"n", u.samples.n},
          {"n_eff", number(u.samples.n_eff)},
          {"tau_int_epochs", number(u.samples.tau_int)},
          {"truncation_lag_epochs", u.samples.truncation_lag},
          {"coverage_factor", number(u.coverage_factor)}};
}

const calibration::AngleUncertainty& row(const calibration::CorrectionUncertainty& u, int a) {
  return a == 0 ? u.heading : a == 1 ? u.pitch : u.roll;
}

constexpr const char* kAngle[3] = {"heading", "pitch", "roll"};

}  // namespace

void add_diagnostics_json(const calibration::SensorDiagnostics& d, nlohmann::json& summary) {
  const calibration::LatencyEstimate& l = d.latency;
  summary["latency_s"] = {{"estimate", number(l.ok ? l.estimate_s : NAN)}, {"sd", number(l.ok ? l.sd_s : NAN)}};

  const calibration::MisalignmentEstimate& m = d.misalignment;
  const double angles[3] = {m.angles.heading_rad, m.angles.pitch_rad, m.angles.roll_rad};
  nlohmann::json mis = nlohmann::json::object();
  for (int a = 0; a < 3; ++a) {
    mis[kAngle[a]] = {{"estimate", arcsec(m.ok ? angles[a] : NAN)}, {"sd", arcsec(m.ok ? m.sd_rad[a] : NAN)}};
  }
  summary["misalignment_arcsec"] = mis;

  nlohmann::json unc = nlohmann::json::object();
  for (int a = 0; a < 3; ++a) unc[kAngle[a]] = uncertainty_json(row(d.uncertainty, a));
  summary["correction_uncertainty_arcsec"] = unc;

  nlohmann::json curve = nlohmann::json::array();
  for (const calibration::CrossCorrelationPoint& p : l.curve) {
    curve.push_back({{"lag_s", p.lag_s}, {"correlation", number(p.correlation)}});
  }
  nlohmann::json explained = nlohmann::json::object();
  for (int a = 0; a < 3; ++a) {
    explained[kAngle[a]] = {{"std_before_arcsec", arcsec(m.std_before_rad[a])}, {"std_after_arcsec", arcsec(m.std_after_rad[a])}};
  }
  nlohmann::json detail_unc = nlohmann::json::object();
  for (int a = 0; a < 3; ++a) detail_unc[kAngle[a]] = uncertainty_detail(row(d.uncertainty, a));
  summary["diagnostics"] = {
      {"latency",
       {{"ok", l.ok},
        {"why", l.why},
        {"epochs", l.epochs},
        {"iterations", l.iterations},
        {"hac_bandwidth_epochs", l.bandwidth},
        {"sd_white_s", number(l.sd_white_s)},
        {"cross_correlation_peak_s", number(l.curve_peak_s)},
        {"cross_correlation", curve}}},
      {"misalignment",
       {{"ok", m.ok}, {"why", m.why}, {"epochs", m.epochs}, {"iterations", m.iterations},
        {"hac_bandwidth_epochs", m.bandwidth}, {"explained", explained}}},
      {"correction_uncertainty", {{"systematic_propagated", d.has_systematic}, {"angles", detail_unc}}},
  };
}

std::string diagnostics_markdown(const calibration::SensorDiagnostics& d, ComparedWith with) {
  const bool gnss = with == ComparedWith::gnss;
  const char* other = gnss ? "GNSS" : "reference";       // "sensor − GNSS"
  const char* others = gnss ? "the GNSS" : "the reference's";  // "the GNSS angular rates"
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const calibration::LatencyEstimate& l = d.latency;
  fmt::format_to(o, "## Latency\n\n");
  if (l.ok) {
    fmt::format_to(o,
                   "The sensor's stamps are late by **{}** ± {} (1σ) beyond the configured latency "
                   "(positive: the sensor reports what happened earlier), from {} epochs by least squares of "
                   "the {} angles' differences on {} angular rates, jointly with the biases, in {} "
                   "re-alignments. The standard error allows for autocorrelated residuals (Newey-West, "
                   "bandwidth {} epochs); as if they were white it would be {}.\n\n",
                   ms(l.estimate_s), ms(l.sd_s), l.epochs, gnss ? "three" : "compared", others, l.iterations, l.bandwidth, ms(l.sd_white_s));
  } else {
    fmt::format_to(o, "Not estimated: {}.\n\n", l.why);
  }
  const bool has_curve = std::any_of(l.curve.begin(), l.curve.end(),
                                     [](const calibration::CrossCorrelationPoint& p) { return std::isfinite(p.correlation); });
  if (has_curve) {
    fmt::format_to(o, "Cross-correlation of the sensor's pitch and roll with {} against the shift beyond the "
                      "configured latency: peak at {}.\n\n| shift | correlation |\n|---|---|\n",
                   gnss ? "the GNSS's" : "the reference's", ms(l.curve_peak_s));
    for (const calibration::CrossCorrelationPoint& p : l.curve) {
      fmt::format_to(o, "| {:+.3f} s | {} |\n", p.lag_s,
                     std::isfinite(p.correlation) ? fmt::format("{:.6f}", p.correlation) : std::string("-"));
    }
    fmt::format_to(o, "\n");
  }

  const calibration::MisalignmentEstimate& m = d.misalignment;
  fmt::format_to(o, "## Mounting misalignment\n\n");
  if (m.ok) {
    const double angles[3] = {m.angles.pitch_rad, m.angles.roll_rad, m.angles.heading_rad};
    const int idx[3] = {1, 2, 0};
    fmt::format_to(o,
                   "The rotation from {} body frame to the sensor's frame, estimated on SO(3) from {} "
                   "epochs (the sensor re-aligned at the estimated latency), as the angles the sensor reads at "
                   "level attitude (heading clockwise positive, pitch bow up, roll starboard down):\n\n"
                   "| | pitch | roll | heading |\n|---|---|---|---|\n",
                   others, m.epochs);
    fmt::format_to(o, "| mounting angle | {} | {} | {} |\n", dms(angles[0]), dms(angles[1]), dms(angles[2]));
    fmt::format_to(o, "| sd | {} | {} | {} |\n", dms(m.sd_rad[1]), dms(m.sd_rad[2]), dms(m.sd_rad[0]));
    fmt::format_to(o, "| std of sensor − {} | {} | {} | {} |\n", other, dms(m.std_before_rad[1]),
                   dms(m.std_before_rad[2]), dms(m.std_before_rad[0]));
    fmt::format_to(o, "| std after the rotation | {} | {} | {} |\n", dms(m.std_after_rad[1]), dms(m.std_after_rad[2]),
                   dms(m.std_after_rad[0]));
    auto share = [&](int a) {
      const double b = m.std_before_rad[a], f = m.std_after_rad[a];
      return (std::isfinite(b) && std::isfinite(f) && b > 0.0) ? fmt::format("{:.1f} %", 100.0 * (1.0 - f * f / (b * b)))
                                                               : std::string("-");
    };
    fmt::format_to(o, "| variance explained | {} | {} | {} |\n\n", share(idx[0]), share(idx[1]), share(idx[2]));
    fmt::format_to(o,
                   "The rotation absorbs any constant offset of the angles: at level attitude a sensor bias and a "
                   "mounting rotation read the same; they differ under motion, where a rotation couples the angles "
                   "(about the vertical it turns roll into pitch). A share of variance near zero or below says that "
                   "angle's offset is not explained as a mounting rotation (a bias of the sensor's own angle, as a "
                   "gyrocompass's heading error). Covariance: Newey-West sandwich, bandwidth {} epochs.\n\n",
                   m.bandwidth);
  } else {
    fmt::format_to(o, "Not estimated: {}.\n\n", m.why);
  }

  fmt::format_to(o, "## Correction uncertainty\n\n");
  fmt::format_to(o, "| | pitch | roll | heading |\n|---|---|---|---|\n");
  const calibration::AngleUncertainty* u[3] = {&d.uncertainty.pitch, &d.uncertainty.roll, &d.uncertainty.heading};
  fmt::format_to(o, "| correction | {} | {} | {} |\n", dms(u[0]->correction_rad), dms(u[1]->correction_rad),
                 dms(u[2]->correction_rad));
  fmt::format_to(o, "| epochs n / effective n_eff | {} / {:.0f} | {} / {:.0f} | {} / {:.0f} |\n", u[0]->samples.n,
                 u[0]->samples.n_eff, u[1]->samples.n, u[1]->samples.n_eff, u[2]->samples.n, u[2]->samples.n_eff);
  fmt::format_to(o, "| random (std / √n_eff) | {} | {} | {} |\n", dms(u[0]->random_rad), dms(u[1]->random_rad),
                 dms(u[2]->random_rad));
  fmt::format_to(o, "| systematic (BF survey) | {} | {} | {} |\n", dms(u[0]->systematic_rad), dms(u[1]->systematic_rad),
                 dms(u[2]->systematic_rad));
  fmt::format_to(o, "| combined | {} | {} | {} |\n", dms(u[0]->combined_rad), dms(u[1]->combined_rad),
                 dms(u[2]->combined_rad));
  fmt::format_to(o, "| 95 % interval | {} to {} | {} to {} | {} to {} |\n\n", dms(u[0]->ci95_low_rad),
                 dms(u[0]->ci95_high_rad), dms(u[1]->ci95_low_rad), dms(u[1]->ci95_high_rad), dms(u[2]->ci95_low_rad),
                 dms(u[2]->ci95_high_rad));
  fmt::format_to(o, "The random part shrinks with the effective number of independent epochs, not with n: the "
                    "differences are autocorrelated. ");
  if (gnss) {
    fmt::format_to(o,
                   "The systematic part is the survey's error of the antennas' BF coordinates, the same at every "
                   "epoch, propagated through the adjustment; it does not shrink with n.{}\n\n",
                   d.has_systematic ? "" : " (Not propagated for this run: the systematic part is unknown.)");
  } else {
    fmt::format_to(o, "A comparison with another sensor has no antenna survey to propagate: the systematic part is "
                      "the reference's own bias, which these data cannot tell from the sensor's.\n\n");
  }
  return fmt::to_string(out);
}

}  // namespace attcal::report
