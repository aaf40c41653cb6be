// Where things are put: the command center, base stations, the OOI, intruders, free poses.
#include <algorithm>
#include <cmath>
#include <random>

#include "body.hpp"
#include "centibots/world/command_center.hpp"

namespace centibots::world {

namespace {
struct Reachable {
  std::vector<std::uint8_t> flags;
  std::vector<int> cells;
};
long long clearance_key(double clearance_m) { return std::llround(clearance_m * 1e6); }
}  // namespace

const std::vector<int>& World::reachable(double clearance_m) const {
  auto& cells = reachable_cache_[clearance_key(clearance_m)];
  if (cells.empty()) {
    const auto flags = walls_->reachable_cells(command_center_m_, clearance_m);
    for (std::size_t i = 0; i < flags.size(); ++i) {
      if (flags[i]) cells.push_back(static_cast<int>(i));
    }
  }
  return cells;
}

Expected<bool, WorldError> World::init() {
  const OccupancyGrid& g = walls_->grid();
  const Eigen::Vector2d extent(g.width() * g.resolution_m(), g.height() * g.resolution_m());
  hash_ = std::make_unique<SpatialHash>(g.origin_m(), extent, kBucketM);
  if (config_.command_center_x_m) {
    command_center_m_ = {*config_.command_center_x_m, *config_.command_center_y_m};
    if (walls_->blocked_at(command_center_m_)) {
      return unexpected(
          WorldError{WorldError::Kind::kNoFreeSpace,
                     "world.command_center_x_m: the command center is not in free space"});
    }
  } else {
    const auto open = most_open_point(*walls_);
    if (!open) return unexpected(WorldError{WorldError::Kind::kNoFreeSpace, "the map has no free cell"});
    command_center_m_ = *open;
  }
  radio_ = std::make_unique<RadioMedium>(*walls_, config_.radio, master_seed_);
  for (const auto& bs : config_.base_stations) {
    radio_->add_node(bs.id, command_center_m_ + Eigen::Vector2d(bs.dx_m, bs.dy_m));
  }
  radio_->update_connectivity(0.0);  // base stations may sit in cells with no free space
  radio_->precompute_links();

  if (config_.ooi.enabled) {
    Target ooi{0, true, Eigen::Vector2d::Zero()};
    if (config_.ooi.x_m) {
      ooi.position_m = {*config_.ooi.x_m, *config_.ooi.y_m};
      if (walls_->blocked_at(ooi.position_m)) {
        return unexpected(WorldError{WorldError::Kind::kNoFreeSpace,
                                     "world.ooi.x_m: the OOI is not in free space"});
      }
    } else {
      const auto& cells = reachable(config_.ooi.clearance_m);
      if (cells.empty()) {
        return unexpected(WorldError{WorldError::Kind::kNoFreeSpace,
                                     "world.ooi: no reachable free space for the OOI"});
      }
      Rng rng = make_rng(master_seed_, "world.ooi");
      std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
      ooi.position_m = g.cell_center(g.cell_of_index(static_cast<std::size_t>(cells[pick(rng)])));
    }
    targets_.push_back(ooi);
  }
  if (config_.intruders.count > 0) {
    const auto& cells = reachable(config_.intruders.clearance_m);
    if (cells.empty()) {
      return unexpected(
          WorldError{WorldError::Kind::kNoFreeSpace, "world.intruders: no reachable free space"});
    }
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    for (int k = 0; k < config_.intruders.count; ++k) {
      const Eigen::Vector2d p =
          g.cell_center(g.cell_of_index(static_cast<std::size_t>(cells[pick(intruder_rng_)])));
      targets_.push_back({static_cast<TargetId>(k + 1), false, p});
      intruders_.push_back({p});
    }
  }
  return true;
}

void World::move_intruders() {
  if (intruders_.empty()) return;
  const OccupancyGrid& g = walls_->grid();
  const auto& cells = reachable(config_.intruders.clearance_m);
  const std::size_t first = targets_.size() - intruders_.size();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k < intruders_.size(); ++k) {
    Target& t = targets_[first + k];
    Intruder& in = intruders_[k];
    const Eigen::Vector2d to = in.goal_m - t.position_m;
    const double step = config_.intruders.speed_mps * dt_s_;
    if (to.norm() > step) {
      t.position_m += to.normalized() * step;
      continue;
    }
    t.position_m = in.goal_m;
    // A new straight leg to a reachable point in line of sight (a few tries, else wait).
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double a = 2.0 * M_PI * unit(intruder_rng_);
      const double d = config_.intruders.max_leg_m * unit(intruder_rng_);
      const Eigen::Vector2d goal = t.position_m + d * Eigen::Vector2d(std::cos(a), std::sin(a));
      const CellIndex c = g.cell_at(goal);
      if (!g.in_bounds(c) || walls_->blocked(c)) continue;
      if (!std::binary_search(cells.begin(), cells.end(), static_cast<int>(g.index(c)))) continue;
      if (!walls_->line_of_sight(t.position_m, goal)) continue;
      in.goal_m = goal;
      break;
    }
  }
}

Expected<Pose2d, WorldError> World::sample_free_pose(double radius_m, Rng& rng,
                                                     std::optional<Eigen::Vector2d> near_m,
                                                     double within_m) const {
  const OccupancyGrid& g = walls_->grid();
  const auto& cells = reachable(radius_m);
  if (cells.empty()) {
    return unexpected(WorldError{
        WorldError::Kind::kNoFreeSpace,
        "no reachable free space for a disc of radius " + std::to_string(radius_m) + " m"});
  }
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::optional<Pose2d> found;
  for (int attempt = 0; attempt < 20000 && !found; ++attempt) {
    Eigen::Vector2d p;
    if (near_m) {
      const double a = 2.0 * M_PI * unit(rng);
      const double d = within_m * std::sqrt(unit(rng));
      p = *near_m + d * Eigen::Vector2d(std::cos(a), std::sin(a));
      const CellIndex c = g.cell_at(p);
      if (!g.in_bounds(c) ||
          !std::binary_search(cells.begin(), cells.end(), static_cast<int>(g.index(c)))) {
        continue;
      }
    } else {
      const CellIndex c = g.cell_of_index(static_cast<std::size_t>(cells[pick(rng)]));
      p = g.cell_center(c) + g.resolution_m() * Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5);
    }
    if (disc_free(p, radius_m, kNoBody, nullptr, nullptr)) {
      found = Pose2d{p.x(), p.y(), wrap_angle(2.0 * M_PI * unit(rng))};
    }
  }
  if (!found) {
    return unexpected(
        WorldError{WorldError::Kind::kNoFreeSpace,
                   "no free pose found for a disc of radius " + std::to_string(radius_m) + " m"});
  }
  return *found;
}

}  // namespace centibots::world
