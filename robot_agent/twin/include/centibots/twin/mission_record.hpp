#pragma once
// What happened during a mission, in sim-time order: the twin's output and the yardstick
// of the determinism test (same seed, same record).
//
// Durability (issue 7): after stream_to(dir) every event is written to dir/events.csv and
// dir/events.jsonl as it is added, one line each, flushed to the kernel at once; a SIGKILLed
// process therefore leaves every event it recorded, with at most a torn last line, which
// read_record_jsonl drops.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "centibots/common/expected.hpp"

namespace centibots::twin {

enum class EventKind : std::uint8_t {
  kJobAssigned, kJobCompleted, kJobRequeued, kRobotDeath, kReplacement, kOoiFound, kStageChange,
  /// A failure of the mission's failure spec fired (detail: what, e.g. "kill robot_agent ids 3").
  kFailure,
  /// Radio load of the last second, detail "frames_sent=N bytes_sent=N frames_relayed=N
  /// bytes_relayed=N delivered=N dropped=N" (sums over every radio node).
  kRadioLoad,
};
std::string_view to_string(EventKind kind);
std::optional<EventKind> event_kind_from(std::string_view name);

struct MissionEvent {
  double time_s = 0.0;
  EventKind kind = EventKind::kStageChange;
  std::optional<std::uint32_t> robot;
  std::optional<std::uint32_t> job;
  std::optional<std::uint32_t> team;
  std::string detail;
  friend bool operator==(const MissionEvent&, const MissionEvent&) = default;
};

/// One event as a CSV line (no newline): time_s,kind,robot,job,team,detail.
std::string csv_line(const MissionEvent& e);
/// One event as a JSON object on one line (no newline).
std::string json_line(const MissionEvent& e);

class MissionRecord {
 public:
  void add(MissionEvent e);
  [[nodiscard]] const std::vector<MissionEvent>& events() const { return events_; }
  [[nodiscard]] std::size_t count(EventKind kind) const;
  /// time_s,kind,robot,job,team,detail (empty fields for absent values).
  [[nodiscard]] Expected<bool, std::string> write_csv(const std::string& path) const;
  /// One JSON object per line.
  [[nodiscard]] Expected<bool, std::string> write_jsonl(const std::string& path) const;
  /// From now on, every event goes to dir/events.csv and dir/events.jsonl as it is added
  /// (the events recorded so far first), each line flushed. Creates `dir`; truncates the files.
  [[nodiscard]] Expected<bool, std::string> stream_to(const std::string& dir);
  [[nodiscard]] bool streaming() const { return sink_ != nullptr; }

 private:
  class Sink;
  std::vector<MissionEvent> events_;
  /// Shared: a copied record (a TwinResult) keeps writing to the same files, never twice.
  std::shared_ptr<Sink> sink_;
};

struct RecordRead {
  std::vector<MissionEvent> events;
  /// The last line had no newline or did not parse: the writer died while writing it.
  bool dropped_torn_last_line = false;
};
/// Reads an events.jsonl. A malformed line before the last is an error naming the file and
/// line; a torn last line is dropped (see RecordRead).
Expected<RecordRead, std::string> read_record_jsonl(const std::string& path);

}  // namespace centibots::twin
