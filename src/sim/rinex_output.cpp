// SPDX-License-Identifier: MIT
#include "attcal/sim/rinex_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <numeric>

#include "attcal/core/error.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/sim/rinex_obs_writer.hpp"

namespace attcal::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kLeverArmHalfSpanS = 0.005;

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

/// The span of the file's ephemerides of the systems used, for the error message.
std::string ephemeris_span(const gnss::NavData& nav) {
  if (nav.kepler.empty()) return "the file has no GPS or Galileo ephemerides";
  auto [lo, hi] = std::minmax_element(nav.kepler.begin(), nav.kepler.end(),
                                      [](const auto& a, const auto& b) { return a.toe.ns() < b.toe.ns(); });
  return fmt::format("its ephemerides' reference times run from {} to {} GPST", format_iso(lo->toe), format_iso(hi->toe));
}

}  // namespace

RinexOutput::RinexOutput(const Scenario& sc, const Timeline& tl, const fs::path& dir, SimulationSummary& summary)
    : scenario_(sc),
      timeline_(tl),
      summary_(summary),
      nav_(gnss::read_rinex_nav(sc.rinex.navigation)),
      track_(sc),
      bf_m_(3, static_cast<Eigen::Index>(sc.antennas.antennas.size())) {
  for (Eigen::Index i = 0; i < bf_m_.cols(); ++i) bf_m_.col(i) = sc.antennas.antennas[static_cast<std::size_t>(i)].xyz_m;
  model_ = std::make_unique<RinexObservationModel>(sc, nav_, tl.gnss_epoch_count());
  const Eigen::Vector3d start = geodesy::ecef_from_geodetic(track_.antenna1());
  for (const Time& t : {tl.gnss_time(0), tl.gnss_time(tl.gnss_epoch_count() - 1)}) {
    const int n = model_->satellites_in_view(t, start);
    if (n < kMinSatellitesInView) {
      throw InputError(sc.rinex.navigation, 0,
                       fmt::format("rinex.navigation: at {} GPST (the trial runs {} to {}) only {} satellites of the "
                                   "scenario's signals have a valid broadcast ephemeris above {} deg, {} are needed; {}",
                                   format_iso(t), format_iso(tl.gnss_time(0)),
                                   format_iso(tl.gnss_time(tl.gnss_epoch_count() - 1)), n, sc.rinex.elevation_mask_deg,
                                   kMinSatellitesInView, ephemeris_span(nav_)));
    }
  }
  std::error_code ec;
  fs::create_directories(dir / "rinex", ec);
  if (ec) throw InputError((dir / "rinex").string(), 0, "cannot create folder: " + ec.message());
  summary.rinex.written = true;
  summary.rinex.navigation = fs::absolute(sc.rinex.navigation).lexically_normal().string();
  const auto open = [&](const std::string& relative) {
    paths_.push_back((dir / relative).string());
    files_.emplace_back(paths_.back(), std::ios::binary | std::ios::trunc);
    if (!files_.back()) throw InputError(paths_.back(), 0, errno_text("cannot open for writing"));
    summary.files.push_back(relative);
  };
  for (std::size_t i = 0; i < sc.antennas.antennas.size(); ++i) {
    const std::string& name = sc.antennas.antennas[i].name;
    summary.antennas[i].file = "rinex/" + name + ".obs";
    open(summary.antennas[i].file);
    // The first tag written: the second when the first is received before the start.
    const Time first = tl.gnss_time(model_->receiver_clock_s(i, 0.0) > 0.0 ? 1 : 0);
    RinexObsHeaderInfo info{name, start + (bf_m_.col(static_cast<Eigen::Index>(i))), model_->signals(),
                            tl.gnss_interval_s(), first};
    files_.back() << format_rinex_obs_header(info);
    summary.rinex.clock_bias_s.push_back(model_->clock_bias_s(i));
    summary.rinex.clock_drift.push_back(model_->clock_drift(i));
    summary.rinex.observations.push_back(0);
  }
  open("rinex/reception.csv");
  files_.back() << "time_gpst,antenna,clock_s,x_m,y_m,z_m\n";
}

RinexOutput::~RinexOutput() = default;

std::vector<int> RinexOutput::write_epoch(std::size_t k) {
  const std::size_t n = scenario_.antennas.antennas.size();
  const Time tag = timeline_.gnss_time(k);
  const double t_s = timeline_.gnss_offset_s(k);
  std::vector<double> reception_s(n);
  for (std::size_t i = 0; i < n; ++i) reception_s[i] = t_s - model_->receiver_clock_s(i, t_s);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return reception_s[a] < reception_s[b]; });
  std::vector<int> written(n, 0);
  for (const std::size_t i : order) {
    const double tau = reception_s[i];
    if (tau < 0.0) {
      ++summary_.antennas[i].missing;
      continue;
    }
    const geodesy::Geodetic& g1 = track_.advance_to(tau);
    const Eigen::Vector3d x1 = geodesy::ecef_from_geodetic(g1);
    const auto col = static_cast<Eigen::Index>(i);
    const Eigen::Vector3d x = antenna_positions_ecef(x1, track_.attitude(tau), bf_m_).col(col);
    const double c = track_.route().course_rad(tau), speed = track_.route().speed_mps(tau);
    const Eigen::Vector3d v1 =
        geodesy::enu_from_ecef(g1.lat_rad, g1.lon_rad).transpose() * Eigen::Vector3d(speed * std::sin(c), speed * std::cos(c), 0.0);
    const Eigen::Vector3d lever_rate =
        (antenna_positions_ecef(x1, track_.attitude(tau + kLeverArmHalfSpanS), bf_m_).col(col) -
         antenna_positions_ecef(x1, track_.attitude(tau - kLeverArmHalfSpanS), bf_m_).col(col)) /
        (2.0 * kLeverArmHalfSpanS);
    const std::vector<SimulatedSatellite> sats = model_->observe(i, k, tag, x, v1 + lever_rate);
    files_[i] << format_rinex_obs_epoch(tag, sats, model_->signals());
    for (const SimulatedSatellite& s : sats) {
      for (const auto& v : s.values) summary_.rinex.observations[i] += v ? 1 : 0;
    }
    files_.back() << fmt::format("{},{},{:.12f},{:.5f},{:.5f},{:.5f}\n", format_iso(tag, 3), scenario_.antennas.antennas[i].name,
                                 model_->receiver_clock_s(i, t_s), x.x(), x.y(), x.z());
    written[i] = 1;
    ++summary_.antennas[i].written;
  }
  return written;
}

void RinexOutput::finish() {
  for (std::size_t i = 0; i < files_.size(); ++i) {
    files_[i].close();
    if (!files_[i]) throw InputError(paths_[i], 0, errno_text("cannot write"));
  }
  for (const InjectedSlip& s : model_->slips()) {
    summary_.rinex.slips.push_back({scenario_.antennas.antennas[s.antenna].name, timeline_.gnss_time(s.epoch),
                                    gnss::to_string(s.sat), gnss::to_string(s.signal), s.cycles, s.lli});
  }
}

}  // namespace attcal::sim
