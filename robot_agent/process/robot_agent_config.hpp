#pragma once
// The `robot_agent` config section of a robot process.
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/config.hpp"

namespace centibots {

enum class RadioTransportKind { kSim, kDirect };

/// What the robot does once it has its body: the mission (the brain: dispatchers, jobs,
/// acts), nothing (foundation benchmarks and tests), or a script (robot_agent.script).
enum class RobotBehaviour { kMission, kIdle };

/// A scripted robot: drives a fixed path and probes the radio mesh. For experiments on the
/// world and the radio, and for tests; the mission behaviours replace it.
struct RobotScript {
  /// Waypoints as offsets from the start pose, metres; empty: stand still.
  std::vector<std::pair<double, double>> waypoints_m;
  bool loop = true;
  /// Robots to ping over the radio every ping_period_s of sim time.
  std::vector<int> ping_targets;
  double ping_period_s = 1.0;
};

struct RobotAgentConfig {
  /// Type of body to ask sim_world for; unset: pioneer2 for mappers, amigobot otherwise.
  std::optional<std::string> robot_type;
  RadioTransportKind radio = RadioTransportKind::kSim;
  /// Body I/O with sim_world; false for a robot without a simulated body (registry tests).
  bool body = true;
  /// Seconds between hello messages until sim_world answers.
  double hello_period_s = 1.0;
  std::optional<RobotScript> script;
  /// Ignored when a script is given.
  RobotBehaviour behaviour = RobotBehaviour::kMission;
};

RobotAgentConfig read_robot_agent_config(const YAML::Node& root, ConfigErrors& errors);

}  // namespace centibots
