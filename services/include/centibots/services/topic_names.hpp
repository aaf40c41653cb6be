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
/// Radio frames on a real network: every radio writes and reads (filtered by destination).
inline constexpr const char* kRadioDirect = "centibots/radio/direct";
/// Radio frames from robots to sim_world's radio medium.
inline constexpr const char* kRadioUplink = "centibots/radio/uplink";
/// Radio frames from sim_world's radio medium to each robot (filtered by destination).
inline constexpr const char* kRadioDownlink = "centibots/radio/downlink";

}  // namespace centibots::topics
