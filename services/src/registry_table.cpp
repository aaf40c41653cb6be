#include "centibots/services/registry_table.hpp"

#include <algorithm>

namespace centibots {

const char* to_string(RadioLocation r) {
  switch (r) {
    case RadioLocation::kNone: return "none";
    case RadioLocation::kRobot: return "robot";
    case RadioLocation::kCommandCenter: return "command-center";
  }
  return "?";
}

RegistryConfig read_registry_config(ConfigReader& r) {
  RegistryConfig c;
  r.get("heartbeat_period_s", c.heartbeat_period_s);
  r.get("lease_s", c.lease_s);
  r.get("startup_lease_s", c.startup_lease_s);
  r.get("settle_s", c.settle_s);
  r.get("sweep_period_s", c.sweep_period_s);
  r.get("starvation_gap_s", c.starvation_gap_s);
  r.require(c.heartbeat_period_s > 0, "heartbeat_period_s", "must be > 0");
  r.require(c.lease_s > c.heartbeat_period_s, "lease_s",
            "must be longer than heartbeat_period_s (" + std::to_string(c.heartbeat_period_s) + ")");
  r.require(c.startup_lease_s >= c.lease_s, "startup_lease_s", "must be >= lease_s");
  r.require(c.settle_s >= 0, "settle_s", "must be >= 0");
  r.require(c.sweep_period_s > 0 && c.sweep_period_s < c.lease_s, "sweep_period_s",
            "must be in (0, lease_s)");
  r.require(c.starvation_gap_s > c.sweep_period_s, "starvation_gap_s", "must be > sweep_period_s");
  return c;
}

std::optional<RegistryChange> RegistryTable::on_announcement(const ServiceInfo& info, double now_s) {
  const std::string key = info.key();
  auto it = entries_.find(key);
  if (it != entries_.end()) {
    // A restarted process reuses its key: a new pid is a leave and a join, seen as a join
    // of the new incarnation (the old one is gone for good).
    const bool restarted = it->second.info.pid != info.pid || it->second.info.started_wall_s != info.started_wall_s;
    it->second.info = info;
    it->second.last_seen_s = now_s;
    if (!restarted) return std::nullopt;
    it->second.first_seen_s = now_s;
    return RegistryChange{RegistryChange::Kind::kJoined, info, "restarted", now_s};
  }
  entries_[key] = RegistryEntry{info, now_s, now_s};
  return RegistryChange{RegistryChange::Kind::kJoined, info, "", now_s};
}

std::optional<RegistryChange> RegistryTable::on_gone(const std::string& key, const std::string& reason,
                                                     double now_s) {
  auto it = entries_.find(key);
  if (it == entries_.end()) return std::nullopt;
  RegistryChange c{RegistryChange::Kind::kLeft, it->second.info, reason, now_s};
  entries_.erase(it);
  return c;
}

double RegistryTable::lease_of(const RegistryEntry& e, double now_s) const {
  double lease = std::max(config_.lease_s, e.info.lease_s);
  if (now_s - e.first_seen_s < config_.settle_s) lease = std::max(lease, config_.startup_lease_s);
  return lease;
}

std::vector<RegistryChange> RegistryTable::sweep(double now_s) {
  std::vector<RegistryChange> left;
  if (last_sweep_s_ && now_s - *last_sweep_s_ > config_.starvation_gap_s) {
    // We were not scheduled for a while: heartbeats may sit unread in our own buffers.
    ++starved_sweeps_;
    no_removals_until_s_ = now_s + config_.lease_s;
  }
  last_sweep_s_ = now_s;
  if (now_s < no_removals_until_s_) return left;
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (now_s - it->second.last_seen_s > lease_of(it->second, now_s)) {
      left.push_back({RegistryChange::Kind::kLeft, it->second.info, "lease expired", now_s});
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
  return left;
}

std::vector<RegistryEntry> RegistryTable::entries() const {
  std::vector<RegistryEntry> out;
  out.reserve(entries_.size());
  for (const auto& [k, e] : entries_) out.push_back(e);
  return out;
}

}  // namespace centibots
