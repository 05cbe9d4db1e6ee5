// SPDX-License-Identifier: MIT
#include "tss1.hpp"

namespace attcal::io::detail {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex(char c) { return is_digit(c) || (c >= 'A' && c <= 'F') || (c >= 'a' && c <= 'f'); }

// A sign column followed by four digits (columns given 0-based): hundredths, signed.
bool signed_hundredths(std::string_view rec, std::size_t sign_col, int& value) {
  const char sign = rec[sign_col];
  if (sign != ' ' && sign != '-') return false;
  int v = 0;
  for (std::size_t i = sign_col + 1; i < sign_col + 5; ++i) {
    if (!is_digit(rec[i])) return false;
    v = v * 10 + (rec[i] - '0');
  }
  value = sign == '-' ? -v : v;
  return true;
}

}  // namespace

void decode_tss1(std::string_view rec, SensorRecord& r) {
  if (rec.empty() || rec.front() != ':') {
    r.reject = "not a TSS1 record";
    return;
  }
  r.kind = RecordKind::attitude;
  if (rec.size() != kTss1Length) {
    r.reject = rec.size() < kTss1Length ? kTruncated : std::string_view("wrong TSS1 record length");
    return;
  }
  int heave = 0, roll = 0, pitch = 0;
  bool ok = rec[7] == ' ' && rec[19] == ' ';
  for (std::size_t i = 1; i < 7; ++i) ok = ok && is_hex(rec[i]);
  ok = ok && signed_hundredths(rec, 8, heave) && signed_hundredths(rec, 14, roll) &&
       signed_hundredths(rec, 20, pitch);
  const char status = rec[13];
  const bool settled = status == ' ' || status == 'U' || status == 'G' || status == 'H' || status == 'F';
  const bool settling = status == 'u' || status == 'g' || status == 'h' || status == 'f';
  if (!ok || !(settled || settling)) {
    r.reject = "malformed TSS1 record";
    return;
  }
  r.roll_deg = roll / 100.0;
  r.pitch_deg = pitch / 100.0;
  r.roll_text = rec.substr(14, 5);
  r.pitch_text = rec.substr(20, 5);
  check_attitude_ranges(r);
  if (r.reject.empty() && settling) {
    r.reject = "sensor settling";
    r.rejected_by_status = true;
  }
}

}  // namespace attcal::io::detail
