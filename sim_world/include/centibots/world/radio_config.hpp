#pragma once
// Parameters of the simulated radio medium (the paper's robots ran an 802.11b ad-hoc mesh
// with TBRPF routing over an "11-Mbps shared network", section 4.2).
#include <cstddef>
#include <optional>

namespace centibots::world {

struct RadioConfig {
  /// Link range with no wall in between. 802.11b indoors reaches a few tens of metres; 20 m
  /// keeps a 100 m building multi-hop, as the paper's runs were (assumption to tune).
  double range_m = 20.0;
  /// Range lost per wall crossed (a wall costs ~5 dB; with indoor path-loss exponent ~3 that
  /// shortens the range by about a third; assumption to tune).
  double range_loss_per_wall_m = 6.0;
  /// Walls beyond which no link exists at all; nullopt: only the range loss applies.
  std::optional<int> max_walls = 3;
  /// Side of the square radio cells. Walls are counted between the centres of the two
  /// nodes' radio cells (static map: computed once per cell pair), distances between the
  /// nodes themselves. Must satisfy cell_size_m * sqrt(2) <= range_m.
  double cell_size_m = 2.0;
  /// How often the connectivity graph is recomputed (TBRPF-like topology updates); a dead
  /// node leaves the graph at once regardless.
  double connectivity_period_s = 1.0;
  /// Per-hop forwarding latency: one 1500-byte 802.11b frame takes ~1.1 ms of air time, plus
  /// MAC back-off and the relay's processing (assumption).
  double latency_per_hop_s = 0.002;
  /// Shared channel capacity per collision domain (one connected component): 11 Mbit/s.
  double capacity_bytes_per_s = 11.0e6 / 8.0;
  /// MAC + IP + UDP headers added to every transmission, bytes (802.11 ~34 + IP 20 + UDP 8).
  std::size_t overhead_bytes = 62;
  /// A frame that would wait longer than this for the channel is dropped (queue overflow).
  double max_queue_delay_s = 0.5;
  /// Probability that one hop loses the frame (independent per hop and per receiver).
  double loss_probability_per_hop = 0.0;
  /// Largest payload accepted, bytes (UDP datagram limit).
  std::size_t max_payload_bytes = 65507;
};

}  // namespace centibots::world
