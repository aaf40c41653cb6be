#include "centibots/mapping/scan_forwarder.hpp"

namespace centibots::mapping {

void ScanForwarder::push(ScanMessage scan) {
  queue_.push_back(std::move(scan));
  while (queue_.size() > capacity_) {
    queue_.pop_front();
    ++dropped_;
  }
}

std::vector<ScanMessage> ScanForwarder::take_ready(bool publisher_reachable, std::size_t max_count) {
  std::vector<ScanMessage> out;
  if (!publisher_reachable) return out;
  while (!queue_.empty() && out.size() < max_count) {
    out.push_back(std::move(queue_.front()));
    queue_.pop_front();
  }
  return out;
}

void ScanForwarder::requeue_front(std::vector<ScanMessage> scans) {
  for (auto it = scans.rbegin(); it != scans.rend(); ++it) queue_.push_front(std::move(*it));
  while (queue_.size() > capacity_) {
    queue_.pop_front();
    ++dropped_;
  }
}

}  // namespace centibots::mapping
