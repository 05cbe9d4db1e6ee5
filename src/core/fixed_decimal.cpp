// SPDX-License-Identifier: MIT
#include "attcal/core/fixed_decimal.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <cstdint>
#include <system_error>
#include <utility>

namespace attcal {
namespace {

constexpr int kMaxDecimals = 15;
constexpr double kPow10[kMaxDecimals + 1] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                             1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};  // exact

// "00", "01", ..., "99": two digits at a time.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[static_cast<std::size_t>(2 * i)] = static_cast<char>('0' + i / 10);
    t[static_cast<std::size_t>(2 * i + 1)] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

// Two digits of n < 100 ending at p, which moves back past them.
inline void put_pair(char*& p, std::uint64_t n) {
  p -= 2;
  std::memcpy(p, kDigitPairs.data() + 2 * n, 2);
}

// The text of q / 10^D with D decimals (q < 2^52), a minus sign first where `negative`, written
// from its end back in place. D is a constant, so that the divisions are multiplications.
template <std::size_t D>
std::to_chars_result write_fixed(char* first, char* last, bool negative, std::uint64_t q) {
  constexpr auto unit = static_cast<std::uint64_t>(kPow10[D]);
  std::uint64_t whole = q / unit, decimals = q % unit;
  std::ptrdiff_t whole_digits = 1;
  for (std::uint64_t power = 10; whole_digits < 16 && whole >= power; power *= 10) ++whole_digits;
  const std::ptrdiff_t size = (negative ? 1 : 0) + whole_digits + (D > 0 ? 1 + D : 0);
  if (last - first < size) return {last, std::errc::value_too_large};
  char* p = first + size;
  for (std::size_t i = 0; i + 1 < D; i += 2) {
    put_pair(p, decimals % 100);
    decimals /= 100;
  }
  if constexpr (D % 2 == 1) *--p = static_cast<char>('0' + decimals);
  if constexpr (D > 0) *--p = '.';
  while (whole >= 100) {
    put_pair(p, whole % 100);
    whole /= 100;
  }
  if (whole >= 10) {
    put_pair(p, whole);
  } else {
    *--p = static_cast<char>('0' + whole);
  }
  if (negative) *--p = '-';
  return {first + size, std::errc()};
}

// write_fixed<0> ... write_fixed<kMaxDecimals>, by the number of decimals.
template <std::size_t... D>
constexpr auto writers(std::index_sequence<D...>) {
  return std::array{&write_fixed<D>...};
}
constexpr auto kWriters = writers(std::make_index_sequence<kMaxDecimals + 1>());

}  // namespace

std::to_chars_result to_chars_fixed(char* first, char* last, double v, int decimals) {
  const double a = std::fabs(v);
  const double scale = decimals >= 0 && decimals <= kMaxDecimals ? kPow10[decimals] : 0.0;
  const double p = a * scale;
  if (!(p < 0x1p52) || scale == 0.0) return std::to_chars(first, last, v, std::chars_format::fixed, decimals);
  // X = a 10^d exactly is p + e (the error of a product is a double, and fma forms it exactly).
  // With r = floor(p) and f = p - r (exact, in [0, 1)), X - r = f + e, |e| <= ulp(p) / 2 <= 1/4
  // below 2^52: X rounds up from r iff f + e > 1/2, or = 1/2 with r odd (ties to even). That can
  // hold only where f >= 1/4, where f - 1/2 is exact (Sterbenz), so the test is the exact
  // comparison of f - 1/2 with -e.
  const double e = std::fma(a, scale, -p);
  const double r = std::floor(p);
  const double f = p - r;
  auto q = static_cast<std::uint64_t>(r);
  if (f >= 0.25) {
    const double above_half = f - 0.5;
    if (above_half > -e || (above_half == -e && (q & 1U) != 0)) ++q;
  }
  return kWriters[static_cast<std::size_t>(decimals)](first, last, std::signbit(v), q);
}

}  // namespace attcal
