// SPDX-License-Identifier: MIT
#include "attcal/gnss/satellite.hpp"

namespace attcal::gnss {

char system_letter(System s) {
  switch (s) {
    case System::gps: return 'G';
    case System::glonass: return 'R';
    case System::galileo: return 'E';
    case System::beidou: return 'C';
    case System::qzss: return 'J';
    case System::sbas: return 'S';
    case System::navic: return 'I';
  }
  return '?';
}

std::string_view system_name(System s) {
  switch (s) {
    case System::gps: return "GPS";
    case System::glonass: return "GLONASS";
    case System::galileo: return "Galileo";
    case System::beidou: return "BeiDou";
    case System::qzss: return "QZSS";
    case System::sbas: return "SBAS";
    case System::navic: return "NavIC";
  }
  return "?";
}

bool system_from_letter(char letter, System& out, bool blank_is_gps) {
  switch (letter) {
    case 'G': out = System::gps; return true;
    case 'R': out = System::glonass; return true;
    case 'E': out = System::galileo; return true;
    case 'C': out = System::beidou; return true;
    case 'J': out = System::qzss; return true;
    case 'S': out = System::sbas; return true;
    case 'I': out = System::navic; return true;
    case ' ':
      if (!blank_is_gps) return false;
      out = System::gps;
      return true;
    default: return false;
  }
}

std::string to_string(SatelliteId sat) {
  std::string s(3, '0');
  s[0] = system_letter(sat.system);
  s[1] = static_cast<char>('0' + sat.prn / 10);
  s[2] = static_cast<char>('0' + sat.prn % 10);
  return s;
}

bool parse_satellite(std::string_view text, SatelliteId& out, bool blank_is_gps) {
  if (text.size() != 3) return false;
  System system;
  if (!system_from_letter(text[0], system, blank_is_gps)) return false;
  const char tens = text[1] == ' ' ? '0' : text[1];
  const char ones = text[2];
  if (tens < '0' || tens > '9' || ones < '0' || ones > '9') return false;
  const int prn = (tens - '0') * 10 + (ones - '0');
  if (prn < 1 || prn > kMaxPrn) return false;
  out = {system, prn};
  return true;
}

}  // namespace attcal::gnss
