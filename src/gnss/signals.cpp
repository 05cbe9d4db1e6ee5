// SPDX-License-Identifier: MIT
#include "attcal/gnss/signals.hpp"

#include "attcal/gnss/constants.hpp"

namespace attcal::gnss {

namespace c = constants;

std::optional<double> carrier_frequency_hz(System s, char band, std::optional<int> glonass_k) {
  switch (s) {
    case System::gps:
    case System::qzss:
      if (band == '1') return c::kFreqL1;
      if (band == '2') return c::kFreqL2;
      if (band == '5') return c::kFreqL5;
      if (band == '6' && s == System::qzss) return c::kFreqE6;
      return std::nullopt;
    case System::galileo:
      if (band == '1') return c::kFreqL1;
      if (band == '5') return c::kFreqL5;
      if (band == '7') return c::kFreqE5b;
      if (band == '8') return c::kFreqE5;
      if (band == '6') return c::kFreqE6;
      return std::nullopt;
    case System::beidou:
      if (band == '2') return c::kFreqB1I;
      if (band == '1') return c::kFreqL1;  // B1C (RINEX 3.01 also wrote B1I as band 1)
      if (band == '5') return c::kFreqL5;
      if (band == '7') return c::kFreqE5b;
      if (band == '8') return c::kFreqE5;
      if (band == '6') return c::kFreqB3I;
      return std::nullopt;
    case System::glonass:
      if (band == '1' && glonass_k) return c::kGlonassG1Base + *glonass_k * c::kGlonassG1Step;
      if (band == '2' && glonass_k) return c::kGlonassG2Base + *glonass_k * c::kGlonassG2Step;
      if (band == '4') return c::kFreqG1a;
      if (band == '6') return c::kFreqG2a;
      if (band == '3') return c::kFreqG3;
      return std::nullopt;
    case System::sbas:
      if (band == '1') return c::kFreqL1;
      if (band == '5') return c::kFreqL5;
      return std::nullopt;
    case System::navic:
      if (band == '5') return c::kFreqL5;
      if (band == '9') return c::kFreqS;
      return std::nullopt;
  }
  return std::nullopt;
}

const std::vector<std::string_view>& spp_codes(System s) {
  static const std::vector<std::string_view> gps = {"C1C", "C1", "C1W", "C1P", "P1", "C1X", "C1L"};
  static const std::vector<std::string_view> qzss = {"C1C", "C1", "C1X", "C1L"};
  static const std::vector<std::string_view> galileo = {"C1C", "C1X", "C1B", "C1"};
  static const std::vector<std::string_view> beidou = {"C2I", "C2X", "C1I", "C2"};
  static const std::vector<std::string_view> glonass = {"C1C", "C1", "C1P", "P1"};
  static const std::vector<std::string_view> navic = {"C5A", "C5X", "C5"};
  static const std::vector<std::string_view> none;
  switch (s) {
    case System::gps: return gps;
    case System::qzss: return qzss;
    case System::galileo: return galileo;
    case System::beidou: return beidou;
    case System::glonass: return glonass;
    case System::navic: return navic;
    default: return none;
  }
}

}  // namespace attcal::gnss
