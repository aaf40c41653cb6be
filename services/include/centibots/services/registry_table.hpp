#pragma once
// The registry's bookkeeping, without DDS: who is alive, since when, and who left.
// Fed with announcements, disposals and the time; returns joins and leaves.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "centibots/services/service_info.hpp"

namespace centibots {

struct RegistryEntry {
  ServiceInfo info;
  double first_seen_s = 0.0;  ///< registry's steady clock, seconds
  double last_seen_s = 0.0;
};

struct RegistryChange {
  enum class Kind { kJoined, kLeft };
  Kind kind = Kind::kJoined;
  ServiceInfo info;
  /// Why a service left: "lease expired", "shut down", "writer gone".
  std::string reason;
  double time_s = 0.0;
};

class RegistryTable {
 public:
  explicit RegistryTable(RegistryConfig config) : config_(config) {}

  /// A heartbeat; returns the join when the service is new to this view.
  std::optional<RegistryChange> on_announcement(const ServiceInfo& info, double now_s);
  /// The service said goodbye (or its writer vanished); returns the leave if it was known.
  std::optional<RegistryChange> on_gone(const std::string& key, const std::string& reason, double now_s);
  /// Removes every service whose lease expired; see RegistryConfig::starvation_gap_s.
  std::vector<RegistryChange> sweep(double now_s);

  [[nodiscard]] std::vector<RegistryEntry> entries() const;
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  [[nodiscard]] bool contains(const std::string& key) const { return entries_.contains(key); }
  /// How many sweeps were skipped because this process was starved.
  [[nodiscard]] int starved_sweeps() const { return starved_sweeps_; }

 private:
  double lease_of(const RegistryEntry& e, double now_s) const;

  RegistryConfig config_;
  std::map<std::string, RegistryEntry> entries_;
  std::optional<double> last_sweep_s_;
  double no_removals_until_s_ = 0.0;
  int starved_sweeps_ = 0;
};

}  // namespace centibots
