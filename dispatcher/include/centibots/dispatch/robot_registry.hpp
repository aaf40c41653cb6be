#pragma once
// What a dispatcher knows of its robots, from the statuses it overhears (paper 4.2: each
// robot sends its status every second; the dispatcher collects it "for free").
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "centibots/dispatch/messages.hpp"

namespace centibots::dispatch {

struct RobotRecord {
  RobotId id = 0;
  Point2 position_m;
  double battery = 1.0;  ///< charge in [0, 1]
  TaskStatus task_status = TaskStatus::idle;
  double last_heard_s = 0.0;
  std::uint32_t jobs_done = 0;  ///< completions this dispatcher recorded for the robot
  bool has_position = false;    ///< false until a status or a request gave one
  bool lost = false;            ///< silent past the re-queue time; cleared when heard again
  bool client = false;          ///< asked this dispatcher for work at least once
};

class RobotRegistry {
 public:
  /// Any message from the robot: it is alive at now_s.
  RobotRecord& heard(RobotId robot, double now_s);
  void update(const RobotStatus& status, double now_s);
  [[nodiscard]] const RobotRecord* find(RobotId robot) const;
  RobotRecord* find(RobotId robot);
  [[nodiscard]] const std::map<RobotId, RobotRecord>& all() const { return robots_; }
  /// Robots not lost and heard within window_s of now_s.
  [[nodiscard]] std::size_t active_count(double now_s, double window_s) const;
  /// Active robots that asked this dispatcher for work (not those merely overheard).
  [[nodiscard]] std::size_t active_clients(double now_s, double window_s) const;

 private:
  std::map<RobotId, RobotRecord> robots_;
};

}  // namespace centibots::dispatch
