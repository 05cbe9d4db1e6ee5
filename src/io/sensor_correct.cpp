// SPDX-License-Identifier: MIT
#include "attcal/io/sensor_correct.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "attcal/core/angle.hpp"
#include "sensor_line.hpp"

namespace attcal::io {
namespace {

using detail::SensorRecord;

// How a decimal field is written: "+032.46" is {plus, 3 integer digits zero padded, 2 decimals}.
struct NumberStyle {
  bool plus = false;
  std::size_t padded_width = 0;  // integer digits to zero-pad to; 0 when not padded
  int decimals = 0;
};

NumberStyle style_of(std::string_view text) {
  NumberStyle st;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    st.plus = text.front() == '+';
    text.remove_prefix(1);
  }
  const std::size_t dot = text.find('.');
  const std::size_t integer_digits = dot == std::string_view::npos ? text.size() : dot;
  if (integer_digits > 1 && text.front() == '0') st.padded_width = integer_digits;
  if (dot != std::string_view::npos) st.decimals = static_cast<int>(text.size() - dot - 1);
  return st;
}

// A change of an angle below 1e-9 deg (4 micro-arcseconds) is no change: the conversions'
// round trip (degrees, radians, the convention and back) moves a value by a few ulps, which a
// field written with more decimals than a double keeps would show.
constexpr int kComparedDecimals = 9;

double round_to(double v, int decimals) {
  if (decimals > std::numeric_limits<double>::digits10) return v;  // no more decimals to round
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

std::string format_like(const NumberStyle& st, double value) {
  char digits[64];
  std::snprintf(digits, sizeof digits, "%.*f", st.decimals, std::abs(value));
  std::string_view d(digits);
  const bool zero = d.find_first_not_of("0.") == std::string_view::npos;
  std::string out;
  if (value < 0.0 && !zero) {
    out += '-';
  } else if (st.plus) {
    out += '+';
  }
  const std::size_t integer_digits = std::min(d.find('.'), d.size());
  if (integer_digits < st.padded_width) out.append(st.padded_width - integer_digits, '0');
  out += d;
  return out;
}

// TSS1 angle, |value| <= 90 deg: sign column (' ' or '-') and four digits of hundredths.
std::string format_tss1(double value_deg) {
  const long hundredths = std::lround(value_deg * 100.0);
  char buf[24];
  std::snprintf(buf, sizeof buf, "%c%04ld", hundredths < 0 ? '-' : ' ', std::labs(hundredths));
  return buf;
}

// Whether the hex letters after a line's last '*' are lower case; nullopt without letters.
std::optional<bool> checksum_lower_case(std::string_view line) {
  const std::size_t star = line.rfind('*');
  if (star == std::string_view::npos) return std::nullopt;
  for (char c : line.substr(star + 1)) {
    if (c >= 'a' && c <= 'f') return true;
    if (c >= 'A' && c <= 'F') return false;
  }
  return std::nullopt;
}

struct Edit {
  std::size_t pos = 0, len = 0;
  std::string text;
};

class LineCorrector {
 public:
  LineCorrector(const SensorReadOptions& o, const AngleCorrection& c) : format_(o.format), convention_(o.convention), add_(c) {}

  // Returns false when a corrected angle cannot be written; `line` is then left as it was.
  bool correct(std::string& line, const SensorRecord& r, std::size_t record_pos) {
    const AttitudeAngles reading{deg_to_rad(r.heading_deg), deg_to_rad(r.pitch_deg), deg_to_rad(r.roll_deg)};
    AttitudeAngles m = apply_sensor_convention(reading, convention_);
    m.heading_rad = wrap_two_pi(m.heading_rad + add_.heading_rad);
    m.pitch_rad += add_.pitch_rad;
    m.roll_rad += add_.roll_rad;
    const AttitudeAngles native = remove_sensor_convention(m, convention_);
    edits_.clear();
    const bool ok = edit(line, r.heading_text, r.heading_deg, rad_to_deg(native.heading_rad), true) &&
                    edit(line, r.pitch_text, r.pitch_deg, rad_to_deg(native.pitch_rad), false) &&
                    edit(line, r.roll_text, r.roll_deg, rad_to_deg(native.roll_rad), false);
    if (!ok) return false;
    std::sort(edits_.begin(), edits_.end(), [](const Edit& a, const Edit& b) { return a.pos > b.pos; });
    for (const Edit& e : edits_) line.replace(e.pos, e.len, e.text);
    if (format_ == SensorFormat::nmea && !edits_.empty() && r.checksum_present) rewrite_checksum(line, record_pos);
    return true;
  }

  // Notes the case of a sentence's checksum: the default for digits-only ones.
  void note_checksum_case(std::string_view line) {
    if (const auto lower = checksum_lower_case(line)) lower_case_ = *lower;
  }

 private:
  bool edit(const std::string& line, std::string_view old_text, double old_deg, double new_deg, bool heading) {
    if (old_text.empty()) return true;
    if (std::isnan(new_deg)) return false;
    Edit e;
    e.pos = static_cast<std::size_t>(old_text.data() - line.data());
    e.len = old_text.size();
    if (format_ == SensorFormat::tss1) {
      if (std::lround(new_deg * 100.0) == std::lround(old_deg * 100.0)) return true;
      if (std::abs(new_deg) > 90.0) return false;  // the reader would reject it
      e.text = format_tss1(new_deg);
    } else {
      const NumberStyle st = style_of(old_text);
      // Left as written when the corrected angle rounds to the field's text: within half its
      // last decimal ("360.00" stays as written for a heading of 0).
      const double change = heading ? wrap_180_deg(new_deg - old_deg) : new_deg - old_deg;
      if (std::abs(change) < 0.5 * std::pow(10.0, -std::min(st.decimals, kComparedDecimals))) return true;
      double v = round_to(new_deg, st.decimals);
      if (heading) {
        if (v >= 360.0) v -= 360.0;
      } else if (std::abs(v) > 90.0) {
        return false;  // the reader would reject it
      }
      e.text = format_like(st, v);
    }
    edits_.push_back(std::move(e));
    return true;
  }

  void rewrite_checksum(std::string& line, std::size_t record_pos) const {
    const std::size_t star = line.rfind('*');
    unsigned x = 0;
    for (std::size_t i = record_pos + 1; i < star; ++i) x ^= static_cast<unsigned char>(line[i]);
    const char* digits = checksum_lower_case(line).value_or(lower_case_) ? "0123456789abcdef" : "0123456789ABCDEF";
    line[star + 1] = digits[x >> 4];
    line[star + 2] = digits[x & 0xF];
  }

  SensorFormat format_;
  SensorConvention convention_;
  AngleCorrection add_;
  std::vector<Edit> edits_;
  bool lower_case_ = false;
};

}  // namespace

std::string correct_sensor_log(std::string_view text, const SensorReadOptions& options, const AngleCorrection& add_rad,
                               CorrectionCounts* counts) {
  const std::string source;
  detail::SensorLineDecoder decoder(options, source);
  LineCorrector corrector(options, add_rad);
  CorrectionCounts c;
  std::string out;
  out.reserve(text.size() + text.size() / 16);
  detail::TaggedLine tagged;
  SensorRecord r;
  std::string line;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    const std::size_t end = eol == std::string_view::npos ? text.size() : eol + 1;
    std::string_view content = text.substr(pos, end - pos);
    if (!content.empty() && content.back() == '\n') content.remove_suffix(1);
    if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
    const std::string_view ending = text.substr(pos + content.size(), end - pos - content.size());
    pos = end;
    ++c.lines;
    line.assign(content);
    decoder.decode(line, c.lines, tagged, r);
    const bool attitude = r.kind == detail::RecordKind::attitude && (r.reject.empty() || r.rejected_by_status);
    if (!attitude) {
      ++c.unchanged;
      out += content;
    } else {
      const auto record_pos = static_cast<std::size_t>(tagged.record.data() - line.data());
      if (corrector.correct(line, r, record_pos)) {
        ++c.corrected;
      } else {
        ++c.uncorrectable;
      }
      out += line;
    }
    if (options.format == SensorFormat::nmea) corrector.note_checksum_case(content);
    out += ending;
  }
  if (counts) *counts = c;
  return out;
}

}  // namespace attcal::io
