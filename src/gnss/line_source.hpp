// SPDX-License-Identifier: MIT
#pragma once
// The lines of a text in memory or of a file read in chunks (a multi-hour 1 Hz RINEX file is
// streamed, never held whole). A returned line is a view valid until the next call to next();
// repeat() makes the next call return the same line again (one line of look-ahead).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace attcal::gnss::detail {

class LineSource {
 public:
  /// Lines of a text in memory (the text must outlive the source).
  explicit LineSource(std::string_view text);
  /// Lines of a file. Throws InputError(path, 0, ...) when it cannot be opened.
  static std::unique_ptr<LineSource> open_file(const std::string& path);

  /// The next line without its LF or CRLF; false at the end. Throws InputError on a read error.
  bool next(std::string_view& line);
  /// The next call to next() returns the line last returned, again, with the same number.
  void repeat() { repeat_ = true; }
  /// 1-based number of the line last returned.
  std::size_t number() const { return number_; }
  /// The line last returned ended the text without a line end: a file cut short may have cut it.
  bool unterminated() const { return unterminated_; }
  /// Bytes of the lines returned so far, with their line ends.
  std::uint64_t bytes_consumed() const { return consumed_; }

 private:
  LineSource() = default;
  bool refill();

  std::string_view text_;   // memory: the whole text; file: the unread part of buffer_
  std::size_t pos_ = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, &std::fclose};
  std::string path_;
  std::vector<char> buffer_;
  bool eof_ = true;
  bool repeat_ = false;
  bool unterminated_ = false;
  std::string_view last_;
  std::size_t number_ = 0;
  std::uint64_t consumed_ = 0;
};

}  // namespace attcal::gnss::detail
