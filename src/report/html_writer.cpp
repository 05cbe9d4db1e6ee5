// SPDX-License-Identifier: MIT
#include "html_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "attcal/calibration/dms.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::report::html {
namespace {

constexpr std::string_view kMissing = "\xE2\x80\x93";  // en dash

const nlohmann::json* find(const nlohmann::json& summary, const std::string& ptr) {
  const nlohmann::json::json_pointer p(ptr);
  return summary.contains(p) ? &summary.at(p) : nullptr;
}

std::string_view unit_name(Unit unit) {
  switch (unit) {
    case Unit::dms: return "dms";
    case Unit::arcsec: return "arcsec";
    case Unit::count: return "count";
    case Unit::ms: return "ms";
    case Unit::metres: return "m";
    case Unit::share: return "share";
    case Unit::verdict: return "verdict";
    case Unit::fixed6: return "fixed6";
  }
  return "";
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kGpstEpochUnixS = 315964800.0;  // 1980-01-06T00:00:00 after 1970-01-01T00:00:00

double rounded(double v, double step) { return std::isfinite(v) ? std::round(v / step) * step : kNaN; }

}  // namespace

nlohmann::json rounded_array(const std::vector<double>& v, double step) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(rounded(x, step)) : nlohmann::json(nullptr));
  return a;
}

double clock_s(const Time& t) { return t.seconds() + kGpstEpochUnixS; }

nlohmann::json series_json(const DisplaySeries& d, std::initializer_list<Named> names) {
  nlohmann::json j = {{"x", rounded_array(d.x, 1e-3)}, {"epochs", d.epochs}, {"reduced", d.reduced}};
  std::size_t s = 0;
  for (const Named& n : names) j[n.name] = rounded_array(d.y[s++], n.step);
  return j;
}

std::string embeddable(const nlohmann::json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::vector<double> unwrapped_heading_deg(const calibration::Differences& differences) {
  std::vector<double> h;
  h.reserve(differences.size());
  double last = kNaN;
  for (const calibration::EpochDifference& d : differences) {
    const double v = wrap_360_deg(rad_to_deg(d.gnss.heading_rad));
    if (std::isfinite(v)) last = std::isfinite(last) ? last + wrap_180_deg(v - wrap_360_deg(last)) : v;
    h.push_back(std::isfinite(v) ? last : kNaN);
  }
  return h;
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string pointer(std::initializer_list<std::string_view> tokens) {
  std::string out;
  for (std::string_view t : tokens) {
    out += '/';
    for (char c : t) {
      if (c == '~') {
        out += "~0";
      } else if (c == '/') {
        out += "~1";
      } else {
        out += c;
      }
    }
  }
  return out;
}

double number(const nlohmann::json& summary, const std::string& ptr) {
  const nlohmann::json* v = find(summary, ptr);
  return (v && v->is_number()) ? v->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string dms(double rad) { return std::isfinite(rad) ? calibration::format_dms(rad) : std::string(kMissing); }

std::string file(const std::string& path, const std::string& base) {
  if (path.empty()) return std::string(kMissing);
  std::string shown = path;
  if (!base.empty()) {
    const std::filesystem::path relative = std::filesystem::path(path).lexically_relative(base);
    if (!relative.empty() && *relative.begin() != "..") shown = relative.string();
  }
  return fmt::format("<code title=\"{}\">{}</code>", escape(path), escape(shown));
}

std::string time_text(const Time& t) {
  std::string iso = format_iso(t, 3);
  if (iso.size() > 10) iso[10] = ' ';
  return iso + (t.scale() == TimeScale::gpst ? " GPST" : " UTC");
}

std::string text(const nlohmann::json& summary, const std::string& ptr, Unit unit) {
  const nlohmann::json* v = find(summary, ptr);
  if (!v || v->is_null()) return std::string(kMissing);
  if (unit == Unit::verdict) return v->get<bool>() ? "pass" : "FAIL";
  if (unit == Unit::count) return std::to_string(v->get<long long>());
  const double x = v->get<double>();
  switch (unit) {
    case Unit::dms: return calibration::format_dms(arcsec_to_rad(x));
    case Unit::arcsec: return fmt::format("{:+.1f}\"", x);
    case Unit::ms: return fmt::format("{:.2f} ms", x * 1e3);
    case Unit::metres: return fmt::format("{:.3f} m", x);
    case Unit::share: return fmt::format("{:.0f} %", 100.0 * x);
    case Unit::fixed6: return fmt::format("{:.6f}", x);
    default: return std::string(kMissing);
  }
}

std::string value(const nlohmann::json& summary, const std::string& ptr, Unit unit, std::string_view tag,
                  std::string_view cls) {
  return fmt::format("<{0} data-summary=\"{1}\" data-unit=\"{2}\"{3}>{4}</{0}>", tag, escape(ptr), unit_name(unit),
                     cls.empty() ? std::string() : fmt::format(" class=\"{}\"", cls), escape(text(summary, ptr, unit)));
}

}  // namespace attcal::report::html
