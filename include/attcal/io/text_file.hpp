// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Reading input files whole, and walking their lines without copies.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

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

/// The lines of a file, exactly as LineCursor gives those of its text, read in blocks: memory is
/// one block (grown to the longest line when a line is longer), never the whole file.
class FileLines {
 public:
  static constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

  /// Opens the file. Throws InputError(path, 0, ...) when it cannot be opened.
  explicit FileLines(const std::string& path, std::size_t block_bytes = kBlockBytes);

  /// The next line without its line end, valid until the next call; false at the end of the
  /// file. Throws InputError(path, 0, "read error") when reading fails.
  bool next(std::string_view& line);
  /// Number of the line last returned by next().
  std::size_t number() const { return number_; }
  const std::string& path() const { return path_; }
  /// Bytes of the file behind the lines returned so far.
  std::uint64_t bytes_consumed() const { return bytes_read_ - (end_ - begin_); }

 private:
  // Reads more bytes behind the unread ones; false at the end of the file.
  bool fill();

  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;  // unread bytes are buffer_[begin_, end_)
  std::size_t end_ = 0;
  bool at_end_ = false;
  std::size_t number_ = 0;
  std::uint64_t bytes_read_ = 0;
};

}  // namespace attcal::io
