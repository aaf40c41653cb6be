#pragma once
// Store-and-forward of scans (issue 6): a mapper out of radio range of the map_publisher
// keeps its scans and forwards them, oldest first and each once, when the link comes back.
// The paper's mappers likewise explored beyond the mesh and reported later (section 2).
// Sans-IO: the caller says whether the publisher is reachable and sends what it is given.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "centibots/mapping/scan_message.hpp"

namespace centibots::mapping {

class ScanForwarder {
 public:
  /// at most `capacity` scans are kept; beyond it the oldest are dropped (and counted)
  explicit ScanForwarder(std::size_t capacity = 20000) : capacity_(capacity) {}

  void push(ScanMessage scan);
  /// Everything queued, in the order pushed, when `publisher_reachable`; nothing otherwise.
  /// Returned scans leave the queue, so each is forwarded once.
  std::vector<ScanMessage> take_ready(bool publisher_reachable, std::size_t max_count = SIZE_MAX);
  /// Puts scans whose send failed back at the front, keeping their order.
  void requeue_front(std::vector<ScanMessage> scans);

  [[nodiscard]] std::size_t queued() const { return queue_.size(); }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }

 private:
  std::size_t capacity_;
  std::deque<ScanMessage> queue_;
  std::uint64_t dropped_ = 0;
};

}  // namespace centibots::mapping
