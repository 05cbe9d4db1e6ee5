// SPDX-License-Identifier: MIT
#include "rtklib_pos_header.hpp"

#include <charconv>
#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "line_fields.hpp"

namespace attcal::io::detail {
namespace {

constexpr std::size_t kAbsent = RtklibLayout::kAbsent;

// Index of each covariance term in RtklibLayout::covariance.
enum Term : std::size_t { t00, t11, t22, t01, t12, t02 };

struct PositionLabel {
  std::string_view label;
  RtklibForm form;
  std::size_t axis;
  std::size_t width;  // fields the value takes
  bool dms;
};

constexpr PositionLabel kPositionLabels[] = {
    {"latitude(deg)", RtklibForm::llh, 0, 1, false},   {"longitude(deg)", RtklibForm::llh, 1, 1, false},
    {"latitude(d'\")", RtklibForm::llh, 0, 3, true},   {"longitude(d'\")", RtklibForm::llh, 1, 3, true},
    {"height(m)", RtklibForm::llh, 2, 1, false},       {"x-ecef(m)", RtklibForm::xyz, 0, 1, false},
    {"y-ecef(m)", RtklibForm::xyz, 1, 1, false},       {"z-ecef(m)", RtklibForm::xyz, 2, 1, false},
    {"e-baseline(m)", RtklibForm::enu, 0, 1, false},   {"n-baseline(m)", RtklibForm::enu, 1, 1, false},
    {"u-baseline(m)", RtklibForm::enu, 2, 1, false},
};

struct CovarianceLabel {
  std::string_view label;
  bool ecef;  // an x/y/z term (else e/n/u)
  Term term;
};

// RTKLIB's labels name each pair in the order its writer prints them (llh: sdne sdeu sdun; enu:
// sden sdnu sdue); both spellings of a pair mean the same term.
constexpr CovarianceLabel kCovarianceLabels[] = {
    {"sde(m)", false, t00},  {"sdn(m)", false, t11},  {"sdu(m)", false, t22},  {"sdne(m)", false, t01},
    {"sden(m)", false, t01}, {"sdnu(m)", false, t12}, {"sdun(m)", false, t12}, {"sdeu(m)", false, t02},
    {"sdue(m)", false, t02}, {"sdx(m)", true, t00},   {"sdy(m)", true, t11},   {"sdz(m)", true, t22},
    {"sdxy(m)", true, t01},  {"sdyz(m)", true, t12},  {"sdzx(m)", true, t02},
};

std::optional<RtklibTimeSystem> time_system_of(std::string_view label) {
  if (label == "GPST") return RtklibTimeSystem::gpst;
  if (label == "UTC") return RtklibTimeSystem::utc;
  if (label == "JST") return RtklibTimeSystem::jst;
  return std::nullopt;
}

const char* form_name(RtklibForm form) {
  switch (form) {
    case RtklibForm::llh: return "latitude/longitude/height";
    case RtklibForm::xyz: return "x/y/z-ecef";
    case RtklibForm::enu: return "e/n/u-baseline";
  }
  return "";
}

}  // namespace

std::optional<RtklibLayout> parse_rtklib_labels(std::string_view text, const std::string& source, std::size_t line) {
  LineFields labels;
  labels.split_runs(text);
  if (labels.size() == 0) return std::nullopt;
  const auto system = time_system_of(labels[0]);
  if (!system) return std::nullopt;
  if (labels.overflow()) throw InputError(source, line, "too many column labels");

  RtklibLayout layout;
  layout.time_system = *system;
  layout.position.fill(kAbsent);
  layout.covariance.fill(kAbsent);
  std::optional<RtklibForm> form;
  bool ecef_terms = false, enu_terms = false;
  // RTKLIB's d'" header prints "sdue(m)" where it means "sdun(m)" (a label typo in solution.c),
  // so "sdue(m)" is placed once the form and the other labels are known.
  std::size_t sdue_field = kAbsent;
  std::size_t field = 2;  // the time takes fields 0 and 1
  bool any_known = false;

  auto duplicate = [&](std::string_view label) {
    return InputError(source, line, "column label '" + std::string(label) + "' appears twice");
  };
  for (std::size_t i = 1; i < labels.size(); ++i) {
    const std::string_view label = labels[i];
    std::size_t width = 1;
    bool known = false;
    for (const PositionLabel& p : kPositionLabels) {
      if (label != p.label) continue;
      known = true;
      if (form && *form != p.form) {
        throw InputError(source, line, std::string("column labels mix the ") + form_name(*form) + " and " +
                                           form_name(p.form) + " forms");
      }
      form = p.form;
      if (layout.position[p.axis] != kAbsent) throw duplicate(label);
      layout.position[p.axis] = field;
      layout.dms = layout.dms || p.dms;
      width = p.width;
    }
    for (const CovarianceLabel& c : kCovarianceLabels) {
      if (known || label != c.label) continue;
      known = true;
      (c.ecef ? ecef_terms : enu_terms) = true;
      if (label == "sdue(m)") {
        if (sdue_field != kAbsent) throw duplicate(label);
        sdue_field = field;
        continue;
      }
      std::size_t& slot = layout.covariance[c.term];
      if (slot != kAbsent) throw duplicate(label);
      slot = field;
    }
    if (!known && label == "Q") {
      if (layout.quality != kAbsent) throw duplicate(label);
      layout.quality = field;
      known = true;
    } else if (!known && label == "ns") {
      if (layout.satellites != kAbsent) throw duplicate(label);
      layout.satellites = field;
      known = true;
    }
    any_known = any_known || known;
    field += width;
  }
  layout.columns = field;
  if (!any_known) return std::nullopt;  // a comment that happens to start with GPST, UTC or JST

  if (!form) {
    throw InputError(source, line,
                     "column labels name no position: expected latitude(deg)/latitude(d'\"), longitude, height(m); "
                     "x/y/z-ecef(m); or e/n/u-baseline(m)");
  }
  layout.form = *form;
  if (sdue_field != kAbsent) {
    const bool typo = layout.form == RtklibForm::llh && layout.covariance[t02] != kAbsent;
    std::size_t& slot = layout.covariance[typo ? t12 : t02];
    if (slot != kAbsent) throw duplicate("sdue(m)");
    slot = sdue_field;
  }
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (layout.position[axis] == kAbsent) {
      throw InputError(source, line, std::string("column labels lack a ") + form_name(layout.form) + " position column");
    }
  }
  if (layout.quality == kAbsent) throw InputError(source, line, "column labels lack the quality column 'Q'");
  const bool wants_ecef = layout.form == RtklibForm::xyz;
  if ((wants_ecef && enu_terms) || (!wants_ecef && ecef_terms)) {
    throw InputError(source, line, std::string("standard-deviation columns do not match the ") + form_name(layout.form) +
                                       " form");
  }
  if (layout.covariance[t00] == kAbsent || layout.covariance[t11] == kAbsent || layout.covariance[t22] == kAbsent) {
    throw InputError(source, line, "column labels lack the standard-deviation columns (sdn/sde/sdu or sdx/sdy/sdz)");
  }
  return layout;
}

std::optional<Eigen::Vector3d> parse_rtklib_ref_pos(std::string_view value) {
  double v[8];
  std::size_t n = 0;
  const char* p = value.data();
  const char* const end = p + value.size();
  while (true) {
    while (p != end && (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r')) ++p;
    if (p == end) break;
    if (n == 8) return std::nullopt;
    if (*p == '+') ++p;
    const auto [q, ec] = std::from_chars(p, end, v[n]);
    if (ec != std::errc{} || !std::isfinite(v[n])) return std::nullopt;
    p = q;
    ++n;
  }
  geodesy::Geodetic g;
  if (n == 3) {
    const Eigen::Vector3d x(v[0], v[1], v[2]);
    if (x.norm() > 1e6) return x;
    g.lat_rad = deg_to_rad(v[0]);
    g.lon_rad = deg_to_rad(v[1]);
    g.height_m = v[2];
    if (std::fabs(v[0]) > 90.0 || std::fabs(v[1]) > 360.0) return std::nullopt;
  } else if (n == 7) {
    auto dms = [](const double* d) {
      const double magnitude = std::fabs(d[0]) + d[1] / 60.0 + d[2] / 3600.0;
      return std::signbit(d[0]) ? -magnitude : magnitude;
    };
    const double lat = dms(v), lon = dms(v + 3);
    if (std::fabs(lat) > 90.0 || std::fabs(lon) > 360.0) return std::nullopt;
    g.lat_rad = deg_to_rad(lat);
    g.lon_rad = deg_to_rad(lon);
    g.height_m = v[6];
  } else {
    return std::nullopt;
  }
  return geodesy::ecef_from_geodetic(g);
}

}  // namespace attcal::io::detail
