// SPDX-License-Identifier: MIT
#include "attcal/io/text_file.hpp"

#include <gtest/gtest.h>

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
