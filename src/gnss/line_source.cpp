// SPDX-License-Identifier: MIT
#include "line_source.hpp"

#include <cerrno>
#include <cstring>

#include "attcal/core/error.hpp"

namespace attcal::gnss::detail {
namespace {
constexpr std::size_t kChunk = 1 << 20;
}

LineSource::LineSource(std::string_view text) : text_(text) {}

std::unique_ptr<LineSource> LineSource::open_file(const std::string& path) {
  std::unique_ptr<LineSource> s(new LineSource());
  s->file_.reset(std::fopen(path.c_str(), "rb"));
  if (!s->file_) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  s->path_ = path;
  s->eof_ = false;
  s->buffer_.resize(kChunk);
  return s;
}

// Moves the unread rest to the front of the buffer and appends the next chunk; false when
// nothing more could be read.
bool LineSource::refill() {
  if (eof_) return false;
  const std::size_t rest = text_.size() - pos_;
  if (rest > 0 && pos_ > 0) std::memmove(buffer_.data(), text_.data() + pos_, rest);
  if (buffer_.size() < rest + kChunk) buffer_.resize(rest + kChunk);  // a line longer than a chunk
  const std::size_t n = std::fread(buffer_.data() + rest, 1, buffer_.size() - rest, file_.get());
  if (n == 0) {
    if (std::ferror(file_.get())) throw InputError(path_, number_, "read error");
    eof_ = true;
  }
  text_ = std::string_view(buffer_.data(), rest + n);
  pos_ = 0;
  return n > 0;
}

bool LineSource::next(std::string_view& line) {
  if (repeat_) {
    repeat_ = false;
    line = last_;
    return true;
  }
  std::size_t eol = text_.find('\n', pos_);
  while (eol == std::string_view::npos && refill()) eol = text_.find('\n', pos_);
  if (pos_ >= text_.size()) return false;
  const std::size_t begin = pos_;
  const std::size_t end = eol == std::string_view::npos ? text_.size() : eol;
  line = text_.substr(pos_, end - pos_);
  unterminated_ = eol == std::string_view::npos;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end == text_.size() ? end : end + 1;
  consumed_ += pos_ - begin;
  ++number_;
  last_ = line;
  return true;
}

}  // namespace attcal::gnss::detail
