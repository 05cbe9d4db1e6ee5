// SPDX-License-Identifier: MIT
#include "attcal/io/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "attcal/core/error.hpp"

namespace attcal::io {

std::string read_text_file(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) text.append(buf, n);
  if (std::ferror(f.get())) throw InputError(path, 0, "read error");
  return text;
}

FileLines::FileLines(const std::string& path, std::size_t block_bytes)
    : path_(path), file_(std::fopen(path.c_str(), "rb"), &std::fclose), buffer_(block_bytes > 0 ? block_bytes : 1) {
  if (!file_) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
}

bool FileLines::fill() {
  if (at_end_) return false;
  if (begin_ > 0) {  // keep the unread tail at the front
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(2 * buffer_.size());  // a line longer than the block
  const std::size_t n = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
  if (n == 0) {
    if (std::ferror(file_.get())) throw InputError(path_, 0, "read error");
    at_end_ = true;
    return false;
  }
  end_ += n;
  bytes_read_ += n;
  return true;
}

bool FileLines::next(std::string_view& line) {
  std::size_t searched = begin_;  // bytes before it hold no line end
  while (true) {
    const char* const base = buffer_.data();
    if (const void* eol = std::memchr(base + searched, '\n', end_ - searched)) {
      const auto end = static_cast<std::size_t>(static_cast<const char*>(eol) - base);
      line = std::string_view(base + begin_, end - begin_);
      begin_ = end + 1;
      break;
    }
    const std::size_t unread = end_ - begin_;
    if (!fill()) {
      if (begin_ == end_) return false;
      line = std::string_view(buffer_.data() + begin_, end_ - begin_);  // the last line, without a line end
      begin_ = end_;
      break;
    }
    searched = begin_ + unread;
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ++number_;
  return true;
}

}  // namespace attcal::io
