// SPDX-License-Identifier: MIT
#include "attcal/io/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "attcal/core/error.hpp"

namespace attcal::io {
namespace {

TEST(LineCursor, MixedLineEndsAndUnterminatedLastLine) {
  LineCursor c("a\r\nbb\n\nccc");
  std::vector<std::string_view> lines;
  std::string_view l;
  while (c.next(l)) lines.push_back(l);
  EXPECT_EQ(lines, (std::vector<std::string_view>{"a", "bb", "", "ccc"}));
  EXPECT_EQ(c.number(), 4u);
}

TEST(LineCursor, EmptyText) {
  LineCursor c("");
  std::string_view l;
  EXPECT_FALSE(c.next(l));
}

// FileLines gives a file's lines exactly as LineCursor gives its text's, whatever the block size
// (lines across block ends, longer than a block, CRLF split between blocks, no final line end).
TEST(FileLines, SameLinesAsLineCursorForEveryBlockSize) {
  const std::vector<std::string> texts = {"", "\n", "a", "a\n", "a\r\nbb\n\nccc", "\r\n\r\n", "x\ry\r\n",
                                          std::string(50, 'q') + "\n" + std::string(3, 'r') + "\r\n" + "end"};
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "attcal_file_lines_test.txt";
  for (const std::string& text : texts) {
    {
      std::ofstream out(file, std::ios::binary);
      out << text;
    }
    std::vector<std::string> expected;
    LineCursor c(text);
    std::string_view l;
    while (c.next(l)) expected.emplace_back(l);
    for (std::size_t block : {1u, 2u, 3u, 7u, 64u}) {
      FileLines f(file.string(), block);
      std::vector<std::string> got;
      while (f.next(l)) got.emplace_back(l);
      EXPECT_EQ(got, expected) << "block " << block << " text '" << text << "'";
      EXPECT_EQ(f.number(), expected.size());
      EXPECT_EQ(f.bytes_consumed(), text.size());
    }
  }
  std::filesystem::remove(file);
}

TEST(FileLines, MissingFileNamesThePath) {
  try {
    FileLines f("/nonexistent/dir/A1.pos");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/A1.pos");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(ReadTextFile, MissingFileNamesThePath) {
  try {
    read_text_file("/nonexistent/dir/A1.pos");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/A1.pos");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace attcal::io
