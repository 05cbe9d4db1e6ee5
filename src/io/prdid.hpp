// SPDX-License-Identifier: MIT
#pragma once
// Teledyne RDI $PRDID (FORMATS.md §2.3; examples/prdid.txt):
//   $PRDID,PPP.PP,RRR.RR,HHH.HH*hh   -- the order is pitch, roll, heading; degrees; no time.
//
// Mapping to the marine convention: none needed. Roll + port up (QPS: "positive heeling to
// starboard") is starboard down, pitch + bow up, heading true. POS MV can output it with TSS
// roll (RollDefinition::tss). A heading outside [0, 360] (SBG's 366.91) is rejected.

#include "attcal/io/nmea_sentence.hpp"
#include "sensor_record.hpp"

namespace attcal::io::detail {

/// Decodes a framed $PRDID sentence into r (kind attitude, or other with its reason).
void decode_prdid(const NmeaSentence& s, SensorRecord& r);

}  // namespace attcal::io::detail
