// SPDX-License-Identifier: MIT
#include "attcal/core/error.hpp"

#include <gtest/gtest.h>

namespace attcal {
namespace {

TEST(InputError, NamesFileAndLine) {
  const InputError e("gnss/A1.pos", 17, "bad latitude '91.2'");
  EXPECT_STREQ(e.what(), "gnss/A1.pos:17: bad latitude '91.2'");
  EXPECT_EQ(e.line(), 17u);
  EXPECT_EQ(e.message(), "bad latitude '91.2'");
}

TEST(InputError, OmitsAbsentLocation) {
  EXPECT_STREQ(InputError("survey.toml", 0, "no antennas").what(), "survey.toml: no antennas");
  EXPECT_STREQ(InputError("bad option").what(), "bad option");
}

}  // namespace
}  // namespace attcal
