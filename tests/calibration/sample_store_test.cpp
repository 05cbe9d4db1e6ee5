// SPDX-License-Identifier: MIT
// The sensor's samples kept for the diagnostics (sample_store.hpp): a window over a spilled
// store gives back every sample as it was appended (from the file and from the samples not yet
// written), whatever the read chunk and however far behind the walk releases, on two threads at
// once; the re-alignments over a spilled store are those over the same samples in memory; the
// temporary file is never seen in its folder, and a folder that cannot take it is named.

#include "attcal/calibration/sample_store.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/core/error.hpp"

namespace attcal::calibration {
namespace {

namespace fs = std::filesystem;

// A folder of its own under the system's temporary folder, empty.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("attcal_sample_store_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Sample i: a stamp 30 ms apart and angles that tell every sample from every other, bit for bit.
SensorAngles sample(std::size_t i) {
  const double x = static_cast<double>(i);
  return {static_cast<std::int64_t>(i) * 30'000'000, 1e-3 * x, std::sin(x), -x};
}

bool same(const SensorAngles& a, const SensorAngles& b) {
  return a.ns == b.ns && a.heading_rad == b.heading_rad && a.pitch_rad == b.pitch_rad && a.roll_rad == b.roll_rad;
}

// 2.5 write chunks: samples in the file and samples not yet written.
constexpr std::size_t kSamples = 8192 * 2 + 4096 + 17;

SampleStore spilled(std::size_t n, const fs::path& folder) {
  SampleStore store = SampleStore::spilled_to(folder);
  for (std::size_t i = 0; i < n; ++i) store.push_back(sample(i));
  return store;
}

TEST(SampleStore, AWindowGivesEverySampleAsAppendedWhateverItsChunkAndLag) {
  const fs::path folder = fresh_folder("window");
  const SampleStore store = spilled(kSamples, folder);
  ASSERT_TRUE(store.spilled());
  ASSERT_EQ(store.size(), kSamples);
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{8192}, std::size_t{100000}}) {
    for (const std::size_t lag : {std::size_t{0}, std::size_t{3}, std::size_t{5000}}) {
      SampleWindow window(store, chunk);
      ASSERT_EQ(window.size(), kSamples);
      for (std::size_t i = 0; i < kSamples; ++i) {
        ASSERT_TRUE(same(window[i], sample(i))) << "chunk " << chunk << " lag " << lag << " sample " << i;
        // A sample the walk has not released is still there, read again after a later one.
        if (i >= lag) {
          ASSERT_TRUE(same(window[i - lag], sample(i - lag))) << "chunk " << chunk << " lag " << lag << " sample " << i;
          window.release_before(i - lag);
        }
      }
    }
  }
}

TEST(SampleStore, WindowsOnTwoThreadsReadTheSameSamples) {
  const SampleStore store = spilled(kSamples, fresh_folder("threads"));
  bool ok[2] = {true, true};
  const auto walk = [&store](bool& ok_out) {
    SampleWindow window(store, 1000);
    for (std::size_t i = 0; i < kSamples; ++i) {
      ok_out = ok_out && same(window[i], sample(i));
      window.release_before(i);
    }
  };
  std::thread other(walk, std::ref(ok[1]));
  walk(ok[0]);
  other.join();
  EXPECT_TRUE(ok[0]);
  EXPECT_TRUE(ok[1]);
}

TEST(SampleStore, InMemoryIsReadInPlace) {
  std::vector<SensorAngles> samples;
  for (std::size_t i = 0; i < 100; ++i) samples.push_back(sample(i));
  const SensorAngles* data = samples.data();
  const SampleStore store(std::move(samples));
  EXPECT_FALSE(store.spilled());
  SampleWindow window(store);
  ASSERT_EQ(window.size(), 100u);
  EXPECT_EQ(&window[0], data);
  EXPECT_TRUE(same(window[99], sample(99)));
}

TEST(SampleStore, TheTemporaryFileIsNeverInItsFolder) {
  const fs::path folder = fresh_folder("unlinked");
  {
    const SampleStore store = spilled(kSamples, folder);
    EXPECT_TRUE(fs::is_empty(folder));
    SampleWindow window(store);
    EXPECT_TRUE(same(window[kSamples - 1], sample(kSamples - 1)));
  }
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(SampleStore, AFolderThatCannotTakeTheFileIsNamed) {
  const fs::path missing = fresh_folder("missing") / "no such folder";
  try {
    (void)SampleStore::spilled_to(missing);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_NE(e.message().find("cannot create a temporary file for the sensor's samples"), std::string::npos)
        << e.message();
  }
}

TEST(SampleStore, TheReAlignmentsOfASpilledStoreAreThoseInMemory) {
  // An irregular log: samples repeated and out of order (which the cursor passes over, reading
  // ahead of the sample it keeps), a gap over max_gap_s, and epochs at 10 Hz between and on them.
  std::vector<SensorAngles> samples;
  for (std::size_t i = 0; i < kSamples; ++i) {
    SensorAngles s = sample(i);
    s.heading_rad = 0.5 + 0.3 * std::sin(1e-3 * static_cast<double>(i));
    s.roll_rad = 0.1 * std::cos(0.07 * static_cast<double>(i));
    if (i > 9000 && i < 9020) continue;  // a 0.6 s gap
    samples.push_back(s);
    if (i % 97 == 0) samples.push_back(s);
    if (i > 0 && i % 211 == 0) samples.push_back(samples[samples.size() - 5]);  // an earlier sample again
  }
  const SampleStore memory(samples);
  SampleStore file = SampleStore::spilled_to(fresh_folder("realign"));
  for (const SensorAngles& s : samples) file.push_back(s);
  GnssSeries series;
  for (std::int64_t ns = -50'000'000; ns < static_cast<std::int64_t>(kSamples) * 30'000'000 + 1'000'000'000;
       ns += 100'000'000) {
    series.time.emplace_back(ns, TimeScale::gpst);
    series.attitude.push_back({0.5, 0.01, -0.02});
  }
  series.time.emplace_back(std::int64_t{30'000'000} * 4000, TimeScale::gpst);  // back in time
  series.attitude.push_back({0.5, 0.01, -0.02});
  for (const double latency_s : {0.0, 0.0123, -1.7}) {
    const AlignOptions options{0.2, latency_s};
    const std::vector<std::optional<AlignedSample>> a = aligned_at(series.time, memory, options);
    const std::vector<std::optional<AlignedSample>> b = aligned_at(series.time, file, options);
    ASSERT_EQ(a.size(), b.size());
    std::size_t aligned = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].has_value(), b[k].has_value()) << k;
      if (!a[k]) continue;
      ++aligned;
      EXPECT_EQ(a[k]->heading_rad, b[k]->heading_rad) << k;
      EXPECT_EQ(a[k]->pitch_rad, b[k]->pitch_rad) << k;
      EXPECT_EQ(a[k]->roll_rad, b[k]->roll_rad) << k;
    }
    EXPECT_GT(aligned, a.size() * 9 / 10);
    const std::vector<Eigen::Vector3d> da = aligned_differences(series, memory, options);
    const std::vector<Eigen::Vector3d> db = aligned_differences(series, file, options);
    for (std::size_t k = 0; k < da.size(); ++k) {
      for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(da[k][i] == db[k][i] || (std::isnan(da[k][i]) && std::isnan(db[k][i]))) << k;
      }
    }
  }
}

}  // namespace
}  // namespace attcal::calibration
