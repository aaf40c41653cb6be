#pragma once
// A mapper's acknowledged uplink of scans to the map_publisher (issue 6: "kept and forwarded
// later when the mapper is out of range"). Scans wait in a ScanForwarder; up to `window` are
// in flight; the map_publisher's ScanAck drops them for good. An ack overdue means the link
// is down (out of range, or the publisher restarting): the scans in flight go back to the
// front of the queue, in order, and the uplink probes with one scan per timeout until an
// ack comes back, so an outage costs one frame per timeout instead of a flood. Sans-IO.
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "centibots/mapping/scan_forwarder.hpp"
#include "centibots/mapping/scan_message.hpp"

namespace centibots::mapping {

struct ScanUplinkParams {
  /// scans in flight at once while the link is up
  std::size_t window = 8;
  /// an unacknowledged scan is taken back after this long (sim seconds)
  double ack_timeout_s = 3.0;
  /// scans kept for later at most (the oldest go first beyond it)
  std::size_t capacity = 20000;
};

struct ScanUplinkStats {
  std::uint64_t pushed = 0;
  std::uint64_t transmitted = 0;  ///< frames handed to the radio, retransmissions included
  std::uint64_t retransmitted = 0;
  std::uint64_t acked = 0;
  std::uint64_t dropped = 0;  ///< beyond capacity
  std::uint64_t timeouts = 0;
};

class ScanUplink {
 public:
  explicit ScanUplink(ScanUplinkParams params = {});

  void push(ScanMessage scan);
  /// The scans to transmit now (overdue ones first go back to the queue). The caller sends
  /// them; a send the radio refused is simply timed out later.
  std::vector<ScanMessage> to_send(double now_s);
  /// The publisher has these; unknown sequences (acks of a retransmitted copy) are ignored.
  void on_ack(const std::vector<std::uint32_t>& sequences);

  /// Nothing queued and nothing in flight: the publisher has every scan pushed so far.
  [[nodiscard]] bool idle() const { return forwarder_.queued() == 0 && in_flight_.empty(); }
  /// False after a timeout, until the next ack.
  [[nodiscard]] bool link_up() const { return link_up_; }
  [[nodiscard]] std::size_t queued() const { return forwarder_.queued(); }
  [[nodiscard]] std::size_t in_flight() const { return in_flight_.size(); }
  [[nodiscard]] ScanUplinkStats stats() const;

 private:
  struct Flight {
    ScanMessage scan;
    double sent_s = 0.0;
  };
  ScanUplinkParams params_;
  ScanForwarder forwarder_;
  std::map<std::uint32_t, Flight> in_flight_;
  /// sequences transmitted before that came back to the queue (counted as retransmissions)
  std::set<std::uint32_t> sent_before_;
  bool link_up_ = true;
  ScanUplinkStats stats_;
};

}  // namespace centibots::mapping
