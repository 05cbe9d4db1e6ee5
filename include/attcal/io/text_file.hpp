// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Reading input files whole, and walking their lines without copies.

#include <cstddef>
#include <string>
#include <string_view>

namespace attcal::io {

/// The bytes of a file. Throws InputError(path, 0, ...) when it cannot be opened or read.
std::string read_text_file(const std::string& path);

/// Iterates the lines of a text: LF or CRLF line ends (mixed allowed), a last line without a
/// line end included. Line numbers are 1-based.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}

  /// The next line without its line end; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t eol = text_.find('\n', pos_);
    const std::size_t end = eol == std::string_view::npos ? text_.size() : eol;
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  /// Number of the line last returned by next().
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

}  // namespace attcal::io
