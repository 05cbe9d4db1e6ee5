// SPDX-License-Identifier: MIT
#include "attcal/report/motion_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "attcal/core/angle.hpp"

namespace attcal::report {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json arcsec(double rad) { return number(rad_to_arcsec(rad)); }

nlohmann::json angle_json(const calibration::BinAngleStatistics& s) {
  return {{"n", s.n},
          {"mean_arcsec", arcsec(s.mean_rad)},
          {"std_arcsec", arcsec(s.std_rad)},
          {"se_arcsec", arcsec(s.se_rad)},
          {"se_white_arcsec", arcsec(s.se_white_rad)},
          {"n_eff", number(s.n_eff)}};
}

nlohmann::json bins_json(const calibration::BinnedVariable& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const calibration::ErrorBin& b : v.bins) {
    a.push_back({{"low", b.low},
                 {"high", b.high},
                 {"centre", b.centre},
                 {"epochs", b.epochs},
                 {"variable_mean", number(b.variable_mean)},
                 {"heading", angle_json(b.heading)},
                 {"pitch", angle_json(b.pitch)},
                 {"roll", angle_json(b.roll)}});
  }
  return a;
}

const calibration::BinnedVariable* variables(const calibration::ErrorBins& b, int i) {
  const calibration::BinnedVariable* v[5] = {&b.heading, &b.turn_rate, &b.speed, &b.roll, &b.pitch};
  return v[i];
}

std::string cell(const calibration::BinAngleStatistics& s) {
  if (s.n == 0) return "-";
  if (!std::isfinite(s.se_rad)) return fmt::format("{:+.1f}\" (n = {})", rad_to_arcsec(s.mean_rad), s.n);
  return fmt::format("{:+.1f}\" ± {:.1f}\" ({:.1f}\")", rad_to_arcsec(s.mean_rad), rad_to_arcsec(s.se_rad),
                     rad_to_arcsec(s.std_rad));
}

std::string metres(double m) { return std::isfinite(m) ? fmt::format("{:.3f} m", m) : std::string("-"); }
std::string share(double x) { return std::isfinite(x) ? fmt::format("{:.0f} %", 100.0 * x) : std::string("-"); }

nlohmann::json error_json(const calibration::SoundingError& e) {
  return {{"depth_m", number(e.depth_m)},
          {"across_m", number(e.across_m)},
          {"along_m", number(e.along_m)},
          {"tvu95_m", number(e.tvu95_m)},
          {"thu95_m", number(e.thu95_m)}};
}

nlohmann::json sigma_json(const calibration::AttitudeErrorSigma& s) {
  return {{"heading", arcsec(s.heading_rad)}, {"pitch", arcsec(s.pitch_rad)}, {"roll", arcsec(s.roll_rad)}};
}

}  // namespace

void add_error_bins_json(const calibration::ErrorBins& b, nlohmann::json& summary) {
  nlohmann::json j;
  j["speed_source"] = b.speed_source.empty() ? nlohmann::json(nullptr) : nlohmann::json(b.speed_source);
  for (int i = 0; i < 5; ++i) {
    const calibration::BinnedVariable& v = *variables(b, i);
    j["unit"][v.name] = v.unit;
    j["width"][v.name] = v.width;
    j["epochs_without_value"][v.name] = v.epochs_without_value;
    j[v.name] = bins_json(v);
  }
  summary["diagnostics"]["bins"] = j;
}

void add_soundings_json(const calibration::SoundingAssessment& s, nlohmann::json& summary) {
  nlohmann::json orders = nlohmann::json::array();
  for (const calibration::SoundingOrderCheck& o : s.orders) {
    orders.push_back({{"order", o.order},
                      {"tvu_limit_m", o.tvu_limit_m},
                      {"thu_limit_m", o.thu_limit_m},
                      {"installed", {{"tvu_share", number(o.installed_tvu_share)}, {"thu_share", number(o.installed_thu_share)}}},
                      {"corrected", {{"tvu_share", number(o.corrected_tvu_share)}, {"thu_share", number(o.corrected_thu_share)}}}});
  }
  summary["soundings"] = {{"depth_m", s.geometry.depth_m},
                          // The survey's degrees, to the nanodegree: free of the radian round trip.
                          {"beam_angle_deg", std::round(rad_to_deg(s.geometry.beam_angle_rad) * 1e9) / 1e9},
                          {"sigma_arcsec", {{"installed", sigma_json(s.installed_sigma)}, {"corrected", sigma_json(s.corrected_sigma)}}},
                          {"installed", error_json(s.installed)},
                          {"corrected", error_json(s.corrected)},
                          {"s44", orders},
                          {"standard", "IHO S-44 Edition 6.0.0 (2020), Table 1"}};
}

std::string error_bins_markdown(const calibration::ErrorBins& b) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## Error diagnostics\n\n");
  fmt::format_to(o,
                 "Sensor − GNSS binned against what the vessel was doing (GNSS heading, |turn rate|, speed over "
                 "ground, |roll|, |pitch| at the epoch). Each cell: mean ± standard error (std). The standard "
                 "error is std / √n_eff with n_eff from the bin's own autocorrelation; for |roll|, |pitch| and turn "
                 "rate a bin takes a few epochs of every wave and this is optimistic (docs/diagnostics.md). A "
                 "constant bias shows in every bin; an error that depends on the variable shows as a trend.\n\n");
  const char* titles[5] = {"GNSS heading", "|turn rate|", "speed over ground", "|roll|", "|pitch|"};
  for (int i = 0; i < 5; ++i) {
    const calibration::BinnedVariable& v = *variables(b, i);
    fmt::format_to(o, "### {} ({} bins of {:g} {})\n\n", titles[i], v.bins.size(), v.width, v.unit);
    if (i == 2) {
      fmt::format_to(o, "{}\n\n",
                     b.speed_source.empty() ? std::string("No speed: antenna 1's positions were not available.")
                                            : "Speed from " + b.speed_source + ".");
    }
    if (v.bins.empty()) {
      fmt::format_to(o, "No epoch with a value.\n\n");
      continue;
    }
    fmt::format_to(o, "| {} | epochs | mean {} | heading | pitch | roll |\n|---|---|---|---|---|---|\n", v.unit, v.unit);
    for (const calibration::ErrorBin& bin : v.bins) {
      fmt::format_to(o, "| {:g} to {:g} | {} | {:.2f} | {} | {} | {} |\n", bin.low, bin.high, bin.epochs, bin.variable_mean,
                     cell(bin.heading), cell(bin.pitch), cell(bin.roll));
    }
    if (v.epochs_without_value > 0) fmt::format_to(o, "\n{} compared epochs have no value.\n", v.epochs_without_value);
    fmt::format_to(o, "\n");
  }
  return fmt::to_string(out);
}

std::string soundings_markdown(const calibration::SoundingAssessment& s) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "## What it means for soundings\n\n");
  fmt::format_to(o,
                 "The sensor's errors propagated (small angles) to a sounding at {:g} m depth on a beam {:g}° from the "
                 "vertical: roll moves the depth by z·tan θ·δroll and the footprint across track by z·δroll; pitch "
                 "along track by z·δpitch; heading along track by z·tan θ·δheading. As installed each angle's error is "
                 "its RMSE; after the correction, √(std² + u²) with u the correction's uncertainty. Both include the "
                 "GNSS attitude's own noise. 95 %: 1.96 σ vertically, the exact 95 % radius of the two horizontal "
                 "components. Lever arms, heave and refraction are not included: this is the attitude sensor's share "
                 "only.\n\n",
                 s.geometry.depth_m, rad_to_deg(s.geometry.beam_angle_rad));
  fmt::format_to(o, "| | depth σ | across σ | along σ | TVU 95 % | THU 95 % |\n|---|---|---|---|---|---|\n");
  fmt::format_to(o, "| as installed | {} | {} | {} | {} | {} |\n", metres(s.installed.depth_m), metres(s.installed.across_m),
                 metres(s.installed.along_m), metres(s.installed.tvu95_m), metres(s.installed.thu95_m));
  fmt::format_to(o, "| after correction | {} | {} | {} | {} | {} |\n\n", metres(s.corrected.depth_m),
                 metres(s.corrected.across_m), metres(s.corrected.along_m), metres(s.corrected.tvu95_m),
                 metres(s.corrected.thu95_m));
  fmt::format_to(o,
                 "Against IHO S-44 Edition 6.0.0 (2020), Table 1, at {:g} m: the sensor's 95 % value as a share of "
                 "each order's limit (the rest of the budget is for everything else).\n\n"
                 "| order | TVU limit | THU limit | TVU share installed | corrected | THU share installed | corrected |\n"
                 "|---|---|---|---|---|---|---|\n",
                 s.geometry.depth_m);
  for (const calibration::SoundingOrderCheck& c : s.orders) {
    fmt::format_to(o, "| {} | {} | {} | {} | {} | {} | {} |\n", c.order, metres(c.tvu_limit_m), metres(c.thu_limit_m),
                   share(c.installed_tvu_share), share(c.corrected_tvu_share), share(c.installed_thu_share),
                   share(c.corrected_thu_share));
  }
  fmt::format_to(o, "\n");
  return fmt::to_string(out);
}

}  // namespace attcal::report
