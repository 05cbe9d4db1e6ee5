// SPDX-License-Identifier: MIT
// attcal spp OBS NAV... --out FILE.pos: single-point positions of every observation epoch, in
// RTKLIB's llh .pos form (Q = 5, sd columns from the covariance); every epoch solved or counted
// under the reason it has no solution.

#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/gnss/pos_writer.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/gnss/rinex_obs_reader.hpp"
#include "attcal/gnss/spp.hpp"
#include "attcal/gnss/system_choice.hpp"
#include "command.hpp"

namespace attcal::cli {

using namespace attcal::gnss;

Runner add_spp_command(CLI::App& app) {
  struct Options {
    std::string obs;
    std::vector<std::string> nav;
    std::string out;
    double elevation_mask_deg = 15.0;
    std::string systems = "GRECJ";
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("spp",
                                     "Single-point positions from RINEX observations and broadcast navigation: "
                                     "one solution per epoch in RTKLIB's llh .pos form (Q = 5, sd from the "
                                     "covariance).");
  sub->add_option("obs", o->obs, "RINEX observation file (2.1x or 3.0x)")->required();
  sub->add_option("nav", o->nav, "RINEX navigation files (mixed 3.0x, or 2.x GPS and GLONASS)")->required();
  sub->add_option("--out", o->out, "The .pos file to write")->required();
  sub->add_option("--elevation-mask", o->elevation_mask_deg, "Elevation mask, degrees (default 15)")
      ->check(CLI::Range(0.0, 89.9));
  sub->add_option("--systems", o->systems,
                  "Satellite systems by RINEX letter: G GPS, R GLONASS, E Galileo, C BeiDou, J QZSS, I NavIC "
                  "(default GRECJ)");
  sub->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o]() {
    SppOptions options;
    options.elevation_mask_rad = deg_to_rad(o->elevation_mask_deg);
    const gnss::SystemChoice systems = gnss::parse_system_letters(o->systems);
    options.systems = systems.systems;
    NavData nav = read_rinex_nav(o->nav.front());
    for (std::size_t i = 1; i < o->nav.size(); ++i) merge_nav(nav, read_rinex_nav(o->nav[i]));
    const EphemerisStore store(nav);
    const SinglePointPositioning spp(store, options);
    RinexObsReader reader = RinexObsReader::open(o->obs);

    std::string lines;
    std::map<std::string, std::size_t> no_solution;
    std::size_t epochs = 0, solved = 0, raim = 0, events = 0;
    Time first, last;
    std::optional<Eigen::Vector3d> start = reader.header().approx_position_ecef_m;
    ObsEpoch e;
    while (reader.next(e)) {
      if (!e.has_observations()) {
        ++events;
        continue;
      }
      ++epochs;
      const SppSolution s = spp.solve(reader.header(), e, start);
      if (!s.valid) {
        ++no_solution[s.status.substr(0, s.status.find(':'))];
        continue;
      }
      if (solved == 0) first = s.time;
      last = s.time;
      ++solved;
      raim += s.raim_excluded ? 1 : 0;
      start = s.position_ecef_m;
      lines += format_pos_line(s);
    }
    PosFileInfo info;
    info.inputs.push_back(o->obs);
    info.inputs.insert(info.inputs.end(), o->nav.begin(), o->nav.end());
    info.first = first;
    info.last = last;
    info.elevation_mask_deg = o->elevation_mask_deg;
    info.systems = systems.names;
    std::ofstream out(o->out, std::ios::binary);
    if (!out) throw InputError(o->out, 0, "cannot be written");
    out << format_pos_header(info) << lines;
    out.close();
    if (!out) throw InputError(o->out, 0, "write error");

    if (!o->quiet) {
      std::printf("%zu observation epochs: %zu solved (%zu with one satellite excluded by RAIM), %zu without a solution; "
                  "%zu event records; wrote %s\n",
                  epochs, solved, raim, epochs - solved, events, o->out.c_str());
      for (const auto& [reason, n] : no_solution) std::printf("  no solution: %zu %s\n", n, reason.c_str());
      const ReadReport* reports[] = {&reader.stats().report, &nav.report};
      for (const ReadReport* r : reports) {
        for (const auto& [reason, n] : r->rejected.reasons()) std::printf("  rejected: %zu %s\n", n.count, reason.c_str());
        for (const std::string& m : r->messages) std::printf("    %s\n", m.c_str());
      }
      if (reader.stats().truncated_last_epoch) std::printf("  the last epoch is truncated and was dropped\n");
    }
    return kExitOk;
  };
}

}  // namespace attcal::cli
