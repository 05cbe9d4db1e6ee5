// SPDX-License-Identifier: MIT
#include "attcal/attitude/rejection.hpp"

namespace attcal::attitude {

std::string_view to_string(Rejection rejection) {
  switch (rejection) {
    case Rejection::none:
      return "ok";
    case Rejection::too_few_antennas:
      return "fewer than 3 antennas";
    case Rejection::degenerate_geometry:
      return "collinear or degenerate antenna geometry";
    case Rejection::non_finite_input:
      return "non-finite coordinate or covariance";
    case Rejection::bad_covariance:
      return "covariance not symmetric positive definite";
    case Rejection::inconsistent_sizes:
      return "observation and covariance sizes disagree";
    case Rejection::weak_geometry:
      return "weak antenna geometry (predicted angle sd above the bound)";
  }
  return "unknown rejection";
}

}  // namespace attcal::attitude
