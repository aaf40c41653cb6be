#pragma once
// A transport decorator that hands received frames over on the caller's thread: frames the
// wrapped transport delivers (from a DDS listener thread) wait in a queue until pump(). A
// robot brain, a dispatcher and the commander are single-threaded state machines driven by
// step(now); their radio handlers must not run concurrently with step (brain.hpp).
#include <deque>
#include <memory>
#include <mutex>

#include "centibots/common/radio.hpp"

namespace centibots::radio {

class QueuedTransport final : public Transport {
 public:
  /// Frames beyond `max_queued` are dropped (counted): a stalled consumer must not grow
  /// without bound.
  explicit QueuedTransport(Transport& inner, std::size_t max_queued = 4096)
      : inner_(inner), max_queued_(max_queued) {
    inner_.set_receiver([this](const Frame& f) {
      std::lock_guard lock(mutex_);
      if (queue_.size() >= max_queued_) {
        ++dropped_;
        return;
      }
      queue_.push_back(f);
    });
  }
  ~QueuedTransport() override { inner_.set_receiver({}); }
  QueuedTransport(const QueuedTransport&) = delete;
  QueuedTransport& operator=(const QueuedTransport&) = delete;

  [[nodiscard]] int address() const override { return inner_.address(); }
  bool transmit(const Frame& frame) override { return inner_.transmit(frame); }
  void set_receiver(std::function<void(const Frame&)> receiver) override { receiver_ = std::move(receiver); }

  /// Delivers every queued frame to the receiver, on this thread; returns how many.
  std::size_t pump() {
    std::deque<Frame> batch;
    {
      std::lock_guard lock(mutex_);
      batch.swap(queue_);
    }
    if (receiver_)
      for (const auto& f : batch) receiver_(f);
    return batch.size();
  }
  [[nodiscard]] std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  Transport& inner_;
  std::size_t max_queued_;
  mutable std::mutex mutex_;
  std::deque<Frame> queue_;
  std::uint64_t dropped_ = 0;
  std::function<void(const Frame&)> receiver_;
};

}  // namespace centibots::radio
