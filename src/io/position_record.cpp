// SPDX-License-Identifier: MIT
#include "attcal/io/position_record.hpp"

namespace attcal::io {

std::string_view to_string(PositionQuality q) {
  switch (q) {
    case PositionQuality::fixed: return "fixed";
    case PositionQuality::floating: return "float";
    case PositionQuality::sbas: return "sbas";
    case PositionQuality::dgps: return "dgps";
    case PositionQuality::single: return "single";
    case PositionQuality::ppp: return "ppp";
    case PositionQuality::dead_reckoning: return "dead reckoning";
  }
  return "unknown";
}

}  // namespace attcal::io
