// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// RINEX observation data as the readers deliver it: the header (receiver, antenna, the
/// observation types of each system, ...) and one epoch at a time.
///
/// Observation codes [RNX 3.04 section 5.1]. RINEX 3 codes are three characters "tna": type
/// t (C pseudorange, L carrier phase, D Doppler, S signal strength, X channel number), band n
/// (1..9) and attribute a (tracking mode or channel: C, P, W, Y, I, Q, X, ...); the receiver
/// channel numbers "X1" have a blank attribute [RNX 3.04]. RINEX 2 codes are
/// two characters "tn" [RNX 2.11 section 5.1]: C1, P1, L1, D1, S1, C2, P2, L2, ...; they are kept
/// as written, and ObsCode reads them as type C (P1/P2 with attribute 'P', C1/C2 with 'C') or
/// L, D, S with an unknown attribute ' '.
///
/// Values are as the file gives them: pseudoranges in metres, phases in cycles, Doppler in Hz,
/// signal strength in the header's unit (dB-Hz for RINEX 3 "DBHZ"). A blank field is a missing
/// value (NaN). The loss-of-lock indicator (LLI, 0..7: bit 0 lost lock / cycle slip possible,
/// bit 1 half-cycle ambiguity (RINEX 3) or wavelength factor (RINEX 2), bit 2 BOC tracking of
/// an MBOC signal / anti-spoofing) and the signal strength indicator (SSI, 1..9, 0 unknown) are
/// kept as read, 0 when blank.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/gnss/satellite.hpp"
#include "attcal/gnss/time_systems.hpp"
#include "attcal/time/time.hpp"

namespace attcal::gnss {

/// One observation code, as written in the header ("C1C", or RINEX 2 "P2").
struct ObsCode {
  std::string text;     ///< as in the file
  char type = ' ';      ///< 'C', 'L', 'D', 'S' or 'X' (RINEX 2 'P' is type 'C', attribute 'P')
  char band = ' ';      ///< '1'..'9'
  char attribute = ' '; ///< RINEX 3 attribute; RINEX 2: 'C' (C1, C2), 'P' (P1, P2) or ' '

  /// Reads a RINEX 3 code (3 characters; the channel-number pseudo-observable is written "X1",
  /// attribute blank) or a RINEX 2 code (2 characters); false when malformed.
  static bool parse(std::string_view text, ObsCode& out, bool rinex3);
};

/// One observation of one satellite.
struct ObsValue {
  double value = std::numeric_limits<double>::quiet_NaN();  ///< NaN when the field was blank
  std::uint8_t lli = 0;  ///< loss-of-lock indicator 0..7 (0 when blank)
  std::uint8_t ssi = 0;  ///< signal strength indicator 0..9 (0 when blank)

  bool present() const { return !std::isnan(value); }
};

/// Epoch flags [RNX 3.04 section 5.3, RNX 2.11 section 7.1 Table A2].
enum class EpochFlag : std::uint8_t {
  ok = 0,             ///< observations
  power_failure = 1,  ///< observations; a power failure happened since the previous epoch
  moving_antenna = 2, ///< event: start of moving antenna (kinematic data follow)
  new_site = 3,       ///< event: new site occupation (end of kinematic data); header records follow
  header_info = 4,    ///< event: header records follow
  external_event = 5, ///< event: external event, the epoch is significant
  cycle_slip = 6,     ///< cycle-slip records follow (observation layout, slip counts as values)
};

/// The header of an observation file. Header records inside the data (epoch flags 2..5) update
/// it as they are read.
struct ObsHeader {
  double version = 0.0;       ///< 2.10, 2.11, 3.04, ...
  char system_letter = 'G';   ///< file's satellite system: G R E C J S I, or M (mixed)
  std::string program, run_by, date;
  std::string marker_name, marker_number, marker_type;
  std::string observer, agency;
  std::string receiver_number, receiver_type, receiver_version;
  std::string antenna_number, antenna_type;
  std::optional<Eigen::Vector3d> approx_position_ecef_m;  ///< APPROX POSITION XYZ, WGS84 ECEF, m
  Eigen::Vector3d antenna_delta_hen_m = Eigen::Vector3d::Zero();  ///< ANTENNA: DELTA H/E/N, m
  /// Observation codes of each system, in the order of the data fields (index system_index()).
  /// RINEX 2: the one list "# / TYPES OF OBSERV" for every system.
  std::array<std::vector<ObsCode>, kSystemCount> codes;
  double interval_s = 0.0;    ///< INTERVAL, 0 when not given
  std::optional<Time> first_obs, last_obs;  ///< TIME OF FIRST/LAST OBS, GPST
  TimeSystem time_system = TimeSystem::gps; ///< the time system of every epoch in the file
  std::optional<int> leap_seconds;          ///< LEAP SECONDS (current number), when given
  std::string signal_strength_unit;         ///< SIGNAL STRENGTH UNIT (RINEX 3), e.g. "DBHZ"
  /// GLONASS frequency number k of each slot (GLONASS SLOT / FRQ #), index slot 1..99.
  std::array<std::optional<int>, kMaxPrn + 1> glonass_frequency{};
  std::vector<std::string> comments;
  /// Labels of header records that attcal keeps no field of (e.g. "SYS / PHASE SHIFT"), with
  /// their count: read, not interpreted.
  std::vector<std::pair<std::string, std::size_t>> other_records;
  std::size_t header_lines = 0;  ///< lines up to and including END OF HEADER

  const std::vector<ObsCode>& codes_of(System s) const { return codes[static_cast<std::size_t>(system_index(s))]; }
  /// Index of a code (by its text) in the system's list, or -1.
  int code_index(System s, std::string_view code) const;
};

/// One satellite's observations in an epoch: values [first, first + count) of ObsEpoch::values,
/// in the order of the header's codes for its system.
struct SatelliteObservations {
  SatelliteId sat;
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  std::size_t line = 0;  ///< 1-based line of the record's (first) line
};

/// One epoch record as read: observations (flags 0, 1), an event with its header records
/// (2..5), or cycle-slip records (6).
struct ObsEpoch {
  Time time;             ///< receiver time tag, GPST; meaningful when has_time
  bool has_time = true;  ///< false for an event whose epoch fields are blank (flags 2..5 allow it)
  EpochFlag flag = EpochFlag::ok;
  double receiver_clock_offset_s = std::numeric_limits<double>::quiet_NaN();  ///< when given
  std::vector<SatelliteObservations> satellites;
  std::vector<ObsValue> values;
  std::vector<std::string> header_records;  ///< flags 2..5: the records that followed, as read
  std::size_t line = 0;  ///< 1-based line of the epoch line

  /// Flags 0 and 1: the epoch holds observations.
  bool has_observations() const { return flag == EpochFlag::ok || flag == EpochFlag::power_failure; }
  /// The value of a satellite's observation at code index `code` (ObsHeader::code_index); null
  /// when the record is shorter or the index is -1.
  const ObsValue* value(const SatelliteObservations& s, int code) const {
    if (code < 0 || static_cast<std::uint32_t>(code) >= s.count) return nullptr;
    return &values[s.first + static_cast<std::uint32_t>(code)];
  }
  void clear();
};

}  // namespace attcal::gnss
