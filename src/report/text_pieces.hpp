// SPDX-License-Identifier: MIT
#pragma once
// A formatting buffer handed to a TextSink (report/text_sink.hpp) whenever it holds a piece, and
// the fixed-point numbers the long tables are made of.

#include <fmt/format.h>

#include <charconv>
#include <iterator>
#include <string>
#include <string_view>

#include "attcal/core/fixed_decimal.hpp"
#include "attcal/report/text_sink.hpp"

namespace attcal::report::detail {

/// Hands out's text to `write` and empties it once it holds kTextPieceBytes, or always when `last`.
inline void hand_on(fmt::memory_buffer& out, const TextSink& write, bool last = false) {
  if (out.size() == 0 || (!last && out.size() < kTextPieceBytes)) return;
  write(std::string_view(out.data(), out.size()));
  out.clear();
}

/// Appends v with `decimals` decimals, the text of printf's %.*f and of fmt's {:.Nf} (both
/// correctly rounded), by to_chars_fixed (core/fixed_decimal.hpp), which takes about half the time
/// of std::to_chars' fixed form and a third of fmt's: the CSV files print a dozen such numbers an
/// epoch. Values too long for the buffer (beyond 1e50) go through fmt.
inline void append_fixed(fmt::memory_buffer& out, double v, int decimals) {
  char buf[64];
  const std::to_chars_result r = to_chars_fixed(buf, buf + sizeof buf, v, decimals);
  if (r.ec == std::errc()) {
    out.append(buf, r.ptr);
  } else {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", v, decimals);
  }
}

/// The text a writer hands to its sink, as one string.
template <typename Writer>
std::string collect(const Writer& writer) {
  std::string text;
  writer([&text](std::string_view piece) { text.append(piece); });
  return text;
}

}  // namespace attcal::report::detail
