#include "centibots/spare/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

namespace centibots::spare {

Expected<Planner, SpareError> Planner::create(const OccupancyGrid& grid, const SpareConfig& config,
                                              const std::optional<Eigen::Vector2d>& start_m, const CancelFn& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  auto built = build_topo_graph(grid, config.graph, start_m, cancel);
  if (!built) return unexpected(built.error());
  Planner p;
  p.config_ = config;
  auto b = std::make_shared<TgBuild>(std::move(built).value());
  p.facts_ = std::make_shared<const GraphFacts>(b->graph);
  const auto t1 = std::chrono::steady_clock::now();
  p.build_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
  p.visibility_ = std::make_shared<const VertexVisibility>(
      vertex_visibility(b->work_grid, b->graph, config.costs.sensor_range_m, config.visibility_min_seen_fraction));
  p.build_ = std::move(b);
  p.visibility_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  return p;
}

namespace {

bool line_of_sight(const OccupancyGrid& g, CellIndex a, CellIndex b) {
  const int dx = std::abs(b.x - a.x);
  const int dy = -std::abs(b.y - a.y);
  const int sx = a.x < b.x ? 1 : -1;
  const int sy = a.y < b.y ? 1 : -1;
  int err = dx + dy;
  for (CellIndex p = a;;) {
    if (!g.is_free(p)) return false;
    if (p == b) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      p.x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      p.y += sy;
    }
  }
}

}  // namespace

std::optional<int> Planner::nearest_vertex(const Eigen::Vector2d& p_m) const {
  const TopoGraph& g = build_->graph;
  const OccupancyGrid& grid = build_->work_grid;
  // The nearest vertex in straight sight: candidates nearest first (ties: the lower index),
  // so the line tests, the costly part, stop at the first one seen (the robots' and the
  // dispatchers' travel costs ask this for every position).
  if (!p_m.allFinite()) return g.nearest_vertex(p_m);  // as before: no distance compares
  const CellIndex from = grid.cell_at(p_m);
  // Most often the nearest is seen: found by a scan (the heap's first, ties to the lower
  // index), without the heap's vector and its building.
  int first = -1;
  double first_d2 = std::numeric_limits<double>::infinity();
  for (int v = 0; v < g.vertex_count(); ++v) {
    const double d2 = (g.vertex(v).position_m - p_m).squaredNorm();
    if (first < 0 || d2 < first_d2) {
      first = v;
      first_d2 = d2;
    }
  }
  if (first < 0) return g.nearest_vertex(p_m);
  if (line_of_sight(grid, from, grid.cell_at(g.vertex(first).position_m))) return first;
  std::vector<std::pair<double, int>> by_distance(static_cast<std::size_t>(g.vertex_count()));
  for (int v = 0; v < g.vertex_count(); ++v) {
    by_distance[static_cast<std::size_t>(v)] = {(g.vertex(v).position_m - p_m).squaredNorm(), v};
  }
  // A heap, not a sort: the first few candidates are all it usually takes.
  const auto farther = [](const std::pair<double, int>& a, const std::pair<double, int>& b) { return b < a; };
  std::make_heap(by_distance.begin(), by_distance.end(), farther);
  for (auto end = by_distance.end(); end != by_distance.begin(); --end) {
    std::pop_heap(by_distance.begin(), end, farther);
    const int v = (end - 1)->second;
    if (v != first && line_of_sight(grid, from, grid.cell_at(g.vertex(v).position_m))) return v;
  }
  return g.nearest_vertex(p_m);
}

Expected<std::shared_ptr<const CostModel>, SpareError> Planner::model_for(const PlaceRequest& r,
                                                                          MissionFacts* facts_out) const {
  using K = SpareError::Kind;
  const auto it = config_.missions.find(r.mission);
  if (it == config_.missions.end()) {
    std::string names;
    for (const auto& [name, w] : config_.missions) names += (names.empty() ? "" : "|") + name;
    return unexpected(SpareError{K::kBadRequest, "unknown mission '" + r.mission + "' (have " + names + ")"});
  }
  if (r.robots < 1) return unexpected(SpareError{K::kBadRequest, "robots must be >= 1"});
  const CostWeights& w = it->second;
  MissionFacts mf;
  if ((w[5] != 0 || w[6] != 0) && !r.ooi_m) {
    return unexpected(SpareError{K::kBadRequest, "mission '" + r.mission + "' needs the OOI position (w6/w7 != 0)"});
  }
  if (w[5] != 0 && !r.command_center_m) {
    return unexpected(SpareError{K::kBadRequest, "mission '" + r.mission + "' needs the command centre (w6 != 0)"});
  }
  if (r.ooi_m) mf.ooi_vertex = nearest_vertex(*r.ooi_m);
  if (r.ooi_m && r.command_center_m) {
    const auto cc = nearest_vertex(*r.command_center_m);
    if (mf.ooi_vertex && cc) {
      mf.backbone.assign(static_cast<std::size_t>(graph().vertex_count()), 0);
      for (const int v : backbone(*facts_, *mf.ooi_vertex, *cc)) mf.backbone[static_cast<std::size_t>(v)] = 1;
    }
  }
  CostParams params = config_.costs;
  params.desired_robots = r.robots;
  mf.sees = &visibility_->sees;
  auto model = std::make_shared<const CostModel>(graph(), *facts_, w, params, mf);
  if (facts_out != nullptr) *facts_out = std::move(mf);
  return std::shared_ptr<const CostModel>(std::move(model));
}

Expected<Placement, SpareError> Planner::place(const PlaceRequest& r) const {
  MissionFacts mf;
  auto model = model_for(r, &mf);
  if (!model) return unexpected(model.error());
  const auto t0 = std::chrono::steady_clock::now();
  auto sa = anneal(**model, config_.annealing, r.seed, r.stop);
  const auto t1 = std::chrono::steady_clock::now();
  if (!sa) return unexpected(sa.error());
  Placement p;
  p.mission = r.mission;
  p.vertices = sa->placements;
  p.cost = sa->cost;
  p.breakdown = (*model)->breakdown(sa->alloc);
  p.ooi_vertex = mf.ooi_vertex;
  if (r.ooi_m && r.command_center_m) {
    const auto cc = nearest_vertex(*r.command_center_m);
    if (mf.ooi_vertex && cc) p.backbone = backbone(*facts_, *mf.ooi_vertex, *cc);
  }
  p.random_cost = random_baseline(**model, r.seed).cost;
  p.greedy_cost = greedy_baseline(**model).cost;
  p.anneal_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  p.deadline_reached = sa->deadline_reached;
  return p;
}

}  // namespace centibots::spare
