// SPDX-License-Identifier: MIT
#pragma once
// Helpers of the sensor-log tests: the shared format vectors without their '#' commentary
// (the commentary belongs to the vector files, not to any sensor format), and the line
// accounting every read must satisfy.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <string_view>

#include "attcal/core/angle.hpp"
#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/sensor_log.hpp"
#include "attcal/io/text_file.hpp"

namespace attcal::io::testing {

/// A file of ../shared/formats/examples/ with its '#' lines removed.
inline std::string example_vectors(const std::string& name) {
  const std::string text = read_text_file(std::string(ATTCAL_SHARED_DIR) + "/formats/examples/" + name);
  std::string out;
  LineCursor cursor(text);
  std::string_view line;
  while (cursor.next(line)) {
    if (!line.empty() && line.front() == '#') continue;
    out.append(line).append("\n");
  }
  return out;
}

/// Prefixes every line with an OpenRVDAS-style logger tag one second apart from `first_second`
/// past 2014-08-01T00:00:00Z: vectors without their own time get one.
inline std::string with_logger_tags(std::string_view text, int first_second = 0) {
  std::string out;
  LineCursor cursor(text);
  std::string_view line;
  int s = first_second;
  while (cursor.next(line)) {
    char tag[40];
    std::snprintf(tag, sizeof tag, "2014-08-01T00:%02d:%02d.000000Z ", s / 60, s % 60);
    out.append(tag).append(line).append("\n");
    ++s;
  }
  return out;
}

/// Path of a real log under ../shared/data/sensor-real/.
inline std::string real_log(const std::string& relative) {
  return std::string(ATTCAL_SHARED_DIR) + "/data/sensor-real/" + relative;
}

inline double deg(double rad) { return rad_to_deg(rad); }

/// "$" + body + "*hh" with the body's checksum (upper case).
inline std::string nmea(std::string_view body) {
  char cs[4];
  std::snprintf(cs, sizeof cs, "*%02X", nmea_checksum(body));
  std::string out(1, '$');
  out.append(body).append(cs);
  return out;
}

}  // namespace attcal::io::testing

/// Every line is used or counted under a reason.
#define EXPECT_LINES_ACCOUNTED(log) \
  EXPECT_EQ((log).lines_read, (log).lines_used + (log).rejected.total()) << "in " << (log).source
