// SPDX-License-Identifier: MIT
// report.html of a simulated trial, read back as text: one self-contained page whose embedded
// data is the run's summary.json, whose every value element names a summary.json number that
// exists, and which text from the inputs (file names) cannot break out of. The page in a browser
// is tested by tests/browser.
#include "attcal/report/html_report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "attcal/core/error.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/trial/outputs.hpp"
#include "attcal/trial/trial_run.hpp"
#include "attcal/trial/trial_stream.hpp"

namespace attcal {
namespace {

namespace fs = std::filesystem;

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A time as the page's span table writes it.
std::string html_time(const Time& t) {
  std::string iso = format_iso(t, 3);
  iso[10] = ' ';
  return iso + " GPST";
}

class HtmlReport : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("attcal-html-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    // A folder name that would end the page's scripts and open markup if it were not escaped.
    trial_dir_ = root_ / "trial </script><b>&";
    assets_dir_ = root_ / "assets";
    fs::create_directories(assets_dir_);
    write(assets_dir_ / "uPlot.iife.min.js", "var uPlot = {};");
    write(assets_dir_ / "uPlot.min.css", ".u-legend {}");
    write(assets_dir_ / "uPlot.LICENSE", "The MIT License (MIT)\n");
    write(assets_dir_ / "report.js", "window.reportScript = true;");
    write(assets_dir_ / "report.css", "body {}");
    sim::Scenario s;
    s.trial.seed = 3;
    s.trial.duration_s = 120.0;
    sim::simulate(s, trial_dir_.string());
    survey_ = io::read_survey((trial_dir_ / "survey.toml").string());
    run_ = trial::run_trial(survey_);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path root_, trial_dir_, assets_dir_;
  io::Survey survey_;
  trial::TrialRun run_;
};

TEST_F(HtmlReport, OnePageWhoseDataIsTheSummary) {
  const std::string page = trial::trial_report_html(run_, survey_, report::read_report_assets(assets_dir_.string()));
  // The data, uPlot and the page script: three scripts, each closed once, whatever the file names.
  EXPECT_EQ(occurrences(page, "</script>"), 3u);
  EXPECT_EQ(occurrences(page, "<b>"), 0u);
  EXPECT_GT(occurrences(page, "trial &lt;/script&gt;&lt;b&gt;&amp;"), 0u);
  EXPECT_EQ(occurrences(page, "var uPlot = {};"), 1u);
  EXPECT_EQ(occurrences(page, "window.reportScript = true;"), 1u);
  EXPECT_EQ(occurrences(page, "The MIT License (MIT)"), 1u);
  // Nothing loads from elsewhere.
  EXPECT_EQ(occurrences(page, "src=\""), 0u);
  EXPECT_EQ(occurrences(page, "http://") + occurrences(page, "https://"), 0u);

  const std::string open = "<script type=\"application/json\" id=\"attcal-data\">";
  const std::size_t begin = page.find(open) + open.size();
  const std::size_t end = page.find("</script>", begin);
  ASSERT_NE(begin, std::string::npos);
  const nlohmann::json data = nlohmann::json::parse(page.substr(begin, end - begin));
  const nlohmann::json summary = trial::trial_summary(run_);
  EXPECT_EQ(data["summary"], summary);
  EXPECT_EQ(data["differences"]["epochs"], run_.differences().size());
  EXPECT_FALSE(data["differences"]["reduced"].get<bool>());  // 120 epochs: all drawn
  EXPECT_GE(data["differences"]["x"].size(), run_.differences().size());

  // Every value element names a number of summary.json.
  const std::regex cell("data-summary=\"([^\"]+)\" data-unit=\"([a-z0-9]+)\"");
  std::size_t cells = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), cell); it != std::sregex_iterator(); ++it) {
    const std::string ptr = (*it)[1];
    EXPECT_TRUE(summary.contains(nlohmann::json::json_pointer(ptr))) << ptr;
    ++cells;
  }
  EXPECT_GT(cells, 150u);
  for (const char* id : {"attitude-heading", "attitude-pitch", "attitude-roll", "difference-heading", "difference-pitch",
                         "difference-roll", "histogram-heading", "histogram-pitch", "histogram-roll", "precision", "track",
                         "cross-correlation", "bins-heading", "bins-turn_rate", "bins-speed", "bins-roll", "bins-pitch"}) {
    EXPECT_EQ(occurrences(page, std::string("id=\"chart-") + id + "\""), 1u) << id;
  }
}

nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"attcal-data\">";
  const std::size_t begin = page.find(open) + open.size();
  return nlohmann::json::parse(page.substr(begin, page.find("</script>", begin) - begin));
}

TEST_F(HtmlReport, AStreamedRunDrawsTheSameTrack) {
  // The streamed run keeps the position logs without their records, and antenna 1's track and
  // each log's span as it reads them: the page must draw exactly the whole-file run's track.
  const report::ReportAssets assets = report::read_report_assets(assets_dir_.string());
  const std::string streamed = trial::trial_report_html(trial::stream_trial(survey_), survey_, assets);
  const nlohmann::json whole = page_data(trial::trial_report_html(run_, survey_, assets))["track"];
  const nlohmann::json track = page_data(streamed)["track"];
  EXPECT_EQ(track, whole);
  EXPECT_EQ(track["lat"].size(), run_.differences().size());
  for (const nlohmann::json& v : track["lat"]) EXPECT_TRUE(v.is_number());
  // Antenna 1's span is shown, from what the stream kept.
  EXPECT_NE(streamed.find(html_time(run_.attitude.positions.front().records.front().time)), std::string::npos);
}

TEST_F(HtmlReport, WrittenBesideTheOtherOutputs) {
  const fs::path out = root_ / "out";
  trial::write_trial_outputs(run_, survey_, out.string(), report::read_report_assets(assets_dir_.string()));
  for (const char* f : {"attitude.csv", "comparison.csv", "summary.json", "report.md", "report.html"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
}

TEST_F(HtmlReport, AssetsThatCannotBeEmbeddedAreRefused) {
  write(assets_dir_ / "report.js", "const s = '</SCRIPT>';");
  try {
    report::read_report_assets(assets_dir_.string());
    FAIL() << "accepted a script that ends its element";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (assets_dir_ / "report.js").string());
  }
  write(assets_dir_ / "report.js", "window.reportScript = true;");
  write(assets_dir_ / "uPlot.LICENSE", "a comment ends at -->");
  try {
    report::read_report_assets(assets_dir_.string());
    FAIL() << "accepted a licence that ends its comment";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (assets_dir_ / "uPlot.LICENSE").string());
  }
  fs::remove(assets_dir_ / "uPlot.min.css");
  try {
    report::read_report_assets(assets_dir_.string());
    FAIL() << "accepted a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (assets_dir_ / "uPlot.min.css").string());
  }
}

}  // namespace
}  // namespace attcal
