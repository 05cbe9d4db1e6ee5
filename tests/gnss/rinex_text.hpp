// SPDX-License-Identifier: MIT
#pragma once
// Building RINEX text for the reader tests, column by column as the format defines it, and the
// paths of the real files.

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace attcal::gnss::testing {

inline std::string shared_path(const std::string& relative) { return std::string(ATTCAL_SHARED_DIR) + "/" + relative; }

/// A header line: content padded to 60 columns, then the label.
inline std::string header_line(std::string_view content, std::string_view label) {
  std::string s(content);
  s.resize(60, ' ');
  s += label;
  s += '\n';
  return s;
}

/// One observation field: F14.3, LLI, SSI (' ' for blank); a blank value when `blank`.
inline std::string obs_field(double value, char lli = ' ', char ssi = ' ', bool blank = false) {
  char buf[32];
  if (blank) {
    std::snprintf(buf, sizeof buf, "%14s%c%c", "", lli, ssi);
  } else {
    std::snprintf(buf, sizeof buf, "%14.3f%c%c", value, lli, ssi);
  }
  return buf;
}

/// RINEX 3 epoch line.
inline std::string epoch_line_v3(int y, int mo, int d, int h, int mi, double s, int flag, int n,
                                 const char* clock = nullptr) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "> %04d %02d %02d %02d %02d%11.7f  %1d%3d", y, mo, d, h, mi, s, flag, n);
  std::string line = buf;
  if (clock != nullptr) {
    line += "      ";
    line += clock;
  }
  return line + "\n";
}

/// RINEX 2 epoch line with its satellites (12 per line, continued from column 33).
inline std::string epoch_line_v2(int yy, int mo, int d, int h, int mi, double s, int flag,
                                 const std::vector<std::string>& sats) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " %02d %2d %2d %2d %2d%11.7f  %1d%3d", yy, mo, d, h, mi, s, flag,
                static_cast<int>(sats.size()));
  std::string out = buf;
  for (std::size_t i = 0; i < sats.size(); ++i) {
    if (i > 0 && i % 12 == 0) out += "\n" + std::string(32, ' ');
    out += sats[i];
  }
  return out + "\n";
}

/// A minimal mixed RINEX 3.04 header: GPS C1C L1C D1C S1C, GLONASS C1C L1C.
inline std::string header_v3() {
  return header_line("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE") +
         header_line("TEST", "MARKER NAME") +
         header_line("G    4 C1C L1C D1C S1C", "SYS / # / OBS TYPES") +
         header_line("R    2 C1C L1C", "SYS / # / OBS TYPES") +
         header_line("  2024     6    24     8    20    0.0000000     GPS", "TIME OF FIRST OBS") +
         header_line("", "END OF HEADER");
}

/// A RINEX 2.11 GPS header with the given type list (9 per line).
inline std::string header_v2(const std::vector<std::string>& types) {
  std::string s = header_line("     2.11           OBSERVATION DATA    G (GPS)", "RINEX VERSION / TYPE");
  std::string line;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%6d", static_cast<int>(types.size()));
  line = buf;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i > 0 && i % 9 == 0) {
      s += header_line(line, "# / TYPES OF OBSERV");
      line = std::string(6, ' ');
    }
    line += "    " + types[i];
  }
  s += header_line(line, "# / TYPES OF OBSERV");
  s += header_line("  2005     4     2     0     0    0.0000000     GPS", "TIME OF FIRST OBS");
  s += header_line("", "END OF HEADER");
  return s;
}

}  // namespace attcal::gnss::testing
