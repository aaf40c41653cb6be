#pragma once
// What happened during a mission, in sim-time order: the twin's output and the yardstick
// of the determinism test (same seed, same record).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "centibots/common/expected.hpp"

namespace centibots::twin {

enum class EventKind : std::uint8_t {
  kJobAssigned, kJobCompleted, kJobRequeued, kRobotDeath, kReplacement, kOoiFound, kStageChange
};
std::string_view to_string(EventKind kind);

struct MissionEvent {
  double time_s = 0.0;
  EventKind kind = EventKind::kStageChange;
  std::optional<std::uint32_t> robot;
  std::optional<std::uint32_t> job;
  std::optional<std::uint32_t> team;
  std::string detail;
  friend bool operator==(const MissionEvent&, const MissionEvent&) = default;
};

class MissionRecord {
 public:
  void add(MissionEvent e) { events_.push_back(std::move(e)); }
  [[nodiscard]] const std::vector<MissionEvent>& events() const { return events_; }
  [[nodiscard]] std::size_t count(EventKind kind) const;
  /// time_s,kind,robot,job,team,detail (empty fields for absent values).
  [[nodiscard]] Expected<bool, std::string> write_csv(const std::string& path) const;
  /// One JSON object per line.
  [[nodiscard]] Expected<bool, std::string> write_jsonl(const std::string& path) const;

 private:
  std::vector<MissionEvent> events_;
};

}  // namespace centibots::twin
