#pragma once
// The world the robots live in: the true building, robot bodies (motion, collisions,
// batteries), their sensors, the OOI and intruders, the radio medium and the sim clock.
// No DDS here (DESIGN.md, "One brain, two bodies"): the sim_world process wraps this class.
//
// Stepping: step() advances one fixed physics tick (1 / physics_hz). Robots move one after
// the other in the order they were added, each against the current state of the others, so
// no robot ever overlaps a wall or (with congestion) another robot after any tick.
// Determinism: every random draw comes from make_rng(master_seed, stream, robot id).
// Threads: not thread-safe; one thread steps, commands and reads it (the process locks).
// Radio links are those of the last connectivity update (every radio.connectivity_period_s),
// except that a dead robot leaves the mesh at once.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/world/radio_medium.hpp"
#include "centibots/world/robot_type.hpp"
#include "centibots/world/sensors.hpp"
#include "centibots/world/spatial_hash.hpp"
#include "centibots/world/types.hpp"
#include "centibots/world/wall_map.hpp"
#include "centibots/world/world_config.hpp"

namespace centibots::world {

struct WorldError {
  enum class Kind {
    kBadConfig,     ///< the configuration failed validation (message lists every field)
    kNoFreeSpace,   ///< no reachable free place for the command center, the OOI or a robot
    kBadPose,       ///< the requested pose overlaps a wall or another robot
    kDuplicateId,   ///< a robot or radio id is already taken
    kUnknownRobot,  ///< no robot has this id
  };
  Kind kind = Kind::kBadConfig;
  std::string message;
};

/// What a robot's body reports (its devices), and the truth about it.
struct RobotState {
  RobotId id = 0;
  std::string type_name;
  Pose2d pose;                 ///< true pose
  Twist velocity;              ///< true velocity
  Pose2d odometry_pose;        ///< dead-reckoned pose (what the robot believes)
  double battery_level = 1.0;  ///< charge in [0, 1]
  bool alive = true;
  /// The last tick's motion was cut short by a wall or a robot (the bumper ring fired).
  bool bumped = false;
  bool bumped_wall = false;
  std::optional<RobotId> bumped_robot;
  bool waypoints_done = true;  ///< following nothing, or reached the last waypoint
};

struct CameraFrame {
  double stamp_s = 0.0;
  std::vector<Detection> detections;
};

struct GroundTruth {
  double time_s = 0.0;
  std::vector<RobotState> robots;
  std::vector<Target> targets;
  /// radio links as of links_time_s (empty unless asked for: O(links) at 10k robots)
  std::vector<std::pair<NodeId, NodeId>> links;
  double links_time_s = 0.0;
  RadioStats radio_total;
};

class World {
 public:
  struct Params {
    OccupancyGrid grid;
    WorldConfig config;
    std::uint64_t master_seed = 1;
  };
  static Expected<std::unique_ptr<World>, WorldError> create(Params params);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // ---- robots
  /// Adds a robot body (and its radio) at `pose`; fails when the disc overlaps a wall or,
  /// with congestion, another robot.
  Expected<RobotId, WorldError> add_robot(RobotId id, const RobotTypeConfig& type,
                                          const Pose2d& pose);
  /// A random pose where a disc of `radius_m` fits, reachable from the command center,
  /// overlapping no robot; `near_m`/`within_m` restrict it to a disc around a point.
  Expected<Pose2d, WorldError> sample_free_pose(double radius_m, Rng& rng,
                                                std::optional<Eigen::Vector2d> near_m = {},
                                                double within_m = 0.0) const;
  [[nodiscard]] std::vector<RobotId> robot_ids() const;
  [[nodiscard]] std::optional<RobotState> robot(RobotId id) const;

  // ---- commands (false for an unknown or dead robot)
  bool set_velocity(RobotId id, const Twist& command);
  bool set_waypoints(RobotId id, std::vector<Eigen::Vector2d> waypoints_m);
  bool stop(RobotId id);
  /// Failure injection: the battery drops to 0; the body stops and its radio dies at once.
  bool kill(RobotId id);

  // ---- sensors (latest reading at its rate; nullopt before the first or for no device)
  [[nodiscard]] const LaserScan* latest_laser(RobotId id) const;
  [[nodiscard]] const CameraFrame* latest_camera(RobotId id) const;

  // ---- clock
  /// Advances one physics tick; does nothing and returns false while paused.
  bool step();
  /// Steps until sim time has advanced by at least `duration_s` (no-op while paused).
  void step_for(double duration_s);
  void pause() { paused_ = true; }
  void resume() { paused_ = false; }
  [[nodiscard]] bool paused() const { return paused_; }
  [[nodiscard]] double time_s() const { return static_cast<double>(tick_) * dt_s_; }
  [[nodiscard]] std::uint64_t tick() const { return tick_; }
  [[nodiscard]] double dt_s() const { return dt_s_; }

  // ---- radio
  /// Sends a frame at the current sim time. Robots' radios use their robot id as node id.
  SendOutcome send(const RadioFrame& frame);
  /// Frames delivered up to the current sim time.
  std::vector<DeliveredFrame> take_delivered();
  RadioMedium& radio() { return *radio_; }

  // ---- the rest of the truth
  [[nodiscard]] GroundTruth snapshot(bool with_links = false);
  [[nodiscard]] const WallMap& walls() const { return *walls_; }
  [[nodiscard]] const WorldConfig& config() const { return config_; }
  [[nodiscard]] Eigen::Vector2d command_center_m() const { return command_center_m_; }
  [[nodiscard]] std::span<const Target> targets() const { return targets_; }
  [[nodiscard]] std::optional<Target> ooi() const;

 private:
  struct Body;
  struct Intruder {
    Eigen::Vector2d goal_m;
  };
  World(Params params, std::unique_ptr<WallMap> walls);
  Expected<bool, WorldError> init();
  Body* find(RobotId id);
  const Body* find(RobotId id) const;
  /// The body index of a robot id; kNoBody when there is no such robot.
  std::size_t index_of(RobotId id) const;
  void move_body(std::size_t index);
  /// Spatial-hash bucket: one Pioneer diameter, so a collision query touches 3 x 3 buckets.
  static constexpr double kBucketM = 0.5;
  static constexpr std::size_t kNoBody = static_cast<std::size_t>(-1);
  /// True when a disc of `radius_m` at p overlaps no wall and (with congestion) no body
  /// other than `self`.
  bool disc_free(const Eigen::Vector2d& p, double radius_m, std::size_t self,
                 std::optional<RobotId>* hit_robot, bool* hit_wall) const;
  void die(Body& body);
  void move_intruders();
  void update_sensors(Body& body);
  const std::vector<int>& reachable(double clearance_m) const;
  RobotState state_of(const Body& body) const;

  WorldConfig config_;
  std::uint64_t master_seed_;
  std::unique_ptr<WallMap> walls_;
  std::unique_ptr<RadioMedium> radio_;
  std::unique_ptr<SpatialHash> hash_;
  std::vector<std::unique_ptr<Body>> bodies_;
  /// Body index by robot id: ids below kDenseIds (teams number their robots from 0 or 1) in
  /// a plain array, read every tick for every robot; any others in the map.
  static constexpr RobotId kDenseIds = 1u << 16;
  std::vector<std::size_t> dense_index_;
  std::unordered_map<RobotId, std::size_t> index_;
  /// Compact copies of every body's position and radius: the collision loop reads these
  /// (cache-friendly) instead of chasing each Body.
  std::vector<Eigen::Vector2d> body_position_m_;
  std::vector<double> body_radius_m_;
  std::vector<RobotId> body_id_;
  double max_radius_m_ = 0.0;
  Eigen::Vector2d command_center_m_ = Eigen::Vector2d::Zero();
  std::vector<Target> targets_;
  std::vector<Intruder> intruders_;
  Rng intruder_rng_;
  double dt_s_ = 0.1;
  std::uint64_t tick_ = 0;
  bool paused_ = false;
  double next_connectivity_s_ = 0.0;
  mutable std::unordered_map<long long, std::vector<int>> reachable_cache_;
  /// Scratch for update_sensors: the bodies near a laser (kept to avoid an allocation per scan).
  std::vector<LaserDisc> laser_discs_;
};

}  // namespace centibots::world
