// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Fixed-point decimal text of a double, as the long CSV tables print it: the text of
/// std::to_chars(first, last, v, std::chars_format::fixed, decimals), which is that of printf's
/// %.*f: the exact binary value correctly rounded to `decimals` decimals, ties to even, a minus
/// sign on every negative value and on -0.

#include <charconv>

namespace attcal {

/// Writes v with `decimals` decimals (0 to 15) into [first, last), std::to_chars' contract: on
/// success the end of the text and std::errc(), otherwise last and errc::value_too_large.
/// Where |v| 10^decimals < 2^52 (every angle and uncertainty a table prints) the rounding is
/// decided exactly from the product v 10^decimals and its error (fma) and the digits written
/// from an integer, in about half std::to_chars' time; larger values, infinities and NaN go to
/// std::to_chars.
std::to_chars_result to_chars_fixed(char* first, char* last, double v, int decimals);

}  // namespace attcal
