// SPDX-License-Identifier: MIT
#include "attcal/gnss/baselines_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "attcal/geodesy/geodetic.hpp"
#include "attcal/time/time.hpp"
#include "rtklib_pos_fields.hpp"

namespace attcal::gnss {
namespace {

using detail::rtklib_time;
using detail::signed_sqrt;

// The estimate of baseline index i (0 for antenna 2) and the joint covariance it belongs to.
struct Chosen {
  const Eigen::Vector3d& b;
  const Eigen::MatrixXd& cov;
};
Chosen chosen(const BaselineEpoch& e, std::size_t i) {
  const bool fixed = e.fixed && e.baseline_fixed[i];
  return {fixed ? e.fixed_ecef_m[i] : e.float_ecef_m[i], e.covariance()};
}

Eigen::Matrix3d block(const Eigen::MatrixXd& cov, std::size_t i, std::size_t j) {
  return cov.block<3, 3>(3 * static_cast<Eigen::Index>(i), 3 * static_cast<Eigen::Index>(j));
}

}  // namespace

Eigen::Matrix3d baseline_enu_rotation(const BaselineRun& run) {
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(run.antenna1_mean_ecef_m);
  return geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
}

std::string format_baselines_csv(const BaselineRun& run, const BaselineOutputInfo& info) {
  const Eigen::Matrix3d r = baseline_enu_rotation(run);
  std::string s =
      "time_gpst,from,to,e_m,n_m,u_m,sd_e_m,sd_n_m,sd_u_m,fix,ratio,cov_en_m2,cov_eu_m2,cov_nu_m2,phase_dd,"
      "ambiguities_fixed\n";
  char buf[512];
  for (const BaselineEpoch& e : run.epochs) {
    const std::string t = format_iso(e.time, 3);
    for (std::size_t i = 0; i < e.present.size(); ++i) {
      if (!e.present[i]) continue;
      const Chosen c = chosen(e, i);
      const Eigen::Vector3d v = r * c.b;
      const Eigen::Matrix3d q = geodesy::rotate_covariance(r, block(c.cov, i, i));
      const bool fixed = e.fixed && e.baseline_fixed[i];
      std::snprintf(buf, sizeof buf, "%s,%s,%s,%.5f,%.5f,%.5f,%.4e,%.4e,%.4e,%s,%.2f,%.4e,%.4e,%.4e,%d,%d\n", t.c_str(),
                    info.names[0].c_str(), info.names[i + 1].c_str(), v(0), v(1), v(2), std::sqrt(q(0, 0)),
                    std::sqrt(q(1, 1)), std::sqrt(q(2, 2)), fixed ? "fixed" : "float", e.fixed ? e.fixed_ratio : e.ratio,
                    q(0, 1), q(0, 2), q(1, 2), e.phase_dd, e.ambiguities_fixed);
      s += buf;
    }
  }
  return s;
}

std::string format_baselines_cross_csv(const BaselineRun& run, const BaselineOutputInfo& info) {
  const Eigen::Matrix3d r = baseline_enu_rotation(run);
  std::string s = "time_gpst,to_a,to_b,c_ee,c_en,c_eu,c_ne,c_nn,c_nu,c_ue,c_un,c_uu\n";
  char buf[512];
  for (const BaselineEpoch& e : run.epochs) {
    const std::string t = format_iso(e.time, 3);
    const Eigen::MatrixXd& cov = e.covariance();
    for (std::size_t i = 0; i < e.present.size(); ++i) {
      for (std::size_t j = i + 1; j < e.present.size(); ++j) {
        if (!e.present[i] || !e.present[j]) continue;
        const Eigen::Matrix3d c = r * block(cov, i, j) * r.transpose();
        std::snprintf(buf, sizeof buf, "%s,%s,%s,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e\n", t.c_str(),
                      info.names[i + 1].c_str(), info.names[j + 1].c_str(), c(0, 0), c(0, 1), c(0, 2), c(1, 0),
                      c(1, 1), c(1, 2), c(2, 0), c(2, 1), c(2, 2));
        s += buf;
      }
    }
  }
  return s;
}

std::string format_baseline_pos(const BaselineRun& run, const BaselineOutputInfo& info, int a) {
  const auto i = static_cast<std::size_t>(a - 1);
  const Eigen::Matrix3d r = baseline_enu_rotation(run);
  std::string lines;
  const Time* first = nullptr;
  const Time* last = nullptr;
  char buf[512];
  for (const BaselineEpoch& e : run.epochs) {
    if (!e.present[i]) continue;
    if (!first) first = &e.time;
    last = &e.time;
    const Chosen c = chosen(e, i);
    const Eigen::Vector3d v = r * c.b;
    const Eigen::Matrix3d q = geodesy::rotate_covariance(r, block(c.cov, i, i));
    const bool fixed = e.fixed && e.baseline_fixed[i];
    std::snprintf(buf, sizeof buf, "%s %14.4f %14.4f %14.4f %3d %3d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %6.2f %6.1f\n",
                  rtklib_time(e.time, 3).c_str(), v(0), v(1), v(2), fixed ? 1 : 2, std::min(e.phase_dd, 999),
                  std::sqrt(q(0, 0)), std::sqrt(q(1, 1)), std::sqrt(q(2, 2)), signed_sqrt(q(0, 1)),
                  signed_sqrt(q(1, 2)), signed_sqrt(q(2, 0)), 0.0, e.fixed ? e.fixed_ratio : e.ratio);
    lines += buf;
  }
  std::string s = "% program   : attcal baselines\n";
  for (const std::string& in : info.inputs) s += "% inp file  : " + in + "\n";
  if (first) {
    s += "% obs start : " + rtklib_time(*first, 1) + " GPST\n";
    s += "% obs end   : " + rtklib_time(*last, 1) + " GPST\n";
  }
  s += std::string("% pos mode  : ") + (info.kinematic ? "Kinematic" : "Static") + "\n";
  std::snprintf(buf, sizeof buf, "%% elev mask : %.1f deg\n", info.elevation_mask_deg);
  s += buf;
  s += "% ephemeris : Broadcast\n% navi sys  : " + info.systems + "\n";
  s += std::string("% amb res   : ") + (info.ambiguity_mode == AmbiguityMode::fix_and_hold ? "Fix and Hold" : "Continuous") + "\n";
  s += "% rover     : " + info.names[i + 1] + ", base: " + info.names[0] + "\n";
  const Eigen::Vector3d& o = run.antenna1_mean_ecef_m;
  std::snprintf(buf, sizeof buf, "%% ref pos   : %14.4f %14.4f %14.4f\n%%\n", o(0), o(1), o(2));
  s += buf;
  s += "% (e/n/u-baseline=WGS84,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n";
  std::snprintf(buf, sizeof buf, "%%  %-20s %14s %14s %14s %3s %3s %8s %8s %8s %8s %8s %8s %6s %6s\n", "GPST",
                "e-baseline(m)", "n-baseline(m)", "u-baseline(m)", "Q", "ns", "sde(m)", "sdn(m)", "sdu(m)", "sden(m)",
                "sdnu(m)", "sdue(m)", "age(s)", "ratio");
  s += buf;
  return s + lines;
}

}  // namespace attcal::gnss
