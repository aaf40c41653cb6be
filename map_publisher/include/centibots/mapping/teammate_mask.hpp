#pragma once
// Teammates are not walls: a mapper's laser stops at the other robots' bodies (sim_world's
// robots are solid), and fused as hits those bodies became walls in the map, left behind
// where the robot stood — in a door they sealed a mapper in, in a corridor they decayed
// through unknown into frontiers the team kept chasing. A mapper knows roughly where its
// teammates are, so it drops the beams that end on one before the scan is fused (as
// multi-robot mappers do with the poses the team shares).
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace centibots::mapping {

/// ranges_m[i] (beam i at yaw_rad + angle_min_rad + i * angle_increment_rad from
/// `sensor_m`) becomes 0, "no reading" (ScanMessage::kNoReadingMm, skipped by the fusion),
/// when its end lies within `radius_m` of a teammate's centre. Returns the beams masked.
std::size_t mask_teammates(std::vector<float>& ranges_m, const Eigen::Vector2d& sensor_m,
                           double yaw_rad, double angle_min_rad, double angle_increment_rad,
                           std::span<const Eigen::Vector2d> teammates_m, double radius_m);

}  // namespace centibots::mapping
