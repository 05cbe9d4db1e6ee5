// SPDX-License-Identifier: MIT
#include "attcal/sim/simulate.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/sim/antenna_errors.hpp"
#include "attcal/sim/pos_writer.hpp"
#include "attcal/sim/random.hpp"
#include "attcal/sim/rinex_output.hpp"
#include "attcal/sim/sensor_model.hpp"
#include "attcal/sim/sensor_writer.hpp"
#include "attcal/sim/survey_writer.hpp"
#include "attcal/sim/truth.hpp"
#include "attcal/sim/truth_writer.hpp"

namespace attcal::sim {
namespace {

namespace fs = std::filesystem;

/// A file of the output folder, written through; errors become InputError naming the file.
class OutputFile {
 public:
  OutputFile(const fs::path& dir, const std::string& relative, SimulationSummary& summary)
      : path_((dir / relative).string()) {
    stream_.open(path_, std::ios::binary | std::ios::trunc);
    if (!stream_) throw InputError(path_, 0, fmt_errno("cannot open for writing"));
    summary.files.push_back(relative);
  }
  void write(const std::string& text) { stream_ << text; }
  void close() {
    stream_.close();
    if (!stream_) throw InputError(path_, 0, fmt_errno("cannot write"));
  }

 private:
  static std::string fmt_errno(const char* what) { return std::string(what) + ": " + std::strerror(errno); }
  std::string path_;
  std::ofstream stream_;
};

/// Satellites in view, a slow deterministic swing between 8 and 14 (the paper saw 7-15).
int satellites(double t_s, std::size_t antenna) {
  const double swing = 3.0 * std::sin(2.0 * kPi * t_s / 1800.0 + 0.9 * static_cast<double>(antenna));
  return 11 + static_cast<int>(std::lround(swing));
}

std::vector<AntennaOutcome> antenna_outcomes(const Scenario& sc) {
  Random rng(sc.trial.seed, stream_id(Stream::survey_error));
  std::vector<AntennaOutcome> out;
  for (std::size_t i = 0; i < sc.antennas.antennas.size(); ++i) {
    const AntennaSpec& spec = sc.antennas.antennas[i];
    AntennaOutcome a;
    a.name = spec.name;
    a.file = sc.rinex.enabled ? "rinex/" + spec.name + ".obs" : "gnss/" + spec.name + ".pos";
    a.true_xyz_m = spec.xyz_m;
    const double ex = rng.normal(), ey = rng.normal(), ez = rng.normal();
    const bool perturb = sc.antennas.survey_error && i > 0;
    a.survey_xyz_m = spec.xyz_m;
    if (perturb) a.survey_xyz_m += sc.antennas.sigma_m * Eigen::Vector3d(ex, ey, ez);
    out.push_back(a);
  }
  return out;
}

/// [rinex]: the RINEX files (rinex_output.hpp) and truth.csv, whose Q columns are 1 where the
/// antenna's file has the epoch and 0 where not.
void write_rinex(const Scenario& sc, TruthGenerator& truth, const fs::path& dir, SimulationSummary& summary) {
  const Timeline& tl = truth.timeline();
  RinexOutput rinex(sc, tl, dir, summary);
  OutputFile csv(dir, "truth.csv", summary);
  csv.write(truth_csv_header(sc.antennas.antennas));
  for (std::size_t k = 0; k < tl.gnss_epoch_count(); ++k) {
    const EpochTruth t = truth.epoch(k);
    csv.write(format_truth_row(t, rinex.write_epoch(k)));
  }
  rinex.finish();
  csv.close();
}

void write_gnss(const Scenario& sc, TruthGenerator& truth, const fs::path& dir, SimulationSummary& summary) {
  const Timeline& tl = truth.timeline();
  const std::size_t n = sc.antennas.antennas.size();
  std::vector<std::unique_ptr<OutputFile>> pos;
  for (const AntennaOutcome& a : summary.antennas) {
    pos.push_back(std::make_unique<OutputFile>(dir, a.file, summary));
    pos.back()->write(format_pos_header({a.name, sc.trial.seed, summary.first_epoch_gpst, summary.last_epoch_gpst}));
  }
  OutputFile csv(dir, "truth.csv", summary);
  csv.write(truth_csv_header(sc.antennas.antennas));
  GnssErrorModel errors(sc.gnss_errors, n, tl.gnss_interval_s(), sc.trial.seed);
  std::vector<int> quality(n);
  for (std::size_t k = 0; k < tl.gnss_epoch_count(); ++k) {
    const EpochTruth t = truth.epoch(k);
    const std::vector<AntennaEpochError> e = errors.next_epoch();
    for (std::size_t i = 0; i < n; ++i) {
      AntennaOutcome& a = summary.antennas[i];
      if (e[i].missing) {
        quality[i] = 0;
        ++a.missing;
        continue;
      }
      const Eigen::Vector3d x = t.antenna_ecef_m.col(static_cast<Eigen::Index>(i));
      const geodesy::Geodetic g = geodesy::geodetic_from_ecef(x);
      const Eigen::Vector3d measured = x + geodesy::enu_from_ecef(g.lat_rad, g.lon_rad).transpose() * e[i].enu_m;
      pos[i]->write(format_pos_record({t.time_gpst, geodesy::geodetic_from_ecef(measured), e[i].quality,
                                       satellites(t.t_s, i), e[i].reported_cov_enu_m2, 0.0, e[i].ratio}));
      quality[i] = e[i].quality;
      ++a.written;
      ++(e[i].quality == 1 ? a.fixed : a.float_epochs);
    }
    csv.write(format_truth_row(t, quality));
  }
  for (auto& f : pos) f->close();
  csv.close();
}

bool in_dropout(const std::vector<Dropout>& gaps, double t_s) {
  for (const Dropout& d : gaps) {
    if (t_s >= d.start_s && t_s < d.end_s) return true;
  }
  return false;
}

void write_sensor(const Scenario& sc, const TruthGenerator& truth, const fs::path& dir, SimulationSummary& summary) {
  const Timeline& tl = truth.timeline();
  SensorOutcome& o = summary.sensor;
  o.file = sensor_file_name(sc.sensor.format);
  o.dropouts = draw_dropouts(sc.sensor, tl.duration_s(), sc.trial.seed);
  const SensorModel model(sc.sensor);
  Random noise(sc.trial.seed, stream_id(Stream::sensor_noise));
  Random damage(sc.trial.seed, stream_id(Stream::sensor_corruption));
  OutputFile file(dir, o.file, summary);
  if (const std::string header = sensor_file_header(sc.sensor); !header.empty()) file.write(header + "\n");
  o.stamps = tl.sensor_stamp_count();
  for (std::size_t j = 0; j < o.stamps; ++j) {
    const double t_s = tl.sensor_offset_s(j);
    const attitude::MarineAttitude reading = model.reading(truth.trajectory().attitude(t_s - model.latency_s()), noise);
    if (in_dropout(o.dropouts, t_s)) {
      ++o.in_dropouts;
      continue;
    }
    SensorLine line = format_sensor_line(sc.sensor, tl.sensor_stamp(j), reading);
    if (damage.bernoulli(sc.sensor.corrupted_fraction)) {
      const LineCorruption kind = corruption_kind(sc.sensor.format, damage.uniform());
      corrupt_line(line, sc.sensor.format, kind, damage);
      ++(kind == LineCorruption::bad_checksum ? o.bad_checksum : kind == LineCorruption::garbled ? o.garbled : o.truncated);
    }
    file.write(line.text() + "\n");
    ++o.written;
  }
  file.close();
}

}  // namespace

SimulationSummary simulate(const Scenario& scenario, const std::string& out_dir) {
  std::string why;
  if (!scenario.IsValid(&why)) throw InputError(why);
  const fs::path dir(out_dir);
  std::error_code ec;
  for (const char* sub : {scenario.rinex.enabled ? "rinex" : "gnss", "mru"}) {
    fs::create_directories(dir / sub, ec);
    if (ec) throw InputError((dir / sub).string(), 0, "cannot create folder: " + ec.message());
  }
  TruthGenerator truth(scenario);
  const Timeline& tl = truth.timeline();
  SimulationSummary summary;
  summary.gnss_epochs = tl.gnss_epoch_count();
  summary.first_epoch_gpst = tl.gnss_time(0);
  summary.last_epoch_gpst = tl.gnss_time(tl.gnss_epoch_count() - 1);
  summary.gpst_minus_utc_s = tl.gpst_minus_utc_s();
  summary.antennas = antenna_outcomes(scenario);

  OutputFile survey(dir, "survey.toml", summary);
  survey.write(format_survey(scenario, summary.antennas, sensor_file_name(scenario.sensor.format)));
  survey.close();
  if (scenario.rinex.enabled) {
    write_rinex(scenario, truth, dir, summary);
  } else {
    write_gnss(scenario, truth, dir, summary);
  }
  write_sensor(scenario, truth, dir, summary);
  OutputFile json(dir, "truth.json", summary);  // lists itself in summary.files before the write
  json.write(format_truth_json(scenario, tl, summary));
  json.close();
  return summary;
}

}  // namespace attcal::sim
