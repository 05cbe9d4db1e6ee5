// SPDX-License-Identifier: MIT
// The sections of report.html rendered from summary.json: Tables 2 and 3, the diagnostics of
// issue 6 and the accounting. Each table mirrors its report.md twin.
#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <string>

#include "attcal/core/angle.hpp"
#include "html_writer.hpp"

namespace attcal::report::html {
namespace {

using Out = std::back_insert_iterator<fmt::memory_buffer>;

void table_head(Out o, std::string_view first = "") {
  fmt::format_to(o, "<thead><tr><th>{}</th>", first);
  for (std::string_view a : kTableOrder) fmt::format_to(o, "<th class=\"num\">{}</th>", a);
  fmt::format_to(o, "</tr></thead>\n");
}

// One row: the label, then the value at /<root>/<angle>/<leaf> for each angle in table order.
void angle_row(Out o, const nlohmann::json& s, std::string_view label, std::string_view root, std::string_view leaf,
               Unit unit) {
  fmt::format_to(o, "<tr><th scope=\"row\">{}</th>", label);
  for (std::string_view a : kTableOrder) {
    fmt::format_to(o, "{}", value(s, leaf.empty() ? pointer({root, a}) : pointer({root, a, leaf}), unit, "td", "num"));
  }
  fmt::format_to(o, "</tr>\n");
}

const nlohmann::json& member(const nlohmann::json& j, std::string_view key) {
  static const nlohmann::json null;
  const auto it = j.find(key);
  return it == j.end() ? null : *it;
}

// A comparison with another sensor (trial/reference_outputs.hpp) rather than with GNSS.
bool against_reference(const nlohmann::json& s) { return member(s, "compared_with") == "reference"; }

}  // namespace

std::string tables_section(const nlohmann::json& s, const calibration::Comparison& c) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<section id=\"tables\"><h2>Tables 2 and 3</h2>\n");
  fmt::format_to(o,
                 "<div class=\"grid two\"><div><h3>Table 2 &mdash; precision of the GNSS attitude</h3>"
                 "<p class=\"note\">Statistics of the per-epoch standard deviation over every solved epoch.</p>"
                 "<table id=\"table2\" class=\"data\">\n");
  table_head(o);
  fmt::format_to(o, "<tbody>\n");
  for (std::string_view stat : {"mean", "std", "min", "max"}) angle_row(o, s, stat, "gnss_precision_arcsec", stat, Unit::dms);
  fmt::format_to(o, "</tbody></table></div>\n");

  fmt::format_to(o,
                 "<div><h3>Table 3 &mdash; attitude sensor minus GNSS</h3>"
                 "<p class=\"note\">Population statistics over the compared epochs (RMSE&sup2; = mean&sup2; + "
                 "std&sup2;).</p><table id=\"table3\" class=\"data\">\n");
  table_head(o);
  fmt::format_to(o, "<tbody>\n");
  angle_row(o, s, "epochs", "sensor_minus_gnss_arcsec", "n", Unit::count);
  for (std::string_view stat : {"mean", "std", "min", "max"}) {
    angle_row(o, s, stat, "sensor_minus_gnss_arcsec", stat, Unit::dms);
  }
  angle_row(o, s, "RMSE (accuracy)", "sensor_minus_gnss_arcsec", "rmse", Unit::dms);
  angle_row(o, s, "correction (add to the sensor)", "correction_arcsec", "", Unit::dms);
  const calibration::AngleComparison* rows[3] = {&c.pitch, &c.roll, &c.heading};
  fmt::format_to(o, "<tr><th scope=\"row\">nominal accuracy</th>");
  for (const calibration::AngleComparison* a : rows) fmt::format_to(o, "<td class=\"num\">{}</td>", dms(a->nominal_rad));
  fmt::format_to(o, "</tr>\n<tr class=\"verdict\"><th scope=\"row\">verdict (RMSE &le; nominal)</th>");
  for (std::string_view a : kTableOrder) {
    const bool compared = number(s, pointer({"sensor_minus_gnss_arcsec", a, "n"})) > 0;
    const bool pass = member(member(s, "nominal_pass"), a) == true;
    fmt::format_to(o, "{}",
                   compared ? value(s, pointer({"nominal_pass", a}), Unit::verdict, "td", pass ? "num pass" : "num fail")
                            : std::string("<td class=\"num\">not compared</td>"));
  }
  fmt::format_to(o,
                 "</tr>\n</tbody></table></div></div>\n<p class=\"note\">The RMSE is the sensor's accuracy as "
                 "installed; the standard deviation is what remains once the correction is applied.</p></section>\n");
  return fmt::to_string(out);
}

std::string latency_section(const nlohmann::json& s) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const nlohmann::json& d = member(member(s, "diagnostics"), "latency");
  const bool reference = against_reference(s);
  fmt::format_to(o, "<section id=\"latency\"><h2>Latency</h2>\n");
  if (member(d, "ok") == true) {
    fmt::format_to(o,
                   "<p>The sensor's stamps are late by <strong>{}</strong> &plusmn; {} (1&sigma;) beyond the "
                   "configured latency{} (positive: the sensor reports what happened earlier), from {} epochs by "
                   "least squares of the {} angles' differences on {} angular rates, jointly with the "
                   "biases, in {} re-alignments. The standard error allows for autocorrelated residuals "
                   "(Newey-West, bandwidth {} epochs); as if they were white it would be {}.</p>\n",
                   value(s, "/latency_s/estimate", Unit::ms, "span"), value(s, "/latency_s/sd", Unit::ms, "span"),
                   reference ? " and beyond the reference's stamps" : "",
                   value(s, "/diagnostics/latency/epochs", Unit::count, "span"), reference ? "compared" : "three",
                   reference ? "the reference's" : "the GNSS",
                   value(s, "/diagnostics/latency/iterations", Unit::count, "span"),
                   value(s, "/diagnostics/latency/hac_bandwidth_epochs", Unit::count, "span"),
                   value(s, "/diagnostics/latency/sd_white_s", Unit::ms, "span"));
  } else {
    fmt::format_to(o, "<p>Not estimated: {}.</p>\n", escape(member(d, "why").is_string() ? member(d, "why").get<std::string>() : ""));
  }
  // The curve needs pitch or roll in both (a gyrocompass has neither).
  bool curve = false;
  for (const nlohmann::json& p : member(d, "cross_correlation")) curve = curve || member(p, "correlation").is_number();
  if (curve) {
    const char* other = reference ? "reference" : "GNSS";
    fmt::format_to(o,
                   "<p>Cross-correlation of the sensor's pitch and roll with the {}'s against the shift beyond "
                   "the configured latency: peak at {}.</p>\n"
                   "<figure><figcaption>Correlation of sensor and {} pitch and roll against the shift applied to "
                   "the sensor's stamps; dashed: the latency estimate.</figcaption><div class=\"chart\" "
                   "id=\"chart-cross-correlation\"></div></figure>\n",
                   other, value(s, "/diagnostics/latency/cross_correlation_peak_s", Unit::ms, "span"), other);
  }
  fmt::format_to(o, "</section>\n");
  return fmt::to_string(out);
}

std::string misalignment_section(const nlohmann::json& s) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const nlohmann::json& d = member(member(s, "diagnostics"), "misalignment");
  fmt::format_to(o, "<section id=\"misalignment\"><h2>Mounting misalignment</h2>\n");
  if (member(d, "ok") != true) {
    fmt::format_to(o, "<p>Not estimated: {}.</p></section>\n",
                   escape(member(d, "why").is_string() ? member(d, "why").get<std::string>() : ""));
    return fmt::to_string(out);
  }
  const bool reference = against_reference(s);
  fmt::format_to(o,
                 "<p>The rotation from {} body frame to the sensor's frame, estimated on SO(3) from {} "
                 "epochs (the sensor re-aligned at the estimated latency), as the angles the sensor reads at "
                 "level attitude (heading clockwise positive, pitch bow up, roll starboard down).</p>\n"
                 "<table id=\"misalignment-table\" class=\"data\">\n",
                 reference ? "the reference's" : "the GNSS", value(s, "/diagnostics/misalignment/epochs", Unit::count, "span"));
  table_head(o);
  fmt::format_to(o, "<tbody>\n");
  angle_row(o, s, "mounting angle", "misalignment_arcsec", "estimate", Unit::dms);
  angle_row(o, s, "sd", "misalignment_arcsec", "sd", Unit::dms);
  fmt::format_to(o, "<tr><th scope=\"row\">std of sensor &minus; {}</th>", reference ? "reference" : "GNSS");
  for (std::string_view a : kTableOrder) {
    fmt::format_to(o, "{}",
                   value(s, pointer({"diagnostics", "misalignment", "explained", a, "std_before_arcsec"}), Unit::dms, "td", "num"));
  }
  fmt::format_to(o, "</tr>\n<tr><th scope=\"row\">std after the rotation</th>");
  for (std::string_view a : kTableOrder) {
    fmt::format_to(o, "{}",
                   value(s, pointer({"diagnostics", "misalignment", "explained", a, "std_after_arcsec"}), Unit::dms, "td", "num"));
  }
  fmt::format_to(o, "</tr>\n<tr><th scope=\"row\">variance explained</th>");
  for (std::string_view a : kTableOrder) {
    const double b = number(s, pointer({"diagnostics", "misalignment", "explained", a, "std_before_arcsec"}));
    const double f = number(s, pointer({"diagnostics", "misalignment", "explained", a, "std_after_arcsec"}));
    fmt::format_to(o, "<td class=\"num\">{}</td>",
                   (std::isfinite(b) && std::isfinite(f) && b > 0.0) ? fmt::format("{:.1f} %", 100.0 * (1.0 - f * f / (b * b)))
                                                                     : std::string("&ndash;"));
  }
  fmt::format_to(o,
                 "</tr>\n</tbody></table>\n<p class=\"note\">The rotation absorbs any constant offset of the "
                 "angles: at level attitude a sensor bias and a mounting rotation read the same; they differ "
                 "under motion, where a rotation couples the angles (about the vertical it turns roll into "
                 "pitch). A share of variance near zero or below says that angle's offset is not explained as a "
                 "mounting rotation. Covariance: Newey-West sandwich, bandwidth {} epochs.</p></section>\n",
                 value(s, "/diagnostics/misalignment/hac_bandwidth_epochs", Unit::count, "span"));
  return fmt::to_string(out);
}

std::string uncertainty_section(const nlohmann::json& s) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<section id=\"uncertainty\"><h2>Correction uncertainty</h2>\n"
                 "<table id=\"uncertainty-table\" class=\"data\">\n");
  table_head(o);
  fmt::format_to(o, "<tbody>\n");
  angle_row(o, s, "correction", "correction_arcsec", "", Unit::dms);
  fmt::format_to(o, "<tr><th scope=\"row\">epochs n / effective n<sub>eff</sub></th>");
  for (std::string_view a : kTableOrder) {
    const double n_eff = number(s, pointer({"diagnostics", "correction_uncertainty", "angles", a, "n_eff"}));
    fmt::format_to(o, "<td class=\"num\">{} / {}</td>",
                   value(s, pointer({"diagnostics", "correction_uncertainty", "angles", a, "n"}), Unit::count, "span"),
                   std::isfinite(n_eff) ? fmt::format("{:.0f}", n_eff) : std::string("&ndash;"));
  }
  fmt::format_to(o, "</tr>\n");
  angle_row(o, s, "random (std / &radic;n<sub>eff</sub>)", "correction_uncertainty_arcsec", "random", Unit::dms);
  angle_row(o, s, "systematic (BF survey)", "correction_uncertainty_arcsec", "systematic", Unit::dms);
  angle_row(o, s, "combined", "correction_uncertainty_arcsec", "combined", Unit::dms);
  fmt::format_to(o, "<tr><th scope=\"row\">95 % interval</th>");
  for (std::string_view a : kTableOrder) {
    fmt::format_to(o, "<td class=\"num\">{} to {}</td>",
                   value(s, pointer({"correction_uncertainty_arcsec", a, "ci95", "0"}), Unit::dms, "span"),
                   value(s, pointer({"correction_uncertainty_arcsec", a, "ci95", "1"}), Unit::dms, "span"));
  }
  const bool systematic = member(member(member(s, "diagnostics"), "correction_uncertainty"), "systematic_propagated") == true;
  fmt::format_to(o,
                 "</tr>\n</tbody></table>\n<p class=\"note\">The random part shrinks with the effective number of "
                 "independent epochs, not with n: the differences are autocorrelated. {}</p></section>\n",
                 against_reference(s)
                     ? std::string("A comparison with another sensor has no antenna survey to propagate: the "
                                   "systematic part is the reference's own bias, which these data cannot tell from the "
                                   "sensor's.")
                     : std::string("The systematic part is the survey's error of the antennas' BF coordinates, the "
                                   "same at every epoch, propagated through the adjustment; it does not shrink with n.") +
                           (systematic ? "" : " Not propagated for this run: the systematic part is unknown."));
  return fmt::to_string(out);
}

std::string error_bins_section(const nlohmann::json& s) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const nlohmann::json& bins = member(member(s, "diagnostics"), "bins");
  fmt::format_to(o,
                 "<section id=\"bins\"><h2>Error diagnostics</h2>\n<p>Sensor &minus; GNSS binned against what the "
                 "vessel was doing (GNSS heading, |turn rate|, speed over ground, |roll|, |pitch| at the epoch): "
                 "mean &plusmn; standard error per bin, the standard error std / &radic;n<sub>eff</sub> from the "
                 "bin's own autocorrelation (for |roll|, |pitch| and turn rate a bin takes a few epochs of every "
                 "wave and this is optimistic). A constant bias shows in every bin; an error that depends on the "
                 "variable shows as a trend.</p>\n<p class=\"keys\"><span class=\"key dot\" style=\"--c:#7c3aed\"></span>"
                 "heading <span class=\"key dot\" style=\"--c:#0f766e\"></span>pitch <span class=\"key dot\" "
                 "style=\"--c:#c2410c\"></span>roll &nbsp;&middot;&nbsp; whiskers &plusmn;1 standard error</p>\n"
                 "<div class=\"grid three\">\n");
  struct Variable {
    std::string_view key, title;
  };
  const Variable variables[5] = {{"heading", "GNSS heading"}, {"turn_rate", "|turn rate|"}, {"speed", "speed over ground"},
                                 {"roll", "|roll|"}, {"pitch", "|pitch|"}};
  for (const Variable& v : variables) {
    fmt::format_to(o, "<figure><figcaption>{}</figcaption><div class=\"chart\" id=\"chart-bins-{}\"></div></figure>\n",
                   v.title, v.key);
  }
  fmt::format_to(o, "</div>\n");
  for (const Variable& v : variables) {
    const nlohmann::json& list = member(bins, v.key);
    const std::string unit = member(member(bins, "unit"), v.key).is_string()
                                 ? member(member(bins, "unit"), v.key).get<std::string>() : std::string();
    fmt::format_to(o, "<details><summary>{} &mdash; {} bins</summary>\n", v.title, list.is_array() ? list.size() : 0);
    if (v.key == "speed") {
      const nlohmann::json& source = member(bins, "speed_source");
      fmt::format_to(o, "<p class=\"note\">{}</p>\n",
                     source.is_string() ? "Speed from " + escape(source.get<std::string>()) + "."
                                        : std::string("No speed: antenna 1's positions were not available."));
    }
    if (!list.is_array() || list.empty()) {
      fmt::format_to(o, "<p>No epoch with a value.</p></details>\n");
      continue;
    }
    fmt::format_to(o,
                   "<table class=\"data bins\" id=\"bins-{}\"><thead><tr><th>{}</th><th class=\"num\">epochs</th>"
                   "<th class=\"num\">mean {}</th><th class=\"num\">heading</th><th class=\"num\">pitch</th>"
                   "<th class=\"num\">roll</th></tr></thead><tbody>\n",
                   v.key, escape(unit), escape(unit));
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string index = std::to_string(i);
      const double variable_mean = number(s, pointer({"diagnostics", "bins", v.key, index, "variable_mean"}));
      fmt::format_to(o, "<tr><th scope=\"row\">{:g} to {:g}</th>{}<td class=\"num\">{}</td>",
                     number(s, pointer({"diagnostics", "bins", v.key, index, "low"})),
                     number(s, pointer({"diagnostics", "bins", v.key, index, "high"})),
                     value(s, pointer({"diagnostics", "bins", v.key, index, "epochs"}), Unit::count, "td", "num"),
                     std::isfinite(variable_mean) ? fmt::format("{:.2f}", variable_mean) : std::string("&ndash;"));
      for (std::string_view a : {"heading", "pitch", "roll"}) {
        if (number(s, pointer({"diagnostics", "bins", v.key, index, a, "n"})) > 0) {
          fmt::format_to(o, "<td class=\"num\">{} &plusmn; {}</td>",
                         value(s, pointer({"diagnostics", "bins", v.key, index, a, "mean_arcsec"}), Unit::arcsec, "span"),
                         value(s, pointer({"diagnostics", "bins", v.key, index, a, "se_arcsec"}), Unit::arcsec, "span"));
        } else {
          fmt::format_to(o, "<td class=\"num\">&ndash;</td>");
        }
      }
      fmt::format_to(o, "</tr>\n");
    }
    fmt::format_to(o, "</tbody></table>\n");
    const double without = number(s, pointer({"diagnostics", "bins", "epochs_without_value", v.key}));
    if (without > 0) fmt::format_to(o, "<p class=\"note\">{:.0f} compared epochs have no value.</p>\n", without);
    fmt::format_to(o, "</details>\n");
  }
  fmt::format_to(o, "</section>\n");
  return fmt::to_string(out);
}

std::string soundings_section(const nlohmann::json& s) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<section id=\"soundings\"><h2>What it means for soundings</h2>\n<p>The sensor's errors propagated "
                 "(small angles) to a sounding at {} m depth on a beam {}&deg; from the vertical: roll moves the "
                 "depth by z&middot;tan&thinsp;&theta;&middot;&delta;roll and the footprint across track by "
                 "z&middot;&delta;roll; pitch along track by z&middot;&delta;pitch; heading along track by "
                 "z&middot;tan&thinsp;&theta;&middot;&delta;heading. As installed each angle's error is its RMSE; "
                 "after the correction, &radic;(std&sup2; + u&sup2;) with u the correction's uncertainty. 95 %: "
                 "1.96&sigma; vertically, the exact 95 % radius of the two horizontal components. Lever arms, "
                 "heave and refraction are not included: this is the attitude sensor's share only.</p>\n",
                 fmt::format("{:g}", number(s, "/soundings/depth_m")), fmt::format("{:g}", number(s, "/soundings/beam_angle_deg")));
  fmt::format_to(o,
                 "<table id=\"soundings-table\" class=\"data\"><thead><tr><th></th><th class=\"num\">depth <span class=\"lc\">&sigma;</span></th>"
                 "<th class=\"num\">across <span class=\"lc\">&sigma;</span></th><th class=\"num\">along <span "
                 "class=\"lc\">&sigma;</span></th><th class=\"num\">TVU 95 %</th>"
                 "<th class=\"num\">THU 95 %</th></tr></thead><tbody>\n");
  for (std::string_view state : {"installed", "corrected"}) {
    fmt::format_to(o, "<tr><th scope=\"row\">{}</th>", state == "installed" ? "as installed" : "after correction");
    for (std::string_view k : {"depth_m", "across_m", "along_m", "tvu95_m", "thu95_m"}) {
      fmt::format_to(o, "{}", value(s, pointer({"soundings", state, k}), Unit::metres, "td", "num"));
    }
    fmt::format_to(o, "</tr>\n");
  }
  fmt::format_to(o,
                 "</tbody></table>\n<h3>Against {} </h3><p class=\"note\">The sensor's 95 % value as a share of each "
                 "order's limit at this depth (the rest of the budget is for everything else).</p>\n"
                 "<table id=\"s44-table\" class=\"data\"><thead><tr><th>order</th><th class=\"num\">TVU limit</th>"
                 "<th class=\"num\">THU limit</th><th>TVU share, installed &rarr; corrected</th>"
                 "<th>THU share, installed &rarr; corrected</th></tr></thead><tbody>\n",
                 escape(member(member(s, "soundings"), "standard").is_string()
                            ? member(member(s, "soundings"), "standard").get<std::string>() : std::string("IHO S-44")));
  const nlohmann::json& orders = member(member(s, "soundings"), "s44");
  for (std::size_t i = 0; orders.is_array() && i < orders.size(); ++i) {
    const std::string index = std::to_string(i);
    fmt::format_to(o, "<tr><th scope=\"row\">{}</th>{}{}",
                   escape(member(orders[i], "order").is_string() ? member(orders[i], "order").get<std::string>() : ""),
                   value(s, pointer({"soundings", "s44", index, "tvu_limit_m"}), Unit::metres, "td", "num"),
                   value(s, pointer({"soundings", "s44", index, "thu_limit_m"}), Unit::metres, "td", "num"));
    for (std::string_view k : {"tvu_share", "thu_share"}) {
      const double installed = number(s, pointer({"soundings", "s44", index, "installed", k}));
      const double corrected = number(s, pointer({"soundings", "s44", index, "corrected", k}));
      auto bar = [](double share, std::string_view cls) {
        if (!std::isfinite(share)) return std::string();
        return fmt::format("<span class=\"bar {}{}\" style=\"width:{:.1f}%\"></span>", cls, share > 1.0 ? " over" : "",
                           100.0 * std::min(share, 1.0));
      };
      fmt::format_to(o, "<td><div class=\"share\"><div class=\"track\">{}{}</div>{} &rarr; {}</div></td>",
                     bar(installed, "installed"), bar(corrected, "corrected"),
                     value(s, pointer({"soundings", "s44", index, "installed", k}), Unit::share, "span"),
                     value(s, pointer({"soundings", "s44", index, "corrected", k}), Unit::share, "span"));
    }
    fmt::format_to(o, "</tr>\n");
  }
  fmt::format_to(o, "</tbody></table></section>\n");
  return fmt::to_string(out);
}

namespace {

// The reasons of one account (a {"reason": count} object with its {"reason": {"first": [...]}}).
void reasons(Out o, const nlohmann::json& s, const std::string& base, const nlohmann::json& account,
             std::string_view where) {
  const nlohmann::json& rejected = member(account, "rejected");
  if (!rejected.is_object()) return;
  for (const auto& [reason, count] : rejected.items()) {
    const nlohmann::json& first = member(member(member(account, "rejected_first"), reason), "first");
    std::string examples;
    for (std::size_t i = 0; first.is_array() && i < first.size(); ++i) {
      examples += (i ? ", " : "") + first[i].dump();
    }
    if (first.is_array() && count.is_number() && count.get<double>() > static_cast<double>(first.size())) examples += ", &hellip;";
    fmt::format_to(o, "<tr class=\"reason\"><td>{}</td>{}<td class=\"examples\">{}</td></tr>\n", escape(reason),
                   value(s, base + pointer({"rejected", reason}), Unit::count, "td", "num"),
                   examples.empty() ? std::string() : fmt::format("{} {}", where, examples));
  }
}

}  // namespace

std::string accounting_section(const nlohmann::json& s, const std::string& survey_dir) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  const nlohmann::json& epochs = member(s, "epochs");
  fmt::format_to(o,
                 "<section id=\"accounting\"><h2>Accounting</h2>\n<p>Where every GNSS epoch and every input line "
                 "went: used, or counted under its reason with the first epoch or line numbers.</p>\n"
                 "<div class=\"grid two\"><div><h3>GNSS epochs</h3><table id=\"accounting-epochs\" class=\"data\">"
                 "<tbody>\n<tr><th scope=\"row\">GNSS epochs</th>{}<td></td></tr>\n"
                 "<tr><th scope=\"row\">attitude solved</th>{}<td></td></tr>\n",
                 value(s, "/epochs/gnss", Unit::count, "td", "num"), value(s, "/epochs/solved", Unit::count, "td", "num"));
  if (epochs.contains("compared")) {
    fmt::format_to(o, "<tr><th scope=\"row\">compared with the sensor</th>{}<td></td></tr>\n",
                   value(s, "/epochs/compared", Unit::count, "td", "num"));
  }
  fmt::format_to(o, "<tr class=\"group\"><th scope=\"row\" colspan=\"3\">without a result</th></tr>\n");
  reasons(o, s, "/epochs", epochs, "epochs");
  const nlohmann::json& excluded = member(epochs, "excluded_antennas");
  if (excluded.is_object()) {
    for (const auto& [reason, count] : excluded.items()) {
      fmt::format_to(o, "<tr><th scope=\"row\">solved without {}</th>{}<td></td></tr>\n", escape(reason),
                     value(s, pointer({"epochs", "excluded_antennas", reason}), Unit::count, "td", "num"));
    }
  }
  fmt::format_to(o, "<tr><th scope=\"row\">failing the global test</th>{}<td></td></tr>\n",
                 value(s, "/epochs/global_test_failed", Unit::count, "td", "num"));
  fmt::format_to(o, "</tbody></table></div>\n<div><h3>Input lines</h3><table id=\"accounting-lines\" class=\"data\">"
                    "<tbody>\n");
  auto input = [&](const std::string& base, const nlohmann::json& account) {
    const std::string role = member(account, "role").is_string() ? member(account, "role").get<std::string>() : "sensor";
    const std::string file = member(account, "file").is_string() ? member(account, "file").get<std::string>() : "";
    fmt::format_to(o, "<tr class=\"group\"><th scope=\"row\" colspan=\"3\">{} {}</th></tr>\n", escape(role),
                   html::file(file, survey_dir));
    fmt::format_to(o, "<tr><td>lines read</td>{}<td></td></tr>\n<tr><td>used</td>{}<td></td></tr>\n",
                   value(s, base + "/read", Unit::count, "td", "num"), value(s, base + "/used", Unit::count, "td", "num"));
    reasons(o, s, base, account, "lines");
    if (member(account, "variances_floored").is_number()) {
      fmt::format_to(o, "<tr><td>variance raised to the floor</td>{}<td></td></tr>\n",
                     value(s, base + "/variances_floored", Unit::count, "td", "num"));
    }
    if (member(account, "unchecked").is_number() && member(account, "unchecked").get<double>() > 0) {
      fmt::format_to(o, "<tr><td>without a checksum (accepted)</td>{}<td></td></tr>\n",
                     value(s, base + "/unchecked", Unit::count, "td", "num"));
    }
  };
  const nlohmann::json& positions = member(s, "position_lines");
  for (std::size_t i = 0; positions.is_array() && i < positions.size(); ++i) {
    input(pointer({"position_lines", std::to_string(i)}), positions[i]);
  }
  if (s.contains("sensor_lines")) input("/sensor_lines", member(s, "sensor_lines"));
  fmt::format_to(o, "</tbody></table></div></div></section>\n");
  return fmt::to_string(out);
}

}  // namespace attcal::report::html
