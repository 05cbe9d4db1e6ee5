// SPDX-License-Identifier: MIT
// .pos lines exactly as RTKLIB writes them, checked against the verbatim RTKLIB vector in the
// shared formats folder.
#include <gtest/gtest.h>

#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/sim/pos_writer.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

std::vector<std::string> vector_lines() {
  std::vector<std::string> out;
  for (const std::string& l : testing::read_lines(std::string(ATTCAL_SHARED_DIR) + "/formats/examples/rtklib_pos_llh_gpst.txt")) {
    if (!l.empty() && l[0] != '#') out.push_back(l);
  }
  return out;
}

TEST(SimPosFormat, LabelLineIsRtklibs) {
  const auto lines = vector_lines();
  ASSERT_FALSE(lines.empty());
  std::string label;
  for (const auto& l : lines) {
    if (l.rfind("%  GPST", 0) == 0) label = l;
  }
  ASSERT_FALSE(label.empty());
  const std::string header = format_pos_header({"A1", 1, Time(0, TimeScale::gpst), Time(0, TimeScale::gpst)});
  const auto ours = testing::split(header, '\n');
  EXPECT_EQ(ours.at(ours.size() - 2), label);  // the last line before the final newline
  EXPECT_NE(header.find("% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n"),
            std::string::npos);
}

TEST(SimPosFormat, RecordsReproduceRtklibLinesDigitForDigit) {
  // "2020/12/24 21:29:50.000   40.097023811 -105.147249852  1578.1210   1  11   0.0061   0.0059
  //  0.0135  -0.0020   0.0040  -0.0048   0.00    3.0" and a float line, rebuilt from their values.
  int checked = 0;
  for (const std::string& l : vector_lines()) {
    if (l[0] == '%') continue;
    const auto f = [&] {
      std::vector<std::string> v;
      std::istringstream in(l);
      for (std::string s; in >> s;) v.push_back(s);
      return v;
    }();
    ASSERT_EQ(f.size(), 15u);
    Time t;
    std::string iso = f[0] + "T" + f[1];
    iso[4] = '-';
    iso[7] = '-';
    ASSERT_TRUE(parse_iso(iso, TimeScale::gpst, t));
    PosRecord r;
    r.time_gpst = t;
    r.position = {deg_to_rad(std::stod(f[2])), deg_to_rad(std::stod(f[3])), std::stod(f[4])};
    r.quality = std::stoi(f[5]);
    r.satellites = std::stoi(f[6]);
    const auto var = [&](int i) { const double s = std::stod(f[static_cast<std::size_t>(i)]); return s < 0 ? -s * s : s * s; };
    r.cov_enu_m2 << var(8), var(10), var(11),  // e: ee, ne, eu
        var(10), var(7), var(12),              // n: ne, nn, un
        var(11), var(12), var(9);              // u: eu, un, uu
    r.age_s = std::stod(f[13]);
    r.ratio = std::stod(f[14]);
    EXPECT_EQ(format_pos_record(r), l + "\n");
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

TEST(SimPosFormat, SignedSquareRootAndObsLines) {
  EXPECT_EQ(signed_sqrt(-4e-6), -0.002);
  EXPECT_EQ(signed_sqrt(9e-6), 0.003);
  const Time t = Time::from_calendar({2020, 12, 24, 21, 28, 42.0}, TimeScale::gpst);
  const std::string h = format_pos_header({"A2", 5, t, t});
  // As RTKPOST writes it: "% obs start : 2020/12/24 21:28:42.0 GPST (week2137 422922.0s)".
  EXPECT_NE(h.find("% obs start : 2020/12/24 21:28:42.0 GPST (week2137 422922.0s)\n"), std::string::npos) << h;
}

}  // namespace
}  // namespace attcal::sim
