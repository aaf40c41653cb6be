#include "centibots/mapping/scan_uplink.hpp"

#include <algorithm>

namespace centibots::mapping {

ScanUplink::ScanUplink(ScanUplinkParams params)
    : params_(params), forwarder_(std::max<std::size_t>(1, params.capacity)) {}

void ScanUplink::push(ScanMessage scan) {
  ++stats_.pushed;
  forwarder_.push(std::move(scan));
}

std::vector<ScanMessage> ScanUplink::to_send(double now_s) {
  // Overdue scans back to the front, in sequence order (the map keeps them sorted).
  std::vector<ScanMessage> overdue;
  for (auto it = in_flight_.begin(); it != in_flight_.end();) {
    if (now_s - it->second.sent_s >= params_.ack_timeout_s) {
      sent_before_.insert(it->first);
      overdue.push_back(std::move(it->second.scan));
      it = in_flight_.erase(it);
    } else {
      ++it;
    }
  }
  if (!overdue.empty()) {
    ++stats_.timeouts;
    link_up_ = false;
    forwarder_.requeue_front(std::move(overdue));
  }
  const std::size_t window = link_up_ ? std::max<std::size_t>(1, params_.window) : 1;
  if (in_flight_.size() >= window) return {};
  auto out = forwarder_.take_ready(true, window - in_flight_.size());
  for (const ScanMessage& s : out) {
    in_flight_[s.sequence] = Flight{s, now_s};
    ++stats_.transmitted;
    if (sent_before_.erase(s.sequence) != 0) ++stats_.retransmitted;
  }
  return out;
}

void ScanUplink::on_ack(const std::vector<std::uint32_t>& sequences) {
  for (std::uint32_t seq : sequences) {
    if (in_flight_.erase(seq) != 0) {
      ++stats_.acked;
      link_up_ = true;
    }
  }
}

ScanUplinkStats ScanUplink::stats() const {
  ScanUplinkStats s = stats_;
  s.dropped = forwarder_.dropped();
  return s;
}

}  // namespace centibots::mapping
