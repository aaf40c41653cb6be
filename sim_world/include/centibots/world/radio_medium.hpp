#pragma once
// The simulated radio medium: relays opaque RadioFrames over the current multi-hop mesh
// (the paper's robots ran TBRPF over 802.11b, section 4.2), with per-hop latency, per-hop
// loss, and one shared channel per collision domain so that floods queue and then drop.
//
// Collision domain = connected component of the mesh: every transmission of a frame
// (source and each relay) takes air time from its component's channel. A partition
// therefore frees capacity; a building-wide flood saturates, as the paper's auction did.
// (A finer choice, per spatial region, would model spatial reuse; the paper's 100 robots
// started together in one room, where one domain is what they had.)
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <queue>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "centibots/common/rng.hpp"
#include "centibots/world/connectivity.hpp"
#include "centibots/world/radio_config.hpp"
#include "centibots/world/types.hpp"

namespace centibots::world {

struct RadioFrame {
  NodeId source = 0;
  std::optional<NodeId> destination;  ///< nullopt: broadcast to every node the mesh reaches
  std::uint16_t kind = 0;             ///< opaque to the medium
  std::vector<std::uint8_t> payload;  ///< opaque to the medium
  /// Broadcast only: flood at most this many hops (1 = direct neighbours); nullopt: whole mesh.
  std::optional<int> max_hops;
};

enum class DropReason : std::uint8_t {
  kSenderDead,    ///< the source's radio is dead
  kUnknownNode,   ///< source or destination is not a radio node
  kTooLarge,      ///< payload above max_payload_bytes
  kNoRoute,       ///< no multi-hop route (partition, range, walls)
  kChannelFull,   ///< the collision domain's queue would wait too long
  kLoss,          ///< lost on a hop (loss_probability_per_hop)
  kReceiverDead,  ///< the receiver died before the frame arrived
  kCount
};
std::string_view to_string(DropReason reason);

struct RadioStats {
  std::uint64_t frames_sent = 0;     ///< frames this node originated
  std::uint64_t bytes_sent = 0;      ///< payload + overhead it transmitted as source
  std::uint64_t frames_relayed = 0;  ///< transmissions it made on behalf of others
  std::uint64_t bytes_relayed = 0;
  std::uint64_t frames_received = 0;  ///< copies delivered to it
  std::uint64_t bytes_received = 0;
  /// Frames (broadcast: copies) this node originated that were dropped, by reason.
  std::array<std::uint64_t, static_cast<std::size_t>(DropReason::kCount)> dropped{};
  [[nodiscard]] std::uint64_t dropped_total() const;
  [[nodiscard]] std::uint64_t dropped_by(DropReason r) const {
    return dropped[static_cast<std::size_t>(r)];
  }
  RadioStats& operator+=(const RadioStats& o);
};

struct DeliveredFrame {
  NodeId receiver = 0;
  double delivery_time_s = 0.0;
  int hops = 0;
  std::shared_ptr<const RadioFrame> frame;  ///< shared by every copy of a broadcast
};

struct SendOutcome {
  std::optional<DropReason> dropped;  ///< the whole frame was dropped at once
  int receivers = 0;                  ///< copies scheduled for delivery
};

class RadioMedium {
 public:
  RadioMedium(const WallMap& walls, const RadioConfig& config, std::uint64_t master_seed);

  /// Adds a node and returns its index (dense, in insertion order). Ids must be unique.
  int add_node(NodeId id, const Eigen::Vector2d& position_m);
  [[nodiscard]] std::optional<int> index_of(NodeId id) const;
  [[nodiscard]] NodeId id_of(int index) const { return ids_[static_cast<std::size_t>(index)]; }
  [[nodiscard]] std::size_t node_count() const { return ids_.size(); }
  void set_position(int index, const Eigen::Vector2d& position_m) {
    positions_[static_cast<std::size_t>(index)] = position_m;
  }
  /// A dead node leaves the graph before the next route is computed (never a stale link).
  void set_alive(int index, bool alive);
  [[nodiscard]] bool alive(int index) const { return alive_[static_cast<std::size_t>(index)] != 0; }

  /// Recomputes the mesh from the current positions (the world calls it every period).
  void update_connectivity(double now_s);
  [[nodiscard]] double connectivity_time_s() const { return connectivity_time_s_; }

  /// Queues a frame sent at `now_s`; routes it on the current mesh.
  SendOutcome send(const RadioFrame& frame, double now_s);
  /// Frames whose delivery time is <= now_s, in delivery order.
  std::vector<DeliveredFrame> take_delivered(double now_s);

  [[nodiscard]] bool linked(NodeId a, NodeId b);
  /// Links of the current mesh as id pairs.
  [[nodiscard]] std::vector<std::pair<NodeId, NodeId>> links();
  /// Hops of the current shortest route, nullopt when there is none.
  [[nodiscard]] std::optional<int> route_hops(NodeId from, NodeId to);
  Connectivity& connectivity();
  /// See Connectivity::precompute.
  void precompute_links() { graph_.precompute(); }

  [[nodiscard]] const RadioStats& stats(int index) const {
    return stats_[static_cast<std::size_t>(index)];
  }
  [[nodiscard]] RadioStats total_stats() const;
  [[nodiscard]] std::uint64_t frames_delivered() const { return delivered_total_; }
  [[nodiscard]] std::size_t frames_in_flight() const { return pending_.size(); }

 private:
  struct Pending {
    double time_s;
    std::uint64_t seq;
    int receiver;
    int source;
    int hops;
    std::shared_ptr<const RadioFrame> frame;
    bool operator>(const Pending& o) const {
      return time_s != o.time_s ? time_s > o.time_s : seq > o.seq;
    }
  };
  void ensure_fresh();
  bool survives(int hops);
  void drop(int source, DropReason r, std::uint64_t count = 1);

  RadioConfig config_;
  Connectivity graph_;
  Rng rng_;
  std::vector<NodeId> ids_;
  std::unordered_map<NodeId, int> index_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<std::uint8_t> alive_;
  std::vector<RadioStats> stats_;
  bool dirty_ = true;
  double connectivity_time_s_ = 0.0;
  /// per component: when its channel is free again. On a rebuild a component inherits the
  /// latest backlog among its members' previous components (merges and splits keep queues).
  std::vector<double> busy_until_s_;
  std::vector<int> previous_component_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> pending_;
  std::uint64_t seq_ = 0;
  std::uint64_t delivered_total_ = 0;
};

}  // namespace centibots::world
