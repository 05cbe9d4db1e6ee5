// SPDX-License-Identifier: MIT
#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace attcal::cli {
namespace {

constexpr std::chrono::milliseconds kQuietFor{2000};  // nothing is shown before
constexpr std::chrono::milliseconds kRedraw{250};

}  // namespace

Progress::Progress(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {
  if (enabled_) thread_ = std::thread([this] { draw_loop(); });
}

Progress::~Progress() {
  if (!enabled_) return;
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (drawn_) std::fputs("\r\033[K", stderr);  // erase the line
}

trial::StreamOptions Progress::stream_options() {
  trial::StreamOptions o;
  if (!enabled_) return o;
  o.progress = [this](const trial::StreamProgress& p) {
    std::lock_guard lock(mutex_);
    bytes_read_ = p.bytes_read;
    bytes_total_ = p.bytes_total;
    if (p.bytes_total > 0 && p.bytes_read >= p.bytes_total) stage_ = "computing the diagnostics";
  };
  return o;
}

void Progress::stage(const std::string& what) {
  std::lock_guard lock(mutex_);
  stage_ = what;
  bytes_total_ = 0;
}

void Progress::draw_loop() {
  std::unique_lock lock(mutex_);
  if (wake_.wait_for(lock, kQuietFor, [this] { return done_; })) return;
  while (!done_) {
    draw();
    wake_.wait_for(lock, kRedraw, [this] { return done_; });
  }
}

void Progress::draw() {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (bytes_total_ > 0 && bytes_read_ < bytes_total_) {
    std::fprintf(stderr, "\r\033[Kattcal: %s %3.0f %% of %.0f MB (%.0f s)", stage_.c_str(),
                 100.0 * static_cast<double>(bytes_read_) / static_cast<double>(bytes_total_),
                 static_cast<double>(bytes_total_) / 1e6, elapsed_s);
  } else {
    std::fprintf(stderr, "\r\033[Kattcal: %s (%.0f s)", stage_.c_str(), elapsed_s);
  }
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace attcal::cli
