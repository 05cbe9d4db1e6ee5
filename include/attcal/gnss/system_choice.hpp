// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Satellite systems chosen by RINEX letter (G R E C J I): the gnss verbs' --systems option and
/// the survey's [gnss] systems.

#include <array>
#include <string>

#include "attcal/core/error.hpp"
#include "attcal/gnss/satellite.hpp"

namespace attcal::gnss {

struct SystemChoice {
  std::array<bool, kSystemCount> systems{};  ///< by system_index
  std::string names;                               ///< "GPS Galileo ...", for the outputs' headers
};

/// The systems of `letters`. A letter that is no system, or SBAS, throws InputError:
/// "--systems: 'X' is not one of G R E C J I".
inline SystemChoice parse_system_letters(const std::string& letters) {
  SystemChoice choice;
  for (char c : letters) {
    System s;
    if (!system_from_letter(c, s) || s == System::sbas) {
      throw InputError("--systems: '" + std::string(1, c) + "' is not one of G R E C J I");
    }
    choice.systems[static_cast<std::size_t>(system_index(s))] = true;
    choice.names += (choice.names.empty() ? "" : " ") + std::string(system_name(s));
  }
  return choice;
}

}  // namespace attcal::gnss
