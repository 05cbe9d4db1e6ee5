// SPDX-License-Identifier: MIT
#pragma once
// A loop over [0, n) split into one contiguous range per hardware thread, for loops whose
// iterations each write only their own results: what they compute does not depend on the split
// (sums over the iterations stay outside, in order). The calling thread takes the first range.

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace attcal::calibration::detail {

/// body(begin, end) for every range; it must not throw. Loops shorter than kMinPerThread
/// iterations per thread run on the calling thread alone.
template <typename Body>
void parallel_ranges(std::size_t n, const Body& body) {
  constexpr std::size_t kMinPerThread = 4096;
  const std::size_t threads =
      std::clamp<std::size_t>(n / kMinPerThread, 1, std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t step = (n + threads - 1) / threads;
  std::vector<std::thread> others;
  for (std::size_t t = 1; t < threads; ++t) {
    const std::size_t begin = t * step, end = std::min(n, begin + step);
    if (begin < end) others.emplace_back([&body, begin, end] { body(begin, end); });
  }
  body(0, std::min(n, step));
  for (std::thread& t : others) t.join();
}

}  // namespace attcal::calibration::detail
