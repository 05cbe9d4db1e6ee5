// SPDX-License-Identifier: MIT
#pragma once
// $PASHR attitude sentence (FORMATS.md §2.1; examples/pashr.txt):
//   $PASHR,hhmmss.sss,HHH.HH,T,RRR.RR,PPP.PP,heave,roll_sd,pitch_sd,head_sd,flag1[,flag2]*hh
// Vendors: Applanix POS MV, Trimble, NovAtel SPAN (flag2 only from firmware 7.03), SBG (PASHR
// and WASSP), OxTS: same angle fields; empty fields are absent angles.
//
// Which $PASHR is attitude: field 1 is a time "hhmmss.ss[s]" or field 3 is "T" (pynmea2
// ASHRATT / gpsd rule, FORMATS.md §2.1). Ashtech responses ($PASHR,LTN,...; $PASHR,HPR,...)
// are "not an attitude sentence". "$PASHR,,,T,,,..." (SBG invalid frame) is an "invalid
// attitude frame".
//
// Mapping to the marine convention: none needed.
//   time     UTC time of day (own_time = time_of_day); the date comes from elsewhere.
//   heading  true, clockwise, [0, 360].
//   roll     POS MV outputs in its vessel frame (x fwd, y stbd, z down), where -5 deg roll is
//            "port edge lower" (POSMV5 p.2-31): + = starboard down = the marine sign. Trimble
//            and NovAtel state no sign; the same mapping is applied and a sensor that differs
//            is described with SensorConvention::flip_roll. POS MV can also output TSS roll
//            (RollDefinition::tss).
//   pitch    bow up (POS MV).
// Heave, accuracies and the flags (vendor-specific, Applanix and SBG IMU flags are inverse)
// are not interpreted.

#include "attcal/io/nmea_sentence.hpp"
#include "sensor_record.hpp"

namespace attcal::io::detail {

/// Decodes a framed $PASHR sentence into r (kind attitude, or other with its reason).
void decode_pashr(const NmeaSentence& s, SensorRecord& r);

}  // namespace attcal::io::detail
