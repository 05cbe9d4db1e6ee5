// SPDX-License-Identifier: MIT
#include "attcal/sim/sensor_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "attcal/core/angle.hpp"

namespace attcal::sim {
namespace {

/// v rounded half away from zero to `decimals`, as an integer count of 10^-decimals.
long long scaled(double v, int decimals) { return std::llround(v * std::pow(10.0, decimals)); }

/// A scaled integer written with `decimals` decimals ("-1.25"); never "-0.00".
std::string fixed(long long n, int decimals) {
  const bool negative = n < 0;
  const unsigned long long m = static_cast<unsigned long long>(negative ? -n : n);
  unsigned long long unit = 1;
  for (int i = 0; i < decimals; ++i) unit *= 10;
  std::string s = fmt::format("{}{}", negative ? "-" : "", m / unit);
  if (decimals > 0) s += fmt::format(".{:0{}d}", m % unit, decimals);
  return s;
}

std::string angle(double rad, int decimals) { return fixed(scaled(rad_to_deg(rad), decimals), decimals); }

/// Heading in [0, 360) after rounding.
std::string heading(double rad, int decimals) {
  long long n = scaled(wrap_360_deg(rad_to_deg(rad)), decimals);
  if (n >= scaled(360.0, decimals)) n = 0;
  return fixed(n, decimals);
}

std::string nmea(const std::string& body) { return fmt::format("${}*{:02X}", body, nmea_xor(body)); }

std::string time_of_day(const Time& t) {
  const std::int64_t ms = t.ns_of_day() / 1'000'000;
  return fmt::format("{:02d}{:02d}{:02d}.{:03d}", ms / 3'600'000, ms / 60'000 % 60, ms / 1000 % 60, ms % 1000);
}

std::string logger_tag(const Time& t) { return format_iso(t, 6) + (t.scale() == TimeScale::utc ? "Z" : ""); }

/// TSS1 sign column and four digits of 0.01 degree.
std::string tss_field(double rad) {
  const long long n = scaled(rad_to_deg(rad), 2);
  const long long m = std::min<long long>(std::llabs(n), 9999);
  return fmt::format("{}{:04d}", n < 0 ? '-' : ' ', m);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Position of the n-th comma (1-based) of s, the one before field n.
std::size_t nth_comma(const std::string& s, std::size_t n) {
  std::size_t p = s.find(',');
  for (std::size_t i = 1; i < n && p != std::string::npos; ++i) p = s.find(',', p + 1);
  return p;
}

/// Positions of digits in [from, to) of s.
std::vector<std::size_t> digits(const std::string& s, std::size_t from, std::size_t to) {
  std::vector<std::size_t> d;
  for (std::size_t i = from; i < to && i < s.size(); ++i) {
    if (is_digit(s[i])) d.push_back(i);
  }
  return d;
}

}  // namespace

unsigned nmea_xor(std::string_view body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  return x;
}

std::string_view to_string(LineCorruption c) {
  switch (c) {
    case LineCorruption::none: return "none";
    case LineCorruption::bad_checksum: return "bad_checksum";
    case LineCorruption::garbled: return "garbled";
    case LineCorruption::truncated: return "truncated";
  }
  return "?";
}

std::string sensor_file_name(SensorFormat format) {
  switch (format) {
    case SensorFormat::pashr:
    case SensorFormat::psxn: return "mru/mru.nmea";
    case SensorFormat::tss1: return "mru/mru.tss";
    case SensorFormat::csv: return "mru/mru.csv";
  }
  return "mru/mru.txt";
}

std::string sensor_file_header(const SensorConfig& config) {
  if (config.format != SensorFormat::csv) return {};
  return fmt::format("time_{},heading_deg,pitch_deg,roll_deg", to_string(config.time_scale));
}

SensorLine format_sensor_line(const SensorConfig& config, const Time& stamp, const attitude::MarineAttitude& r) {
  const int d = config.decimals;
  switch (config.format) {
    case SensorFormat::pashr:
      return {"", nmea(fmt::format("PASHR,{},{},T,{},{},0.00,{:.3f},{:.3f},{:.3f},2,1", time_of_day(stamp),
                                   heading(r.heading_rad, d), angle(r.roll_rad, d), angle(r.pitch_rad, d),
                                   config.noise_deg.roll, config.noise_deg.pitch, config.noise_deg.heading))};
    case SensorFormat::psxn:
      return {logger_tag(stamp), nmea(fmt::format("PSXN,23,{},{},{},0.00", angle(r.roll_rad, d), angle(r.pitch_rad, d),
                                                  heading(r.heading_rad, d)))};
    case SensorFormat::tss1:
      return {logger_tag(stamp), fmt::format(":000000  0000F{} {}", tss_field(r.roll_rad), tss_field(r.pitch_rad))};
    case SensorFormat::csv:
      return {"", fmt::format("{},{},{},{}", format_iso(stamp, 3), heading(r.heading_rad, d), angle(r.pitch_rad, d),
                              angle(r.roll_rad, d))};
  }
  return {};
}

LineCorruption corruption_kind(SensorFormat format, double u) {
  const bool nmea_format = format == SensorFormat::pashr || format == SensorFormat::psxn;
  if (u < 0.5) return LineCorruption::truncated;
  return nmea_format ? LineCorruption::bad_checksum : LineCorruption::garbled;
}

void corrupt_line(SensorLine& line, SensorFormat format, LineCorruption kind, Random& rng) {
  std::string& b = line.body;
  switch (kind) {
    case LineCorruption::none: return;
    case LineCorruption::bad_checksum: {
      const auto d = digits(b, 1, b.find('*'));
      const std::size_t i = d[rng.below(d.size())];
      b[i] = static_cast<char>('0' + (b[i] - '0' + 1 + static_cast<int>(rng.below(9))) % 10);
      return;
    }
    case LineCorruption::garbled: {
      // TSS1: the roll and pitch digits (columns 16-19, 22-25); CSV: the angles after the stamp.
      const auto d = format == SensorFormat::tss1 ? digits(b, 15, 25) : digits(b, b.find(',') + 1, b.size());
      b[d[rng.below(d.size())]] = 'X';
      return;
    }
    case LineCorruption::truncated: {
      // Keep [0, p): TSS1 is left shorter than 25 columns; NMEA and CSV lose at least their last
      // angle field (PASHR pitch, PSXN heading, CSV roll) together with what follows it.
      if (format == SensorFormat::tss1) {
        b.resize(1 + rng.below(b.size() - 1));
        return;
      }
      const std::size_t last_angle = format == SensorFormat::pashr ? 5 : format == SensorFormat::psxn ? 4 : 3;
      const std::size_t lo = b.find(',') + 1;
      const std::size_t hi = nth_comma(b, last_angle);
      b.resize(lo + rng.below(hi - lo + 1));
      return;
    }
  }
}

}  // namespace attcal::sim
