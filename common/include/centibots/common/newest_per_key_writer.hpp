#pragma once
// Hands values to a writer thread, keeping only the newest value per key that is not yet
// written. sim_world uses it for everything it sends each tick (robot states, the clock): a
// DDS write waits for the participant's send lock, and with 200 robot processes on 2 cores
// the holder is often off the CPU, so writing in the simulation loop made it run at a
// fraction of real time (measured 13 to 47 ms a write; 0.2 to 1.9 s of a wall second in
// the clock phase). Each value is a level, not an event — the latest odometry, battery,
// clock — so replacing an older unwritten one loses nothing the newer one lacks.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <utility>

namespace centibots {

template <typename Key, typename Value>
class NewestPerKeyWriter {
 public:
  using Write = std::function<void(const Key&, const Value&)>;

  /// `write` runs on the writer thread, one value at a time, never under the queue's lock.
  explicit NewestPerKeyWriter(Write write) : write_(std::move(write)), thread_([this] { run(); }) {}
  /// Stops the thread; values not yet written are dropped (they do not matter once the
  /// sender stops).
  ~NewestPerKeyWriter() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  NewestPerKeyWriter(const NewestPerKeyWriter&) = delete;
  NewestPerKeyWriter& operator=(const NewestPerKeyWriter&) = delete;

  /// Queues `value` for `key`, replacing a queued older one.
  void post(const Key& key, Value value) {
    {
      std::lock_guard lock(mutex_);
      auto [it, fresh] = pending_.insert_or_assign(key, std::move(value));
      if (!fresh) ++coalesced_;
    }
    cv_.notify_one();
  }
  /// Values written, and values replaced by a newer one before they could be written.
  [[nodiscard]] std::uint64_t written() const {
    std::lock_guard lock(mutex_);
    return written_;
  }
  [[nodiscard]] std::uint64_t coalesced() const {
    std::lock_guard lock(mutex_);
    return coalesced_;
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (true) {
      cv_.wait(lock, [&] { return stop_ || !pending_.empty(); });
      if (stop_) return;
      std::map<Key, Value> batch;
      batch.swap(pending_);
      lock.unlock();
      for (const auto& [key, value] : batch) write_(key, value);
      lock.lock();
      written_ += batch.size();
    }
  }

  Write write_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<Key, Value> pending_;
  bool stop_ = false;
  std::uint64_t written_ = 0;
  std::uint64_t coalesced_ = 0;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace centibots
