// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// report.html: the field check as one self-contained page (opens offline, nothing fetched), the
/// graphical twin of report.md.
///
/// Every number in its tables is rendered from summary.json as written (the element carries the
/// JSON pointer of its value, RFC 6901, in data-summary and the unit it is shown in, data-unit),
/// so the page and summary.json cannot disagree; the nominal accuracies, which summary.json does
/// not hold, come from the comparison. The figures are drawn in the browser by uPlot from the
/// per-epoch series, embedded as JSON in the page and reduced for display only
/// (display_series.hpp): statistics and histograms are computed from every epoch.
///
/// Content: the verdict and the correction to enter; the trial (antenna geometry, settings, data
/// spans); Tables 2 and 3 in the paper's DMS form; GNSS and sensor heading, pitch, roll over time
/// (the paper's Figures 5-7); the differences over time with the mean difference +-1 sigma of the
/// GNSS attitude; histograms of the differences; the GNSS precision over time; the track in
/// latitude and longitude coloured by the heading difference; latency with its cross-correlation
/// curve, mounting misalignment, correction uncertainty, the binned error diagnostics and what the
/// errors mean for soundings (issue 6); the accounting of every epoch and input line.
///
/// Times are GPST, drawn as clock time on the GPST calendar.

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "attcal/calibration/comparison.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/report/report_assets.hpp"
#include "attcal/time/time.hpp"

namespace attcal::report {

/// What one input covered: `count` items (records, samples) from `first` to `last`, each on its
/// own scale; count 0: nothing.
struct DataSpan {
  std::string what;  ///< "positions A1", "sensor"
  std::string file;
  std::size_t count = 0;
  Time first, last;  ///< of the items in file order (with count > 0)
};

/// Antenna 1's geodetic position at one compared epoch, degrees (WGS84); NaN where it had no
/// record.
struct TrackPoint {
  double lat_deg = std::numeric_limits<double>::quiet_NaN();
  double lon_deg = std::numeric_limits<double>::quiet_NaN();
};

struct HtmlReportInput {
  const io::Survey& survey;
  const nlohmann::json& summary;  ///< summary.json of the run, as written
  const calibration::Comparison& comparison;
  const DataSpan& epochs;                                     ///< every GNSS epoch
  const calibration::GnssSeries& solved;                      ///< the solved GNSS epochs, time order
  std::span<const Eigen::Vector3d> solved_sd_rad;             ///< their sd of heading, pitch, roll, radians
  calibration::Differences differences;  ///< every compared epoch, time order
  std::span<const TrackPoint> track;                          ///< one per difference
  std::span<const DataSpan> spans;
};

/// The page. Throws std::invalid_argument when track and differences differ in length.
std::string report_html(const HtmlReportInput& in, const ReportAssets& assets);

}  // namespace attcal::report
