// SPDX-License-Identifier: MIT
#pragma once
// $--HDT true heading (FORMATS.md §2.4; examples/hdt.txt): $--HDT,x.x,T*hh, any talker (HE
// gyrocompass, GP/IN Seapath, ...). Heading only, degrees clockwise from true north; no time.
// An empty heading ($GPHDT,,T: SBG's invalid frame) is an "invalid attitude frame".

#include "attcal/io/nmea_sentence.hpp"
#include "sensor_record.hpp"

namespace attcal::io::detail {

/// Decodes a framed $--HDT sentence into r (kind attitude, or other with its reason).
void decode_hdt(const NmeaSentence& s, SensorRecord& r);

}  // namespace attcal::io::detail
