#pragma once
// Every DDS topic name of the project, in one place (rmf_ros2's StandardNames.hpp habit).
// Infrastructure plane only: radio traffic between robots travels as RadioFrames on the
// radio topics, relayed by sim_world or sent directly.
#include <string>

namespace centibots::topics {

/// Service announcements and heartbeats. Every process writes; only base-side processes
/// and tools read (a robot reading it would cost O(N^2) matching, DESIGN.md).
inline constexpr const char* kServiceAnnouncements = "centibots/registry/announcements";
/// The sim clock, written by sim_world.
inline constexpr const char* kSimClock = "centibots/sim/clock";
/// Pause, resume and real-time factor requests to sim_world's clock (written by
/// centibots_sim_control, tests and scripts; read by sim_world only).
inline constexpr const char* kSimControl = "centibots/sim/control";
/// Radio frames on a real network: every radio writes and reads (filtered by destination).
inline constexpr const char* kRadioDirect = "centibots/radio/direct";
/// The command center's wired network among base-station services (WiredFrame).
inline constexpr const char* kWired = "centibots/wired";
/// The fused occupancy grid, durable for late joiners (map_publisher fuse mode, issue 6).
inline constexpr const char* kOccupancyGrid = "centibots/map/occupancy_grid";
/// Radio frames from robots to sim_world's radio medium.
inline constexpr const char* kRadioUplink = "centibots/radio/uplink";
/// Radio frames from sim_world's radio medium to each receiver: one topic per receiver
/// (receiver_topic), see there.
inline constexpr const char* kRadioDownlink = "centibots/radio/downlink";
/// Body I/O: commands from each robot's brain to its body in sim_world.
inline constexpr const char* kBodyCommand = "centibots/body/command";
/// Body I/O: each body's odometry, battery, bumper (one topic per robot, receiver_topic).
inline constexpr const char* kBodyState = "centibots/body/state";
/// Body I/O: laser scans of mapper bodies (one topic per robot).
inline constexpr const char* kBodyLaser = "centibots/body/laser";
/// Body I/O: camera detections (one topic per robot).
inline constexpr const char* kBodyCamera = "centibots/body/camera";
/// Ground truth (poses, batteries, links) at a low rate, for monitoring and recording.
inline constexpr const char* kGroundTruth = "centibots/sim/ground_truth";

/// What sim_world sends one receiver (a robot's body state, laser and camera; the radio
/// deliveries to one address) goes on that receiver's own topic, `<base>/to_<receiver>`.
/// A robot's participant then matches sim_world's writers for itself and nothing that is
/// for the other robots (the star of DESIGN.md). We used one keyed topic with a content
/// filter per reader before: Fast DDS 2.9's writer-side filtering crashed sim_world when
/// killed robots' readers went away during a write (ReaderFilterCollection, Fast-DDS#4878,
/// measured with 10 of 100 robots killed), and filtering at the readers instead had every
/// robot wake for every robot's samples.
inline std::string receiver_topic(const char* base, int receiver) {
  return std::string(base) + "/to_" + std::to_string(receiver);
}

}  // namespace centibots::topics
