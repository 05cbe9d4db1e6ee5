// SPDX-License-Identifier: MIT
#pragma once
// A bounded queue between the threads of a streamed run: producers put items in order and close
// it, or fail it with their exception; the consumer takes them in order. Either end may cancel
// it, which releases both.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <utility>

namespace attcal::trial::detail {

template <typename T>
class Channel {
 public:
  explicit Channel(std::size_t capacity) : capacity_(capacity > 0 ? capacity : 1) {}

  /// Waits for room; false when the channel was cancelled (the item is dropped).
  bool put(T item) {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return cancelled_ || items_.size() < capacity_; });
    if (cancelled_) return false;
    items_.push_back(std::move(item));
    ready_.notify_one();
    return true;
  }

  /// No more items.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_all();
  }

  /// No more items: the producer failed with `error`, rethrown by take() after the items put
  /// before it.
  void fail(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    error_ = std::move(error);
    closed_ = true;
    ready_.notify_all();
  }

  /// Waits for the next item; false at the end (closed and empty) or when cancelled. Rethrows a
  /// producer's failure.
  bool take(T& item) {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return cancelled_ || closed_ || !items_.empty(); });
    if (cancelled_) return false;
    if (items_.empty()) {
      if (error_) std::rethrow_exception(error_);
      return false;
    }
    item = std::move(items_.front());
    items_.pop_front();
    room_.notify_one();
    return true;
  }

  /// Releases every waiting put() and take(); later ones return false at once.
  void cancel() {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
    items_.clear();
    room_.notify_all();
    ready_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable room_, ready_;
  std::deque<T> items_;
  std::size_t capacity_;
  bool closed_ = false;
  bool cancelled_ = false;
  std::exception_ptr error_;
};

}  // namespace attcal::trial::detail
