#pragma once
// Teammates are not walls: a mapper's laser stops at the other robots' bodies (sim_world's
// robots are solid), and fused as hits those bodies became walls in the map, left behind
// where the robot stood — in a door they sealed a mapper in, in a corridor they decayed
// through unknown into frontiers the team kept chasing. A mapper knows roughly where its
// teammates are, so it drops the beams that end on one before the scan is fused (as
// multi-robot mappers do with the poses the team shares). The in-process explorer knows the
// poses exactly; a mapper process knows them from its teammates' scans heard over the radio
// (TeammatePoses), and masks a disc grown by how far each may have moved since.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

namespace centibots::mapping {

/// Where a teammate may be: beams ending inside are its body, not a wall.
struct TeammateDisc {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

/// ranges_m[i] (beam i at yaw_rad + angle_min_rad + i * angle_increment_rad from
/// `sensor_m`) becomes 0, "no reading" (ScanMessage::kNoReadingMm, skipped by the fusion),
/// when its end lies inside one of `teammates`. Returns the beams masked.
std::size_t mask_teammates(std::vector<float>& ranges_m, const Eigen::Vector2d& sensor_m,
                           double yaw_rad, double angle_min_rad, double angle_increment_rad,
                           std::span<const TeammateDisc> teammates);

/// The same with one radius for every teammate centre (poses known exactly).
std::size_t mask_teammates(std::vector<float>& ranges_m, const Eigen::Vector2d& sensor_m,
                           double yaw_rad, double angle_min_rad, double angle_increment_rad,
                           std::span<const Eigen::Vector2d> teammates_m, double radius_m);

struct TeammatePoseParams {
  /// the teammates' body radius (Pioneer 2)
  double body_radius_m = 0.25;
  /// beams ending this far beyond the body are masked too (the in-process explorer's
  /// ExplorationParams::teammate_mask_margin_m)
  double margin_m = 0.15;
  /// a mapper sends a keyframe scan after this much travel (MapperParams::scan_min_travel_m):
  /// a teammate moved less than this since its newest scan, but for the scans still on the
  /// way (one heard-latency of driving)
  double keyframe_travel_m = 0.3;
  /// nobody drives faster (sim_world's pioneer2 max_speed_mps)
  double max_speed_mps = 0.75;
  /// a teammate whose newest scan is older than this is not masked: where it is now is not
  /// known (out of radio range, or dead). A mapper standing still still sends a scan every
  /// MapperParams::scan_max_interval_s (5 s).
  double max_age_s = 6.0;
};

/// The other mappers' last known positions, from the poses of their scans as they are heard.
class TeammatePoses {
 public:
  explicit TeammatePoses(TeammatePoseParams params = {}) : params_(params) {}
  /// `robot` stood at `at_m` at `stamp_s` (the scan's time), heard at `heard_s`. A report
  /// older than the one kept (a scan handed on late by the digest exchange) is ignored.
  void heard(std::uint32_t robot, const Eigen::Vector2d& at_m, double stamp_s, double heard_s);
  /// The discs to mask at `now_s`: per teammate heard within max_age_s, its body plus the
  /// least of two bounds on how far it moved since its newest scan: max_speed times the
  /// scan's age, and keyframe_travel plus max_speed times the scan's latency (the later
  /// scans, if it drove on, are that long on the way).
  [[nodiscard]] std::vector<TeammateDisc> discs(double now_s) const;
  [[nodiscard]] std::size_t size() const { return last_.size(); }

 private:
  struct Heard {
    Eigen::Vector2d at_m;
    double stamp_s = 0.0;
    double latency_s = 0.0;
  };
  TeammatePoseParams params_;
  std::map<std::uint32_t, Heard> last_;
};

}  // namespace centibots::mapping
