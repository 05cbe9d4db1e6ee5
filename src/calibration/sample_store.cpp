// SPDX-License-Identifier: MIT
#include "attcal/calibration/sample_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cstring>
#include <type_traits>
#include <utility>

#include "attcal/core/error.hpp"

namespace attcal::calibration {
namespace {

// The file holds the samples' bytes as they are in memory: it is read back by the process that
// wrote it, never by another.
static_assert(std::is_trivially_copyable_v<SensorAngles> && sizeof(SensorAngles) == 32);

// Samples written at once (256 KiB).
constexpr std::size_t kWriteChunk = 8192;

std::string with_errno(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

}  // namespace

struct SampleStore::Spill {
  int fd = -1;
  std::string path;  // as created, for messages (removed from its folder at once)
  std::size_t written = 0;
  std::vector<SensorAngles> pending;  // appended after the written ones

  ~Spill() {
    if (fd >= 0) ::close(fd);
  }

  void write_pending() {
    const char* bytes = reinterpret_cast<const char*>(pending.data());
    std::size_t left = pending.size() * sizeof(SensorAngles);
    off_t at = static_cast<off_t>(written * sizeof(SensorAngles));
    while (left > 0) {
      const ssize_t n = ::pwrite(fd, bytes, left, at);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw InputError(path, 0, with_errno("cannot write the sensor's samples to this temporary file"));
      bytes += n;
      at += n;
      left -= static_cast<std::size_t>(n);
    }
    written += pending.size();
    pending.clear();
  }

  // Samples [first, first + out.size()) of the store into out.
  void read(std::size_t first, std::span<SensorAngles> out) const {
    const std::size_t from_file = first < written ? std::min(out.size(), written - first) : 0;
    char* bytes = reinterpret_cast<char*>(out.data());
    std::size_t left = from_file * sizeof(SensorAngles);
    off_t at = static_cast<off_t>(first * sizeof(SensorAngles));
    while (left > 0) {
      const ssize_t n = ::pread(fd, bytes, left, at);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw InputError(path, 0, with_errno("cannot read the sensor's samples back from this temporary file"));
      if (n == 0) throw InputError(path, 0, "cannot read the sensor's samples back from this temporary file: it is shorter than written");
      bytes += n;
      at += n;
      left -= static_cast<std::size_t>(n);
    }
    const std::size_t pending_first = first + from_file - written;  // 0 when the file part was read
    std::copy_n(pending.begin() + static_cast<std::ptrdiff_t>(pending_first), out.size() - from_file,
                out.begin() + static_cast<std::ptrdiff_t>(from_file));
  }
};

std::vector<SensorAngles> sensor_angles(std::span<const attitude::AttitudeSample> samples) {
  std::vector<SensorAngles> out;
  out.reserve(samples.size());
  for (const attitude::AttitudeSample& s : samples) out.push_back(sensor_angles(s));
  return out;
}

SampleStore::SampleStore() = default;
SampleStore::SampleStore(std::vector<SensorAngles> samples) : memory_(std::move(samples)) {}
SampleStore::SampleStore(SampleStore&&) noexcept = default;
SampleStore& SampleStore::operator=(SampleStore&&) noexcept = default;
SampleStore::~SampleStore() = default;

SampleStore SampleStore::spilled_to(const std::filesystem::path& directory) {
  auto spill = std::make_unique<Spill>();
  std::string name = (directory / "attcal-samples-XXXXXX").string();
  spill->fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (spill->fd < 0) {
    throw InputError(directory.string(), 0, with_errno("cannot create a temporary file for the sensor's samples in this folder"));
  }
  // Removed from the folder at once: the file lives while it is open, and no run leaves it behind.
  ::unlink(name.c_str());
  spill->path = std::move(name);
  spill->pending.reserve(kWriteChunk);
  SampleStore store;
  store.spill_ = std::move(spill);
  return store;
}

void SampleStore::push_back(const SensorAngles& sample) {
  if (!spill_) {
    memory_.push_back(sample);
    return;
  }
  spill_->pending.push_back(sample);
  if (spill_->pending.size() == kWriteChunk) spill_->write_pending();
}

void SampleStore::reserve(std::size_t samples) {
  if (!spill_) memory_.reserve(samples);
}

std::size_t SampleStore::size() const { return spill_ ? spill_->written + spill_->pending.size() : memory_.size(); }

SampleWindow::SampleWindow(const SampleStore& store, std::size_t read_chunk)
    : store_(&store), size_(store.size()), read_chunk_(std::max<std::size_t>(read_chunk, 1)) {
  if (!store.spilled()) view_ = store.memory_;
}

// The window becomes [released_, end), end past i: the samples it held from released_ on are
// moved to the front of the buffer, the rest read after them.
const SensorAngles& SampleWindow::load(std::size_t i) {
  assert(store_->spilled() && i < size_ && i >= released_);
  const std::size_t held_end = first_ + view_.size();
  const std::size_t kept = released_ < held_end ? held_end - released_ : 0;
  const std::size_t from = released_ + kept;  // <= i: i is past what the window holds
  const std::size_t end = std::min(size_, i + 1 + read_chunk_);
  if (kept > 0) {
    std::move(view_.end() - static_cast<std::ptrdiff_t>(kept), view_.end(), buffer_.begin());
  }
  if (buffer_.size() < end - released_) buffer_.resize(end - released_);
  store_->spill_->read(from, std::span<SensorAngles>(buffer_).subspan(kept, end - from));
  first_ = released_;
  view_ = std::span<const SensorAngles>(buffer_).first(end - released_);
  return view_[i - first_];
}

}  // namespace attcal::calibration
