#include "centibots/world/radio_medium.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace centibots::world {

std::string_view to_string(DropReason r) {
  switch (r) {
    case DropReason::kSenderDead:
      return "sender_dead";
    case DropReason::kUnknownNode:
      return "unknown_node";
    case DropReason::kTooLarge:
      return "too_large";
    case DropReason::kNoRoute:
      return "no_route";
    case DropReason::kChannelFull:
      return "channel_full";
    case DropReason::kLoss:
      return "loss";
    case DropReason::kReceiverDead:
      return "receiver_dead";
    case DropReason::kCount:
      break;
  }
  return "unknown";
}

std::uint64_t RadioStats::dropped_total() const {
  std::uint64_t n = 0;
  for (const auto d : dropped) n += d;
  return n;
}

RadioStats& RadioStats::operator+=(const RadioStats& o) {
  frames_sent += o.frames_sent;
  bytes_sent += o.bytes_sent;
  frames_relayed += o.frames_relayed;
  bytes_relayed += o.bytes_relayed;
  frames_received += o.frames_received;
  bytes_received += o.bytes_received;
  for (std::size_t i = 0; i < dropped.size(); ++i) dropped[i] += o.dropped[i];
  return *this;
}

RadioMedium::RadioMedium(const WallMap& walls, const RadioConfig& config, std::uint64_t seed)
    : config_(config), graph_(walls, config), rng_(make_rng(seed, "world.radio")) {}

int RadioMedium::add_node(NodeId id, const Eigen::Vector2d& position_m) {
  if (index_.contains(id)) throw std::invalid_argument("radio node id used twice");
  const int index = static_cast<int>(ids_.size());
  ids_.push_back(id);
  index_.emplace(id, index);
  positions_.push_back(position_m);
  alive_.push_back(1);
  stats_.emplace_back();
  previous_component_.push_back(-1);
  dirty_ = true;
  return index;
}

std::optional<int> RadioMedium::index_of(NodeId id) const {
  const auto it = index_.find(id);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

void RadioMedium::set_alive(int index, bool alive) {
  auto& a = alive_[static_cast<std::size_t>(index)];
  if ((a != 0) == alive) return;
  a = alive ? 1 : 0;
  dirty_ = true;
}

void RadioMedium::update_connectivity(double now_s) {
  graph_.rebuild(positions_, alive_);
  std::vector<double> busy(static_cast<std::size_t>(graph_.component_count()), 0.0);
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    const int c = graph_.component(static_cast<int>(i));
    const int old = previous_component_[i];
    if (c >= 0 && old >= 0 && static_cast<std::size_t>(old) < busy_until_s_.size()) {
      busy[static_cast<std::size_t>(c)] =
          std::max(busy[static_cast<std::size_t>(c)], busy_until_s_[static_cast<std::size_t>(old)]);
    }
    previous_component_[i] = c;
  }
  busy_until_s_ = std::move(busy);
  connectivity_time_s_ = now_s;
  dirty_ = false;
}

void RadioMedium::ensure_fresh() {
  if (dirty_) update_connectivity(connectivity_time_s_);
}

Connectivity& RadioMedium::connectivity() {
  ensure_fresh();
  return graph_;
}

bool RadioMedium::survives(int hops) {
  if (config_.loss_probability_per_hop <= 0.0) return true;
  const double p = std::pow(1.0 - config_.loss_probability_per_hop, hops);
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

void RadioMedium::drop(int source, DropReason r, std::uint64_t count) {
  stats_[static_cast<std::size_t>(source)].dropped[static_cast<std::size_t>(r)] += count;
}

SendOutcome RadioMedium::send(const RadioFrame& frame, double now_s) {
  ensure_fresh();
  const auto src = index_of(frame.source);
  if (!src) return {DropReason::kUnknownNode, 0};
  const int s = *src;
  auto& st = stats_[static_cast<std::size_t>(s)];
  st.frames_sent += 1;
  const auto fail = [&](DropReason r) {
    drop(s, r);
    return SendOutcome{r, 0};
  };
  if (!alive(s)) return fail(DropReason::kSenderDead);
  if (frame.payload.size() > config_.max_payload_bytes) return fail(DropReason::kTooLarge);
  std::optional<int> dst;
  if (frame.destination) {
    dst = index_of(*frame.destination);
    if (!dst) return fail(DropReason::kUnknownNode);
  }
  const std::uint64_t bytes = frame.payload.size() + config_.overhead_bytes;
  // Unicast routes come from the tree rooted at the destination (links are symmetric): many
  // robots reporting to one base station then share a single BFS per connectivity update.
  const Connectivity::Tree& tree = graph_.bfs(dst ? *dst : s);

  // Who transmits: the source and each relay on the way. A unicast frame (nearly all the
  // traffic) needs no list: one receiver, and its relays are read off the tree.
  std::vector<int> receivers;  // broadcast only
  std::vector<int> relays;     // broadcast only
  int unicast_hops = 0;
  if (dst) {
    unicast_hops = tree.hops[static_cast<std::size_t>(s)];
    if (*dst != s && unicast_hops < 0) return fail(DropReason::kNoRoute);
    unicast_hops = std::max(unicast_hops, 0);
  } else {
    std::vector<std::uint8_t> is_relay(ids_.size(), 0);
    for (std::size_t v = 0; v < ids_.size(); ++v) {
      const int h = tree.hops[v];
      if (h <= 0 || (frame.max_hops && h > *frame.max_hops)) continue;
      receivers.push_back(static_cast<int>(v));
      const int p = tree.parent[v];
      if (p != s && !is_relay[static_cast<std::size_t>(p)]) {
        is_relay[static_cast<std::size_t>(p)] = 1;
        relays.push_back(p);
      }
    }
  }

  // The shared channel of the source's collision domain.
  const std::uint64_t transmissions =
      dst ? static_cast<std::uint64_t>(unicast_hops) : 1 + relays.size();
  const int comp = graph_.component(s);
  double& busy = busy_until_s_[static_cast<std::size_t>(comp)];
  const double start_s = std::max(now_s, busy);
  if (start_s - now_s > config_.max_queue_delay_s) return fail(DropReason::kChannelFull);
  const double air_s = static_cast<double>(bytes * transmissions) / config_.capacity_bytes_per_s;
  busy = start_s + air_s;
  st.bytes_sent += transmissions > 0 ? bytes : 0;
  const auto count_relay = [&](int r) {
    auto& rs = stats_[static_cast<std::size_t>(r)];
    rs.frames_relayed += 1;
    rs.bytes_relayed += bytes;
  };
  if (dst) {  // the relays of an accepted unicast frame: the route toward the destination
    for (int v = tree.parent[static_cast<std::size_t>(s)]; v >= 0 && v != *dst;
         v = tree.parent[static_cast<std::size_t>(v)]) {
      count_relay(v);
    }
  }
  for (const int r : relays) count_relay(r);

  auto shared = std::make_shared<const RadioFrame>(frame);
  SendOutcome out;
  const auto schedule = [&](int r, int hops) {
    if (!survives(hops)) {
      drop(s, DropReason::kLoss);
      return;
    }
    pending_.push({busy + hops * config_.latency_per_hop_s, seq_++, r, s, hops, shared});
    ++out.receivers;
  };
  if (dst) schedule(*dst, unicast_hops);
  for (const int r : receivers) schedule(r, tree.hops[static_cast<std::size_t>(r)]);
  if (dst && out.receivers == 0) out.dropped = DropReason::kLoss;
  return out;
}

std::vector<DeliveredFrame> RadioMedium::take_delivered(double now_s) {
  std::vector<DeliveredFrame> out;
  while (!pending_.empty() && pending_.top().time_s <= now_s) {
    const Pending& p = pending_.top();
    if (!alive(p.receiver)) {
      drop(p.source, DropReason::kReceiverDead);
    } else {
      auto& rs = stats_[static_cast<std::size_t>(p.receiver)];
      rs.frames_received += 1;
      rs.bytes_received += p.frame->payload.size();
      ++delivered_total_;
      out.push_back({ids_[static_cast<std::size_t>(p.receiver)], p.time_s, p.hops, p.frame});
    }
    pending_.pop();
  }
  return out;
}

bool RadioMedium::linked(NodeId a, NodeId b) {
  ensure_fresh();
  const auto ia = index_of(a);
  const auto ib = index_of(b);
  return ia && ib && graph_.linked(*ia, *ib);
}

std::vector<std::pair<NodeId, NodeId>> RadioMedium::links() {
  ensure_fresh();
  std::vector<std::pair<NodeId, NodeId>> out;
  for (const auto& [a, b] : graph_.links()) {
    out.emplace_back(ids_[static_cast<std::size_t>(a)], ids_[static_cast<std::size_t>(b)]);
  }
  return out;
}

std::optional<int> RadioMedium::route_hops(NodeId from, NodeId to) {
  ensure_fresh();
  const auto a = index_of(from);
  const auto b = index_of(to);
  if (!a || !b) return std::nullopt;
  const int h = graph_.bfs(*b).hops[static_cast<std::size_t>(*a)];
  if (h < 0) return std::nullopt;
  return h;
}

RadioStats RadioMedium::total_stats() const {
  RadioStats t;
  for (const auto& s : stats_) t += s;
  return t;
}

}  // namespace centibots::world
