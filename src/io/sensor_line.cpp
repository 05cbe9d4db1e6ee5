// SPDX-License-Identifier: MIT
#include "sensor_line.hpp"

#include "hdt.hpp"
#include "pashr.hpp"
#include "prdid.hpp"
#include "psxn.hpp"
#include "tss1.hpp"

namespace attcal::io::detail {
namespace {

bool is_blank(std::string_view line) {
  for (char c : line) {
    if (c != ' ' && c != '\t') return false;
  }
  return true;
}

}  // namespace

SensorLineDecoder::SensorLineDecoder(const SensorReadOptions& options, const std::string& source)
    : format_(options.format), source_(source), tags_(options.time_scale) {}

void SensorLineDecoder::decode_nmea(std::string_view sentence, SensorRecord& r) {
  const NmeaFrameError e = NmeaSentence::parse(sentence, sentence_);
  if (e != NmeaFrameError::none) {
    r.reject = to_string(e);
    return;
  }
  r.checksum_present = sentence_.checksum_present();
  const std::string_view type = sentence_.type();
  if (type == "PSXN") {
    decode_psxn(sentence_, r);
  } else if (type == "HDT") {
    decode_hdt(sentence_, r);
  } else if (type == "PASHR") {
    decode_pashr(sentence_, r);
  } else if (type == "PRDID") {
    decode_prdid(sentence_, r);
  } else if (type == "PHTRO" || type == "PHOCT") {
    r.reject = "unsupported attitude sentence";  // iXblue: FORMATS.md §2.6, not read yet
  } else {
    r.reject = kNotAttitude;
  }
}

void SensorLineDecoder::decode(std::string_view line, std::size_t line_number, TaggedLine& tagged,
                               SensorRecord& r) {
  r = SensorRecord{};
  tagged = TaggedLine{};
  tagged.record = line;
  if (is_blank(line)) {
    r.reject = "blank line";
    return;
  }
  if (format_ == SensorFormat::csv) {
    if (line.front() == '#') {
      r.reject = "comment line";
    } else if (!csv_) {
      csv_ = SensorCsvLayout::from_header(line, source_, line_number);
      r.kind = RecordKind::layout;
    } else {
      csv_->decode_row(line, r);
    }
    return;
  }
  const bool nmea = format_ == SensorFormat::nmea;
  tagged = tags_.split(line, nmea ? '$' : ':');
  if (tagged.bad_tag) {
    r.reject = "bad time tag";
  } else if (nmea) {
    decode_nmea(tagged.record, r);
  } else {
    decode_tss1(tagged.record, r);
  }
}

}  // namespace attcal::io::detail
