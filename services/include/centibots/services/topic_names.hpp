#pragma once
// Every DDS topic name of the project, in one place (rmf_ros2's StandardNames.hpp habit).
// Infrastructure plane only: radio traffic between robots travels as RadioFrames on the
// radio topics, relayed by sim_world or sent directly.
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
/// Radio frames from sim_world's radio medium to each receiver (filtered by receiver).
inline constexpr const char* kRadioDownlink = "centibots/radio/downlink";
/// Body I/O: commands from each robot's brain to its body in sim_world.
inline constexpr const char* kBodyCommand = "centibots/body/command";
/// Body I/O: each body's odometry, battery, bumper (filtered by robot id).
inline constexpr const char* kBodyState = "centibots/body/state";
/// Body I/O: laser scans of mapper bodies (filtered by robot id).
inline constexpr const char* kBodyLaser = "centibots/body/laser";
/// Body I/O: camera detections (filtered by robot id).
inline constexpr const char* kBodyCamera = "centibots/body/camera";
/// Ground truth (poses, batteries, links) at a low rate, for monitoring and recording.
inline constexpr const char* kGroundTruth = "centibots/sim/ground_truth";

}  // namespace centibots::topics
