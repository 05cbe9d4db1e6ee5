// SPDX-License-Identifier: MIT
// The comparison with another attitude source on the real ships' logs of
// ../shared/data/sensor-real/ (surveys/*.toml.in): attcal's offsets, standard deviations and lag
// against an independent computation written here — its own reading of the lines, plain linear
// interpolation of the sensor at the reference's stamps, and a brute-force scan of the lag —
// and every line of both files accounted for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "attcal/io/survey.hpp"
#include "attcal/trial/reference_outputs.hpp"
#include "attcal/trial/reference_run.hpp"

namespace attcal::trial {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The tolerances: offsets (and their spread) within 0.005 deg, lags within 0.05 s.
constexpr double kOffsetTolDeg = 0.005;
constexpr double kLagTolS = 0.05;

// ---- An independent reading of the OpenRVDAS lines: "<ISO 8601 UTC>Z $SENTENCE*hh" --------

struct Sample {
  double t = 0.0;                   // seconds since 2000-01-01T00:00:00 UTC (logger stamp)
  double angle[3] = {kNaN, kNaN, kNaN};  // heading, pitch, roll, degrees
};

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long days_from_civil(long y, long m, long d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

double tag_seconds(const std::string& tag) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0.0;
  EXPECT_EQ(std::sscanf(tag.c_str(), "%d-%d-%dT%d:%d:%lfZ", &y, &mo, &d, &h, &mi, &s), 6) << tag;
  return static_cast<double>(days_from_civil(y, mo, d) - days_from_civil(2000, 1, 1)) * 86400.0 + h * 3600.0 +
         mi * 60.0 + s;
}

std::vector<std::string> fields_of(const std::string& sentence) {
  std::vector<std::string> f;
  const std::string body = sentence.substr(0, sentence.find('*'));
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = body.find(',', start);
    f.push_back(body.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return f;
}

enum class Kind { seapath, gyro };  // a Seapath's $PSXN,23 or a gyrocompass's $--HDT

struct LineCounts {
  std::size_t lines = 0;
  std::size_t taken = 0;         // the sentences compared ($PSXN,23; a gyro's $--HDT)
  std::size_t quality = 0;       // $PSXN,20
  std::size_t heading_only = 0;  // a Seapath's $--HDT
  std::size_t other = 0;         // everything else
};

std::vector<Sample> read_log(const std::string& path, Kind kind, LineCounts& n) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<Sample> out;
  std::string line;
  while (std::getline(in, line)) {
    ++n.lines;
    const std::size_t space = line.find(' ');
    const std::string sentence = line.substr(space + 1);
    const std::vector<std::string> f = fields_of(sentence);
    const bool hdt = f[0].size() == 6 && f[0].substr(3) == "HDT";
    Sample s;
    s.t = tag_seconds(line.substr(0, space));
    if (kind == Kind::seapath && f[0] == "$PSXN" && f[1] == "23") {
      s.angle[2] = std::stod(f[2]);  // roll, port up = starboard down
      s.angle[1] = std::stod(f[3]);  // pitch, bow up
      s.angle[0] = std::stod(f[4]);  // heading
      out.push_back(s);
      ++n.taken;
    } else if (kind == Kind::seapath && f[0] == "$PSXN" && f[1] == "20") {
      ++n.quality;
    } else if (hdt && kind == Kind::seapath) {
      ++n.heading_only;
    } else if (hdt) {
      s.angle[0] = std::stod(f[1]);
      out.push_back(s);
      ++n.taken;
    } else {
      ++n.other;
    }
  }
  return out;
}

double wrap180(double d) {
  d = std::fmod(d + 180.0, 360.0);
  if (d < 0.0) d += 360.0;
  return d - 180.0;
}

// The sensor's angle a at time t: linear between the two consecutive samples around t when they
// are at most max_gap apart (heading the short way round); a sample at t itself is taken as is.
double interpolate(const std::vector<Sample>& s, double t, int a, double max_gap) {
  const auto after = std::upper_bound(s.begin(), s.end(), t, [](double x, const Sample& y) { return x < y.t; });
  if (after != s.begin() && (after - 1)->t == t) return (after - 1)->angle[a];
  if (after == s.begin() || after == s.end()) return kNaN;
  const Sample& p = *(after - 1);
  const Sample& q = *after;
  if (q.t - p.t > max_gap) return kNaN;
  const double f = (t - p.t) / (q.t - p.t);
  if (a != 0) return p.angle[a] + f * (q.angle[a] - p.angle[a]);
  const double h = p.angle[0] + f * wrap180(q.angle[0] - p.angle[0]);
  return std::fmod(h + 360.0, 360.0);
}

struct Stats {
  std::size_t n = 0;
  double mean = kNaN, std = kNaN, min = kNaN, max = kNaN;
};

// sensor - reference for angle a, the sensor's samples placed at their stamp - lag.
Stats difference_stats(const std::vector<Sample>& sensor, const std::vector<Sample>& reference, int a, double lag,
                       double max_gap) {
  std::vector<double> d;
  for (const Sample& r : reference) {
    const double s = interpolate(sensor, r.t + lag, a, max_gap);
    if (std::isnan(s) || std::isnan(r.angle[a])) continue;
    d.push_back(a == 0 ? wrap180(s - r.angle[a]) : s - r.angle[a]);
  }
  Stats st;
  st.n = d.size();
  if (d.empty()) return st;
  double sum = 0.0;
  for (double x : d) sum += x;
  st.mean = sum / static_cast<double>(d.size());
  double ss = 0.0;
  for (double x : d) ss += (x - st.mean) * (x - st.mean);
  st.std = std::sqrt(ss / static_cast<double>(d.size()));  // population, as attcal reports
  st.min = *std::min_element(d.begin(), d.end());
  st.max = *std::max_element(d.begin(), d.end());
  return st;
}

// The lag minimising the pooled spread sum_a var_a(lag) / var_a(0) on a 1 ms grid over [-2, 2] s,
// refined by a parabola through the best three points.
double scan_lag(const std::vector<Sample>& sensor, const std::vector<Sample>& reference, const std::vector<int>& angles,
                double max_gap) {
  std::vector<double> var0;
  for (int a : angles) var0.push_back(std::pow(difference_stats(sensor, reference, a, 0.0, max_gap).std, 2));
  const double step = 0.001;
  std::vector<double> cost;
  for (int i = -2000; i <= 2000; ++i) {
    double c = 0.0;
    for (std::size_t k = 0; k < angles.size(); ++k) {
      c += std::pow(difference_stats(sensor, reference, angles[k], i * step, max_gap).std, 2) / var0[k];
    }
    cost.push_back(c);
  }
  const auto best = static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  double lag = (static_cast<double>(best) - 2000.0) * step;
  if (best > 0 && best + 1 < cost.size()) {
    const double y0 = cost[best - 1], y1 = cost[best], y2 = cost[best + 1];
    lag += 0.5 * step * (y0 - y2) / (y0 - 2.0 * y1 + y2);
  }
  return lag;
}

// ---- The pairs -------------------------------------------------------------------------------

struct Pair {
  const char* survey;  // surveys/<name>.toml
  Kind sensor, reference;
  std::vector<int> angles;  // compared: 0 heading, 1 pitch, 2 roll
};

std::ostream& operator<<(std::ostream& o, const Pair& p) { return o << p.survey; }

void expect_lines(const nlohmann::json& j, const LineCounts& n, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(j["read"].get<std::size_t>(), n.lines);
  EXPECT_EQ(j["used"].get<std::size_t>(), n.taken + n.quality);
  std::size_t rejected = 0;
  for (const auto& [reason, count] : j["rejected"].items()) rejected += count.get<std::size_t>();
  EXPECT_EQ(j["used"].get<std::size_t>() + rejected, n.lines);
  EXPECT_EQ(j["rejected"].value("not an attitude sentence", std::size_t{0}), n.other);
  EXPECT_EQ(j["rejected"].value(std::string(kHeadingOnlyBesideFull), std::size_t{0}), n.heading_only);
}

class RealPair : public ::testing::TestWithParam<Pair> {};

TEST_P(RealPair, MatchesAnIndependentComputation) {
  const Pair& p = GetParam();
  const io::Survey survey = io::read_survey(std::string(ATTCAL_REFERENCE_SURVEYS) + "/" + p.survey + ".toml");
  ASSERT_TRUE(survey.reference && survey.sensor);
  const ReferenceRun run = run_reference(survey);
  const nlohmann::json summary = reference_summary(run);

  LineCounts sensor_lines, reference_lines;
  const std::vector<Sample> sensor = read_log(survey.sensor->file, p.sensor, sensor_lines);
  const std::vector<Sample> reference = read_log(survey.reference->source.file, p.reference, reference_lines);
  const double max_gap = survey.sensor->max_gap_s;

  // Every line of both files.
  expect_lines(summary["sensor_lines"], sensor_lines, "sensor");
  expect_lines(summary["reference_lines"], reference_lines, "reference");
  EXPECT_EQ(summary["epochs"]["reference"].get<std::size_t>(), reference_lines.taken);
  std::size_t unaligned = 0;
  for (const auto& [reason, count] : summary["epochs"]["rejected"].items()) unaligned += count.get<std::size_t>();
  EXPECT_EQ(summary["epochs"]["compared"].get<std::size_t>() + unaligned, reference_lines.taken);

  // The angles both carry, and only those.
  std::vector<std::string> names;
  for (int a : p.angles) names.push_back(a == 0 ? "heading" : a == 1 ? "pitch" : "roll");
  EXPECT_EQ(summary["angles"]["compared"].get<std::vector<std::string>>(), names);

  for (std::size_t k = 0; k < p.angles.size(); ++k) {
    const int a = p.angles[k];
    const Stats s = difference_stats(sensor, reference, a, 0.0, max_gap);
    const nlohmann::json& j = summary["sensor_minus_reference_arcsec"][names[k]];
    SCOPED_TRACE(j.dump());
    EXPECT_EQ(j["n"].get<std::size_t>(), s.n);
    EXPECT_NEAR(j["mean"].get<double>() / 3600.0, s.mean, kOffsetTolDeg);
    EXPECT_NEAR(j["std"].get<double>() / 3600.0, s.std, kOffsetTolDeg);
    EXPECT_NEAR(j["min"].get<double>() / 3600.0, s.min, kOffsetTolDeg);
    EXPECT_NEAR(j["max"].get<double>() / 3600.0, s.max, kOffsetTolDeg);
    EXPECT_NEAR(j["rmse"].get<double>() / 3600.0, std::hypot(s.mean, s.std), kOffsetTolDeg);
    EXPECT_EQ(summary["epochs"]["compared"].get<std::size_t>(), s.n);
    std::printf("%s %s: n %zu, mean %+.4f deg (independent %+.4f), std %.4f deg (independent %.4f)\n", p.survey,
                names[k].c_str(), s.n, j["mean"].get<double>() / 3600.0, s.mean,
                j["std"].get<double>() / 3600.0, s.std);
  }
  for (int a = 0; a < 3; ++a) {
    if (std::find(p.angles.begin(), p.angles.end(), a) != p.angles.end()) continue;
    const char* name = a == 0 ? "heading" : a == 1 ? "pitch" : "roll";
    EXPECT_EQ(summary["sensor_minus_reference_arcsec"][name]["n"].get<std::size_t>(), 0u) << name;
    EXPECT_FALSE(summary["angles"]["not_compared"][name].get<std::string>().empty()) << name;
  }

  // The lag: attcal's least squares on the reference's rates against the scan.
  ASSERT_TRUE(summary["diagnostics"]["latency"]["ok"].get<bool>()) << summary["diagnostics"]["latency"].dump();
  const double lag = scan_lag(sensor, reference, p.angles, max_gap);
  const double estimate = summary["latency_s"]["estimate"].get<double>();
  EXPECT_NEAR(estimate, lag, kLagTolS);
  std::printf("%s: lag %+.4f s (independent scan %+.4f s), sd %.4f s\n", p.survey, estimate, lag,
              summary["latency_s"]["sd"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(
    Ships, RealPair,
    ::testing::Values(Pair{"nbp1406_s200_vs_s330", Kind::seapath, Kind::seapath, {0, 1, 2}},
                      Pair{"nbp1406_gyro_vs_s200", Kind::gyro, Kind::seapath, {0}},
                      Pair{"nbp1406_gyro_vs_s330", Kind::gyro, Kind::seapath, {0}},
                      Pair{"skq_gyro1_vs_seapath", Kind::gyro, Kind::seapath, {0}},
                      Pair{"skq_gyro2_vs_seapath", Kind::gyro, Kind::seapath, {0}},
                      Pair{"skq_gyro2_vs_gyro1", Kind::gyro, Kind::gyro, {0}}),
    [](const ::testing::TestParamInfo<Pair>& pair) { return std::string(pair.param.survey); });

// Time sources that lie are reported with the run: the Trimble's 1024-week-early dates on the
// Palmer, the C-Nav's midnight ZDA with the day before on the Sikuliaq.
TEST(RealPairClocks, LyingReceiversAreReportedNotTrusted) {
  const ReferenceRun palmer = run_reference(io::read_survey(std::string(ATTCAL_REFERENCE_SURVEYS) + "/nbp1406_s200_vs_s330.toml"));
  const nlohmann::json p = reference_summary(palmer)["clocks"];
  ASSERT_EQ(p.size(), 4u);  // seap, s330, PCOD, gp02
  EXPECT_TRUE(p[0]["trusted"].get<bool>());
  EXPECT_TRUE(p[1]["trusted"].get<bool>());
  EXPECT_FALSE(p[2]["trusted"].get<bool>());
  EXPECT_EQ(p[2]["untrusted"]["ZDA: 1024 weeks early (GPS week-number rollover)"]["count"].get<int>(), 1000);
  EXPECT_EQ(p[2]["untrusted"]["RMC: 1024 weeks early (GPS week-number rollover)"]["count"].get<int>(), 1000);
  EXPECT_TRUE(p[3]["trusted"].get<bool>());
  EXPECT_EQ(p[3]["sentences"]["ZDA"]["consistent"].get<int>(), 1667);

  const ReferenceRun sikuliaq = run_reference(io::read_survey(std::string(ATTCAL_REFERENCE_SURVEYS) + "/skq_gyro1_vs_seapath.toml"));
  const nlohmann::json s = reference_summary(sikuliaq)["clocks"];
  ASSERT_EQ(s.size(), 3u);  // gyro 1 (no ZDA), Seapath, C-Nav
  EXPECT_TRUE(s[0]["sentences"].empty());
  EXPECT_TRUE(s[1]["trusted"].get<bool>());
  ASSERT_FALSE(s[2]["trusted"].get<bool>());
  const nlohmann::json& midnight = s[2]["untrusted"]["ZDA: date 1 day early"];
  EXPECT_EQ(midnight["count"].get<int>(), 1);
  EXPECT_EQ(midnight["first"], nlohmann::json::array({5}));  // 2018-12-06T00:00:00.2698Z $GNZDA,000000.00,05,12,2018,...
  EXPECT_EQ(s[2]["untrusted"].size(), 1u);
}

}  // namespace
}  // namespace attcal::trial
