#include "centibots/world/world.hpp"

#include <cmath>

#include "body.hpp"

namespace centibots::world {

Expected<std::unique_ptr<World>, WorldError> World::create(Params params) {
  ConfigErrors errors;
  validate_world_config(params.config, "world", errors);
  if (params.grid.width() <= 0 || params.grid.height() <= 0 || params.grid.resolution_m() <= 0.0) {
    errors.add("grid", "the map is empty or has no resolution");
  }
  if (!errors.empty())
    return unexpected(WorldError{WorldError::Kind::kBadConfig, errors.to_string()});
  auto walls = std::make_unique<WallMap>(params.grid);
  std::unique_ptr<World> world(new World(std::move(params), std::move(walls)));
  auto ok = world->init();
  if (!ok) return unexpected(ok.error());
  return world;
}

World::World(Params params, std::unique_ptr<WallMap> walls)
    : config_(std::move(params.config)),
      master_seed_(params.master_seed),
      walls_(std::move(walls)),
      intruder_rng_(make_rng(master_seed_, "world.intruders")),
      dt_s_(1.0 / config_.physics_hz) {}

World::~World() = default;

std::size_t World::index_of(RobotId id) const {
  if (id < kDenseIds) return id < dense_index_.size() ? dense_index_[id] : kNoBody;
  const auto it = index_.find(id);
  return it == index_.end() ? kNoBody : it->second;
}

World::Body* World::find(RobotId id) {
  const std::size_t i = index_of(id);
  return i == kNoBody ? nullptr : bodies_[i].get();
}
const World::Body* World::find(RobotId id) const {
  const std::size_t i = index_of(id);
  return i == kNoBody ? nullptr : bodies_[i].get();
}

Expected<RobotId, WorldError> World::add_robot(RobotId id, const RobotTypeConfig& type,
                                               const Pose2d& pose) {
  ConfigErrors errors;
  validate_robot_type(type, type.name, errors);
  if (!errors.empty())
    return unexpected(WorldError{WorldError::Kind::kBadConfig, errors.to_string()});
  if (index_of(id) != kNoBody || radio_->index_of(id)) {
    return unexpected(WorldError{WorldError::Kind::kDuplicateId,
                                 "robot id " + std::to_string(id) + " is already taken"});
  }
  std::optional<RobotId> hit_robot;
  bool hit_wall = false;
  const double old_max = max_radius_m_;
  max_radius_m_ = std::max(max_radius_m_, type.radius_m);
  if (!disc_free(pose.position(), type.radius_m, kNoBody, &hit_robot, &hit_wall)) {
    max_radius_m_ = old_max;
    const std::string what = hit_wall ? "a wall" : "robot " + std::to_string(hit_robot.value_or(0));
    return unexpected(WorldError{WorldError::Kind::kBadPose,
                                 "robot " + std::to_string(id) + " at (" +
                                     std::to_string(pose.x_m) + ", " + std::to_string(pose.y_m) +
                                     ") overlaps " + what});
  }
  const std::size_t index = bodies_.size();
  bodies_.push_back(std::make_unique<Body>(id, type, pose, master_seed_));
  Body& b = *bodies_.back();
  b.pose.yaw_rad = wrap_angle(pose.yaw_rad);
  if (id < kDenseIds) {
    if (dense_index_.size() <= id) dense_index_.resize(std::size_t{id} + 1, kNoBody);
    dense_index_[id] = index;
  } else {
    index_.emplace(id, index);
  }
  body_position_m_.push_back(b.pose.position());
  body_radius_m_.push_back(type.radius_m);
  body_id_.push_back(id);
  hash_->insert(static_cast<int>(index), b.pose.position());
  b.radio_index = radio_->add_node(id, b.pose.position());
  b.next_laser_s = time_s();
  b.next_camera_s = time_s();
  if (b.battery.empty()) die(b);
  return id;
}

std::vector<RobotId> World::robot_ids() const {
  std::vector<RobotId> ids;
  ids.reserve(bodies_.size());
  for (const auto& b : bodies_) ids.push_back(b->id);
  return ids;
}

RobotState World::state_of(const Body& b) const {
  RobotState s;
  s.id = b.id;
  s.type_name = b.type.name;
  s.pose = b.pose;
  s.velocity = b.velocity;
  s.odometry_pose = b.odometry.pose();
  s.battery_level = b.battery.level();
  s.alive = b.alive;
  s.bumped = b.type.has_bumper && b.bumped;
  s.bumped_wall = s.bumped && b.bumped_wall;
  if (s.bumped) s.bumped_robot = b.bumped_robot;
  s.waypoints_done = b.mode != Body::Mode::kWaypoints || b.follower.done();
  return s;
}

std::optional<RobotState> World::robot(RobotId id) const {
  const Body* b = find(id);
  if (!b) return std::nullopt;
  return state_of(*b);
}

bool World::set_velocity(RobotId id, const Twist& command) {
  Body* b = find(id);
  if (!b || !b->alive) return false;
  b->mode = Body::Mode::kVelocity;
  b->command = command;
  return true;
}

bool World::set_waypoints(RobotId id, std::vector<Eigen::Vector2d> waypoints) {
  Body* b = find(id);
  if (!b || !b->alive) return false;
  b->mode = Body::Mode::kWaypoints;
  b->follower = WaypointFollower(std::move(waypoints), b->type.waypoint_tolerance_m);
  return true;
}

bool World::stop(RobotId id) { return set_velocity(id, Twist{}); }

bool World::kill(RobotId id) {
  Body* b = find(id);
  if (!b || !b->alive) return false;
  die(*b);
  return true;
}

void World::die(Body& b) {
  b.alive = false;
  b.battery.deplete();
  b.velocity = {};
  b.command = {};
  b.mode = Body::Mode::kVelocity;
  radio_->set_alive(b.radio_index, false);
}

const LaserScan* World::latest_laser(RobotId id) const {
  const Body* b = find(id);
  return b && b->laser ? &*b->laser : nullptr;
}

const CameraFrame* World::latest_camera(RobotId id) const {
  const Body* b = find(id);
  return b && b->camera ? &*b->camera : nullptr;
}

bool World::step() {
  if (paused_) return false;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i]->alive) move_body(i);
  }
  move_intruders();
  ++tick_;
  const double now = time_s();
  for (auto& bp : bodies_) {
    Body& b = *bp;
    if (!b.alive) continue;
    if (config_.charging.enabled &&
        (b.pose.position() - command_center_m_).norm() <= config_.charging.radius_m) {
      b.battery.charge(config_.charging.power_w, dt_s_);
    }
    // Radio energy: what this robot transmitted (as source or relay) since the last tick.
    const RadioStats& st = radio_->stats(b.radio_index);
    const std::uint64_t bytes = st.bytes_sent + st.bytes_relayed;
    BatteryUsage usage;
    usage.radio_bytes = bytes - b.radio_bytes_seen;
    b.radio_bytes_seen = bytes;
    b.battery.drain(usage);
    if (b.battery.empty()) {
      die(b);
      continue;
    }
    radio_->set_position(b.radio_index, b.pose.position());
    update_sensors(b);
  }
  if (now + 1e-9 >= next_connectivity_s_) {
    radio_->update_connectivity(now);
    while (next_connectivity_s_ <= now + 1e-9)
      next_connectivity_s_ += config_.radio.connectivity_period_s;
  }
  return true;
}

void World::step_for(double duration_s) {
  if (paused_) return;
  const double end = time_s() + duration_s;
  while (time_s() + 1e-9 < end && step()) {
  }
}

void World::update_sensors(Body& b) {
  const double now = time_s();
  if (b.type.laser.enabled && now + 1e-9 >= b.next_laser_s) {
    // The beams stop at other robots' bodies too (robots are solid when congestion is on;
    // with it off they are transparent, as in the paper's simulator). The spatial hash
    // yields only the bodies within laser range, never the whole team.
    laser_discs_.clear();
    if (config_.congestion) {
      const std::size_t self = index_of(b.id);
      const Eigen::Vector2d p = b.pose.position();
      const double reach = b.type.laser.max_range_m + max_radius_m_;
      hash_->for_each_near(p, reach, [&](int j) {
        const auto k = static_cast<std::size_t>(j);
        if (k == self) return;
        const double r = b.type.laser.max_range_m + body_radius_m_[k];
        if ((body_position_m_[k] - p).squaredNorm() < r * r) {
          laser_discs_.push_back({body_position_m_[k], body_radius_m_[k]});
        }
      });
    }
    b.laser = simulate_laser(*walls_, b.pose, b.type.laser, b.laser_rng(), now, laser_discs_);
    b.next_laser_s = std::max(b.next_laser_s + 1.0 / b.type.laser.rate_hz, now);
  }
  if (b.type.camera.enabled && now + 1e-9 >= b.next_camera_s) {
    b.camera = CameraFrame{now, simulate_camera(*walls_, b.pose, b.type.camera, targets_)};
    b.next_camera_s = std::max(b.next_camera_s + 1.0 / b.type.camera.rate_hz, now);
  }
}

SendOutcome World::send(const RadioFrame& frame) { return radio_->send(frame, time_s()); }

std::vector<DeliveredFrame> World::take_delivered() { return radio_->take_delivered(time_s()); }

GroundTruth World::snapshot(bool with_links) {
  GroundTruth g;
  g.time_s = time_s();
  g.robots.reserve(bodies_.size());
  for (const auto& b : bodies_) g.robots.push_back(state_of(*b));
  g.targets = targets_;
  if (with_links) g.links = radio_->links();
  g.links_time_s = radio_->connectivity_time_s();
  g.radio_total = radio_->total_stats();
  return g;
}

std::optional<Target> World::ooi() const {
  for (const Target& t : targets_) {
    if (t.is_ooi) return t;
  }
  return std::nullopt;
}

}  // namespace centibots::world
