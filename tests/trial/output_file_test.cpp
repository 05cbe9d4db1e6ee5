// SPDX-License-Identifier: MIT
// Output files written piece by piece as they are formatted (trial/outputs.hpp,
// report/text_sink.hpp): the file is exactly the pieces in order, a CSV of more than one piece has
// every row its epoch would have alone, no piece is much larger than kTextPieceBytes, a file
// that cannot be written is named in the error, and a file whose writing stopped on an error is
// not left half written, nor does it replace the previous one.

#include "attcal/trial/outputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/core/error.hpp"
#include "attcal/report/attitude_csv.hpp"

namespace attcal::trial {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("attcal_output_file_test_" + name);
  fs::remove_all(d);
  return d;
}

// Epochs whose rows take about 100 bytes: 60 000 of them fill more than one piece of 4 MB.
std::vector<attitude::EpochAttitude> epochs(std::size_t n) {
  std::vector<attitude::EpochAttitude> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    attitude::EpochAttitude& e = out[i];
    e.time = Time(700'000'000'000'000'000LL + static_cast<std::int64_t>(i) * 100'000'000LL, TimeScale::gpst);
    e.antennas = 4;
    if (i % 97 == 0) {  // a rejected epoch now and then
      e.status = "too few antennas";
      continue;
    }
    e.solved = true;
    e.status = "ok";
    e.attitude = {0.001 * static_cast<double>(i % 6283), 0.01 * std::sin(0.01 * static_cast<double>(i)),
                  0.02 * std::cos(0.01 * static_cast<double>(i))};
    e.covariance_rad2 = Eigen::Matrix3d::Identity() * 1e-9;
    e.sigma0 = 1.0 + 1e-3 * static_cast<double>(i % 100);
    if (i % 101 == 0) e.excluded_antenna = "A3";
  }
  return out;
}

TEST(OutputFile, IsThePiecesInOrder) {
  const fs::path dir = fresh_dir("pieces");
  write_output_file(dir.string(), "x.txt", [](const report::TextSink& write) {
    write("ab");
    write("");
    write("cd\n");
  });
  EXPECT_EQ(read_file(dir / "x.txt"), "ab" "cd\n");
  write_output_file(dir.string(), "y.txt", std::string("whole\n"));
  EXPECT_EQ(read_file(dir / "y.txt"), "whole\n");
  fs::remove_all(dir);
}

TEST(OutputFile, CsvOfSeveralPiecesHasEveryEpochsOwnRow) {
  const std::vector<attitude::EpochAttitude> e = epochs(60'000);
  std::vector<std::size_t> piece_sizes;
  const fs::path dir = fresh_dir("csv");
  write_output_file(dir.string(), "attitude.csv", [&](const report::TextSink& write) {
    report::write_attitude_csv(e, [&](std::string_view piece) {
      piece_sizes.push_back(piece.size());
      write(piece);
    });
  });
  ASSERT_GE(piece_sizes.size(), 2u) << "the test needs more than one piece";
  for (std::size_t s : piece_sizes) EXPECT_LE(s, report::kTextPieceBytes + 200);  // one row beyond at most
  const std::string text = read_file(dir / "attitude.csv");
  // Each row against the file of that epoch alone (its header and its row, in one piece).
  std::istringstream lines(text);
  std::string line, header;
  std::getline(lines, header);
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    ASSERT_LT(rows, e.size());
    const std::string alone = report::attitude_csv(std::span(&e[rows], 1));
    ASSERT_EQ(header + "\n" + line + "\n", alone) << "row " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, e.size());
  EXPECT_EQ(text, report::attitude_csv(e));
  fs::remove_all(dir);
}

TEST(OutputFile, NamesTheFileItCannotWrite) {
  const fs::path dir = fresh_dir("unwritable");
  fs::create_directories(dir / "taken");  // a folder where the file should go
  try {
    write_output_file(dir.string(), "taken", [](const report::TextSink& write) { write("x"); });
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find((dir / "taken").string()), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("cannot write"), std::string::npos) << err.what();
  }
  EXPECT_FALSE(fs::exists(dir / "taken.part"));
  fs::remove_all(dir);
}

TEST(OutputFile, AnErrorWhileWritingLeavesNoFileAndThePreviousOneAsItWas) {
  const fs::path dir = fresh_dir("error");
  const auto failing = [](const report::TextSink& write) {
    write("half of a file\n");
    throw InputError("in.pos", 3, "bad line");
  };
  write_output_file(dir.string(), "a.csv", std::string("previous run\n"));
  EXPECT_THROW(write_output_file(dir.string(), "a.csv", failing), InputError);
  EXPECT_EQ(read_file(dir / "a.csv"), "previous run\n");
  EXPECT_THROW(write_output_file(dir.string(), "b.csv", failing), InputError);
  EXPECT_FALSE(fs::exists(dir / "b.csv"));
  for (const char* part : {"a.csv.part", "b.csv.part"}) EXPECT_FALSE(fs::exists(dir / part)) << part;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace attcal::trial
