// SPDX-License-Identifier: MIT
#include "attcal/gnss/atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "attcal/gnss/constants.hpp"
#include "attcal/gnss/time_systems.hpp"

namespace attcal::gnss {

double klobuchar_delay_m(const KlobucharCoefficients& k, double lat_rad, double lon_rad, double azimuth_rad,
                         double elevation_rad, const Time& t) {
  constexpr double pi = std::numbers::pi;
  const double e = elevation_rad / pi;  // semicircles
  const double psi = 0.0137 / (e + 0.11) - 0.022;
  const double phi_i = std::clamp(lat_rad / pi + psi * std::cos(azimuth_rad), -0.416, 0.416);
  const double lambda_i = lon_rad / pi + psi * std::sin(azimuth_rad) / std::cos(phi_i * pi);
  const double phi_m = phi_i + 0.064 * std::cos((lambda_i - 1.617) * pi);
  double local = 4.32e4 * lambda_i + gps_week_seconds(t).seconds;
  local -= std::floor(local / 86400.0) * 86400.0;
  const double f = 1.0 + 16.0 * std::pow(0.53 - e, 3);
  double amp = 0.0, per = 0.0;
  for (int n = 3; n >= 0; --n) {
    amp = amp * phi_m + k.alpha[static_cast<std::size_t>(n)];
    per = per * phi_m + k.beta[static_cast<std::size_t>(n)];
  }
  amp = std::max(amp, 0.0);
  per = std::max(per, 72000.0);
  const double x = 2.0 * pi * (local - 50400.0) / per;
  const double delay_s = std::fabs(x) < 1.57 ? f * (5e-9 + amp * (1.0 - x * x / 2.0 + x * x * x * x / 24.0)) : f * 5e-9;
  return constants::kSpeedOfLight * delay_s;
}

double saastamoinen_delay_m(double lat_rad, double height_m, double elevation_rad) {
  if (elevation_rad <= 0.0) return 0.0;
  const double h = std::clamp(height_m, -100.0, 10000.0);
  const double pressure = 1013.25 * std::pow(1.0 - 2.2557e-5 * h, 5.2568);
  const double temperature = 288.15 - 6.5e-3 * h;
  const double e = 0.7 * 6.108 * std::exp((17.15 * temperature - 4684.0) / (temperature - 38.45));
  const double cos_z = std::sin(elevation_rad);
  const double zh = 0.0022768 * pressure / (1.0 - 0.00266 * std::cos(2.0 * lat_rad) - 0.00028 * h / 1000.0);
  const double zw = 0.002277 * (1255.0 / temperature + 0.05) * e;
  return (zh + zw) / cos_z;
}

}  // namespace attcal::gnss
