// SPDX-License-Identifier: MIT
#pragma once
// A progress line on standard error for runs that take longer than about two seconds (reading
// the inputs, in percent of their bytes; then the diagnostics; then writing the outputs), shown
// only when standard error is a terminal and the command was not given --quiet, redrawn a few
// times a second and erased when the run ends.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "attcal/trial/trial_stream.hpp"

namespace attcal::cli {

class Progress {
 public:
  /// quiet: the command's --quiet. Nothing is shown when it is set or stderr is not a terminal.
  explicit Progress(bool quiet);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Options for a streamed run that report its reading here.
  trial::StreamOptions stream_options();
  /// The run has moved on to `what` ("writing the outputs").
  void stage(const std::string& what);

 private:
  void draw_loop();
  void draw();

  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  bool drawn_ = false;
  std::string stage_ = "reading the inputs";
  std::uint64_t bytes_read_ = 0, bytes_total_ = 0;
  std::thread thread_;
};

}  // namespace attcal::cli
