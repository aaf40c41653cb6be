#pragma once
// The mission behaviour of a robot process: the RobotBrain library on the body link and the
// radio, stepped on the sim clock. Everything it needs comes from the config document the
// whole run shares (mission, dispatcher, chooser sections) and the shipped or named map.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>

#include "centibots/common/radio.hpp"
#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/world/robot_type.hpp"
#include "centibots/services/process.hpp"
#include "grid_follower.hpp"
#include "linked_body.hpp"

namespace centibots {

/// The sections of the shared config document the brain reads.
struct BrainSetup {
  twin::MissionConfig mission;
  dispatch::DispatcherConfig dispatcher;
  dispatch::ChooserConfig chooser;
  /// The body types sim_world knows (sim_world.robot_types over the built-in ones): the
  /// brain plans with its own body's radius.
  std::map<std::string, world::RobotTypeConfig> robot_types;
};
BrainSetup read_brain_setup(const YAML::Node& root, ConfigErrors& errors);

/// Runs until stop; returns the exit status (2 for a map error or a body type not in
/// setup.robot_types, logged). `body_type`: the type the robot asked sim_world for. `home_m`: where
/// the robot started, when it is not where it is now (a mapper turned explorer).
/// `fused_map`: set in a mission that starts from an unknown building (mission.mapping); the
/// brain then plans on map_publisher's fused map, not on the building's file.
int run_brain(ProcessContext& ctx, const BrainSetup& setup, int robot_id, const std::string& body_type,
              LinkedBody& body, radio::Transport& transport, std::optional<Eigen::Vector2d> home_m = std::nullopt,
              GridFollower* fused_map = nullptr);

}  // namespace centibots
