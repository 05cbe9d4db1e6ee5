// SPDX-License-Identifier: MIT
#pragma once
// Kongsberg Seatex $PSXN (FORMATS.md §2.5; SP320 pp.110-112; examples/psxn.txt):
//   $PSXN,20,horiz-qual,hgt-qual,head-qual,rp-qual*hh   0 normal, 1 reduced, 2 invalid
//   $PSXN,23,roll,pitch,head,heave*hh                   degrees; heave (m, + down) not read
// $PSXN,23 carries no time: its time is the logger's tag.
//
// Mapping to the marine convention: none needed. Roll + port up is starboard down (the same
// rotation, FORMATS.md §5.1), pitch + bow up, heading true.
//
// Quality: a $PSXN,20 qualifies the $PSXN,23 records after it, until the next $PSXN,20.
// head-qual 2 voids their heading, rp-qual 2 their roll and pitch (set NaN, counted); 1
// (reduced performance) is accepted. The other messages (21 restart, 22 gyro calibration,
// 24 rates, 26, ...) are "not an attitude sentence".

#include "attcal/io/nmea_sentence.hpp"
#include "sensor_record.hpp"

namespace attcal::io::detail {

/// Decodes a framed $PSXN sentence into r (kind attitude, quality, or other with its reason).
void decode_psxn(const NmeaSentence& s, SensorRecord& r);

}  // namespace attcal::io::detail
