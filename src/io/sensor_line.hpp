// SPDX-License-Identifier: MIT
#pragma once
// Decoding one line of a sensor log in any format: logger tag, framing, the format's decoder.
// Shared by the log reader (sensor_log.cpp) and the corrector (sensor_correct.cpp).

#include <optional>
#include <string>
#include <string_view>

#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/sensor_log.hpp"
#include "logger_tag.hpp"
#include "sensor_csv.hpp"
#include "sensor_record.hpp"

namespace attcal::io::detail {

class SensorLineDecoder {
 public:
  /// `source` names the text in errors; it must outlive the decoder.
  SensorLineDecoder(const SensorReadOptions& options, const std::string& source);

  /// Decodes one line (without line end; 1-based number) into its tag and record. Every
  /// rejection is a reason in record.reject; throws InputError only for an unusable CSV header.
  void decode(std::string_view line, std::size_t line_number, TaggedLine& tagged, SensorRecord& record);

 private:
  void decode_nmea(std::string_view sentence, SensorRecord& record);

  SensorFormat format_;
  const std::string& source_;
  LoggerTagReader tags_;
  NmeaSentence sentence_;
  std::optional<SensorCsvLayout> csv_;
};

}  // namespace attcal::io::detail
