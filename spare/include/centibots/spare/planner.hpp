#pragma once
// SPARE end to end, the API the spare service, the tool and the dispatchers use:
// build the TG once per map, then place robots for each mission stage.
#include <memory>
#include <optional>
#include <string>

#include "centibots/spare/annealer.hpp"
#include "centibots/spare/spare_config.hpp"
#include "centibots/spare/tg_builder.hpp"
#include "centibots/spare/visibility.hpp"

namespace centibots::spare {

struct PlaceRequest {
  std::string mission = "search";  ///< a key of SpareConfig::missions
  int robots = 10;                 ///< N_R*
  std::optional<Eigen::Vector2d> ooi_m;             ///< needed when w6 or w7 != 0
  std::optional<Eigen::Vector2d> command_center_m;  ///< needed when w6 != 0
  std::uint64_t seed = 1;
  StopWhen stop;
};

struct Placement {
  std::string mission;
  std::vector<int> vertices;    ///< allocated TG vertices
  double cost = 0.0;
  std::array<double, kCostCount> breakdown{};  ///< unweighted sum of each c_i
  std::vector<int> backbone;    ///< BB vertices (OOI -> command centre), empty without both
  std::optional<int> ooi_vertex;
  double random_cost = 0.0;     ///< mean of random allocations, for comparison
  double greedy_cost = 0.0;
  double anneal_ms = 0.0;       ///< annealing only
  bool deadline_reached = false;
};

class Planner {
 public:
  /// Builds the TG and its facts. `start_m` selects the reachable free space.
  static Expected<Planner, SpareError> create(const OccupancyGrid& grid, const SpareConfig& config,
                                              const std::optional<Eigen::Vector2d>& start_m = std::nullopt,
                                              const CancelFn& cancel = {});

  [[nodiscard]] const TopoGraph& graph() const { return build_->graph; }
  [[nodiscard]] const TgBuild& build() const { return *build_; }
  [[nodiscard]] const GraphFacts& facts() const { return *facts_; }
  [[nodiscard]] const SpareConfig& config() const { return config_; }
  /// TG construction and graph facts, milliseconds
  [[nodiscard]] double build_ms() const { return build_ms_; }
  /// vertex visibility for c5's coverage term (computed once per map), milliseconds
  [[nodiscard]] double visibility_ms() const { return visibility_ms_; }
  [[nodiscard]] const VertexVisibility& visibility() const { return *visibility_; }

  /// Path distance between vertices, metres (infinity when unreachable).
  [[nodiscard]] double distance_m(int a, int b) const { return facts_->distance_m(a, b); }
  [[nodiscard]] std::vector<int> path(int a, int b) const { return facts_->path(a, b); }
  /// The nearest vertex in line of sight of p (so not one behind a wall); the nearest in a
  /// straight line when none is in sight.
  [[nodiscard]] std::optional<int> nearest_vertex(const Eigen::Vector2d& p_m) const;

  /// The cost model of a request (its weights, robot count, backbone and OOI).
  [[nodiscard]] Expected<std::shared_ptr<const CostModel>, SpareError> model_for(const PlaceRequest& r,
                                                                                 MissionFacts* facts_out = nullptr) const;
  [[nodiscard]] Expected<Placement, SpareError> place(const PlaceRequest& request) const;

 private:
  Planner() = default;
  SpareConfig config_;
  std::shared_ptr<const TgBuild> build_;
  std::shared_ptr<const GraphFacts> facts_;
  std::shared_ptr<const VertexVisibility> visibility_;
  double build_ms_ = 0.0;
  double visibility_ms_ = 0.0;
};

}  // namespace centibots::spare
