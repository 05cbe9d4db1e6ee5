// SPDX-License-Identifier: MIT
#pragma once
// A loop over [0, n) split into one contiguous range per hardware thread, for loops whose
// iterations each write only their own results: what they compute does not depend on the split
// (sums over the iterations stay outside, in order). The calling thread takes the first range.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace attcal::calibration::detail {

/// body(begin, end) for every range; an exception from one is rethrown here once all have
/// ended. Loops of fewer than min_per_thread iterations per thread run on the calling thread.
template <typename Body>
void parallel_ranges(std::size_t n, const Body& body, std::size_t min_per_thread = 4096) {
  const std::size_t threads = std::clamp<std::size_t>(n / std::max<std::size_t>(min_per_thread, 1), 1,
                                                      std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t step = (n + threads - 1) / threads;
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> others;
  for (std::size_t t = 1; t < threads; ++t) {
    const std::size_t begin = t * step, end = std::min(n, begin + step);
    if (begin >= end) continue;
    others.emplace_back([&body, &error = errors[t], begin, end] {
      try {
        body(begin, end);
      } catch (...) {
        error = std::current_exception();
      }
    });
  }
  try {
    body(0, std::min(n, step));
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (std::thread& t : others) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace attcal::calibration::detail
