#include "centibots/spare/tg_builder.hpp"

#include <cmath>
#include <deque>

#include "raw_graph.hpp"

namespace centibots::spare {

void read_config(ConfigReader& r, TgOptions& o) {
  r.get("robot_radius_m", o.robot_radius_m);
  r.get("sensor_range_m", o.sensor_range_m);
  r.get("extra_vertex_spacing_ratio", o.extra_vertex_spacing_ratio);
  r.get("merge_length_m", o.merge_length_m);
  r.get("spur_min_length_m", o.spur_min_length_m);
  r.get("spur_clearance_ratio", o.spur_clearance_ratio);
  r.get("working_resolution_m", o.working_resolution_m);
  r.get("max_unseen_fraction", o.max_unseen_fraction);
  r.get("max_coverage_vertices", o.max_coverage_vertices);
  r.get("corridor_half_width_min_m", o.corridor_half_width_min_m);
  r.get("corridor_half_width_max_m", o.corridor_half_width_max_m);
  r.get("corridor_min_length_m", o.corridor_min_length_m);
  r.get("skeleton_separation_ratio", o.skeleton_separation_ratio);
  r.get("skeleton_min_separation_cells", o.skeleton_min_separation_cells);
}

void validate(const TgOptions& o, const std::string& path, ConfigErrors& e) {
  const auto key = [&](const char* k) { return path.empty() ? std::string(k) : path + "." + k; };
  const auto check = [&](const char* k, double v, bool ok, const char* what) {
    if (!ok) e.add(key(k), std::string(what) + ", got " + std::to_string(v));
  };
  check("robot_radius_m", o.robot_radius_m, o.robot_radius_m >= 0.0, "must be >= 0");
  check("sensor_range_m", o.sensor_range_m, o.sensor_range_m > 0.0, "must be > 0");
  check("extra_vertex_spacing_ratio", o.extra_vertex_spacing_ratio, o.extra_vertex_spacing_ratio > 0.0,
        "must be > 0");
  check("merge_length_m", o.merge_length_m, o.merge_length_m >= 0.0, "must be >= 0");
  check("spur_min_length_m", o.spur_min_length_m, o.spur_min_length_m >= 0.0, "must be >= 0");
  check("corridor_half_width_max_m", o.corridor_half_width_max_m,
        o.corridor_half_width_max_m > o.corridor_half_width_min_m, "must be > corridor_half_width_min_m");
  check("corridor_min_length_m", o.corridor_min_length_m, o.corridor_min_length_m >= 0.0, "must be >= 0");
  if (o.skeleton_separation_ratio) {
    check("skeleton_separation_ratio", *o.skeleton_separation_ratio, *o.skeleton_separation_ratio > 0.0,
          "must be > 0");
  }
  check("spur_clearance_ratio", o.spur_clearance_ratio, o.spur_clearance_ratio >= 0.0, "must be >= 0");
  check("working_resolution_m", o.working_resolution_m, o.working_resolution_m > 0.0, "must be > 0");
  check("max_unseen_fraction", o.max_unseen_fraction, o.max_unseen_fraction >= 0.0 && o.max_unseen_fraction <= 1.0,
        "must be in [0, 1]");
  check("max_coverage_vertices", o.max_coverage_vertices, o.max_coverage_vertices >= 0, "must be >= 0");
  check("skeleton_min_separation_cells", o.skeleton_min_separation_cells,
        o.skeleton_min_separation_cells >= 1.0, "must be >= 1");
}

namespace {

// Keeps the skeleton cells the robot can reach from `start`: a flood fill over the cells
// with clearance >= the robot radius (the configuration space), the paper's
// "reachability filtering process based on the closest distance recorded in each cell".
Expected<int, SpareError> keep_reachable(Skeleton& s, const OccupancyGrid& grid, const Eigen::Vector2d& start_m,
                                         double radius_m) {
  const CellIndex c0 = grid.cell_at(start_m);
  if (!grid.is_free(c0)) {
    return unexpected(SpareError{SpareError::Kind::kStartNotFree,
                                 "start (" + std::to_string(start_m.x()) + ", " + std::to_string(start_m.y()) +
                                     ") is not in free space"});
  }
  const auto r = static_cast<float>(radius_m);
  const int w = grid.width();
  std::vector<std::uint8_t> seen(grid.cell_count(), 0);
  std::deque<std::size_t> q;
  // From the start, first walk through free space to the nearest cell the robot fits in.
  std::size_t seed = grid.index(c0);
  {
    std::deque<std::size_t> q0{seed};
    std::vector<std::uint8_t> seen0(grid.cell_count(), 0);
    seen0[seed] = 1;
    bool found = false;
    while (!q0.empty()) {
      const std::size_t i = q0.front();
      q0.pop_front();
      if (s.clearance_m[i] >= r) {
        seed = i;
        found = true;
        break;
      }
      const CellIndex c = grid.cell_of_index(i);
      for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                                CellIndex{c.x, c.y - 1}}) {
        if (grid.is_free(n) && seen0[grid.index(n)] == 0) {
          seen0[grid.index(n)] = 1;
          q0.push_back(grid.index(n));
        }
      }
    }
    if (!found) return unexpected(SpareError{SpareError::Kind::kNoFreeSpace, "the robot fits nowhere near the start"});
  }
  q.push_back(seed);
  seen[seed] = 1;
  while (!q.empty()) {
    const std::size_t i = q.front();
    q.pop_front();
    const int x = static_cast<int>(i % static_cast<std::size_t>(w));
    const int y = static_cast<int>(i / static_cast<std::size_t>(w));
    for (const CellIndex n : {CellIndex{x + 1, y}, CellIndex{x - 1, y}, CellIndex{x, y + 1}, CellIndex{x, y - 1}}) {
      if (!grid.in_bounds(n)) continue;
      const std::size_t j = grid.index(n);
      if (seen[j] == 0 && s.clearance_m[j] >= r) {
        seen[j] = 1;
        q.push_back(j);
      }
    }
  }
  std::vector<std::uint32_t> kept;
  for (const std::uint32_t i : s.cells) {
    if (seen[i] != 0) kept.push_back(i);
    else s.on[i] = 0;
  }
  s.cells.swap(kept);
  return static_cast<int>(s.cells.size());
}

// Without a start: keep the largest 8-connected skeleton component.
void keep_largest(Skeleton& s) {
  std::vector<std::int32_t> comp(s.on.size(), -1);
  std::vector<std::size_t> sizes;
  std::vector<std::uint32_t> stack;
  for (const std::uint32_t c : s.cells) {
    if (comp[c] >= 0) continue;
    const auto id = static_cast<std::int32_t>(sizes.size());
    sizes.push_back(0);
    comp[c] = id;
    stack.push_back(c);
    while (!stack.empty()) {
      const std::uint32_t i = stack.back();
      stack.pop_back();
      ++sizes.back();
      const int x = static_cast<int>(i % static_cast<std::uint32_t>(s.width));
      const int y = static_cast<int>(i / static_cast<std::uint32_t>(s.width));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const CellIndex n{x + dx, y + dy};
          if (!s.is_on(n)) continue;
          const auto j = static_cast<std::uint32_t>(n.y * s.width + n.x);
          if (comp[j] < 0) {
            comp[j] = id;
            stack.push_back(j);
          }
        }
      }
    }
  }
  if (sizes.empty()) return;
  const auto best = static_cast<std::int32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<std::uint32_t> kept;
  for (const std::uint32_t i : s.cells) {
    if (comp[i] == best) kept.push_back(i);
    else s.on[i] = 0;
  }
  s.cells.swap(kept);
}

// Coarsens by an integer factor: a coarse cell is occupied if any cell is, else unknown if
// any is, else free (so free space only shrinks and unknown is never free).
OccupancyGrid coarsen(const OccupancyGrid& g, int f) {
  const int w = (g.width() + f - 1) / f;
  const int h = (g.height() + f - 1) / f;
  OccupancyGrid out(w, h, g.resolution_m() * f, g.origin_m(), OccupancyGrid::kFree);
  out.set_origin_yaw_rad(g.origin_yaw_rad());
  auto& d = out.data();
  for (int y = 0; y < g.height(); ++y) {
    const std::size_t row = static_cast<std::size_t>(y / f) * static_cast<std::size_t>(w);
    for (int x = 0; x < g.width(); ++x) {
      const std::int8_t v = g.data()[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width()) + static_cast<std::size_t>(x)];
      std::int8_t& c = d[row + static_cast<std::size_t>(x / f)];
      if (v >= OccupancyGrid::kOccupied / 2) c = OccupancyGrid::kOccupied;
      else if (v < 0 && c != OccupancyGrid::kOccupied) c = OccupancyGrid::kUnknown;
    }
  }
  // Cells past the input's edge are outside the map.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if ((x + 1) * f > g.width() || (y + 1) * f > g.height()) {
        if (d[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] == OccupancyGrid::kFree) {
          d[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = OccupancyGrid::kUnknown;
        }
      }
    }
  }
  return out;
}

// Work-grid cells to the input grid's cells (the cell under the coarse cell's centre).
void to_input_cells(TopoGraph& tg, const OccupancyGrid& work, const OccupancyGrid& input) {
  const auto conv = [&](CellIndex c) { return input.cell_at(work.cell_center(c)); };
  for (int v = 0; v < tg.vertex_count(); ++v) tg.vertex(v).cell = conv(tg.vertex(v).cell);
  for (int e = 0; e < tg.edge_count(); ++e) {
    for (CellIndex& c : tg.edge_cells(e)) c = conv(c);
  }
}

}  // namespace

Expected<TgBuild, SpareError> build_topo_graph(const OccupancyGrid& grid, const TgOptions& o,
                                              const std::optional<Eigen::Vector2d>& start_m,
                                              const CancelFn& cancel) {
  using K = SpareError::Kind;
  if (grid.cell_count() == 0) return unexpected(SpareError{K::kEmptyMap, "the map has no cells"});
  const auto cancelled = [&] { return cancel && cancel(); };
  TgBuild out;
  const int factor = std::max(1, static_cast<int>(std::floor(o.working_resolution_m / grid.resolution_m() + 1e-6)));
  const bool coarse = factor > 1;
  if (coarse) out.work_grid = coarsen(grid, factor);
  const OccupancyGrid& work = coarse ? out.work_grid : grid;
  SkeletonOptions so;
  so.min_clearance_m = o.robot_radius_m;
  so.min_gap_m = 2.0 * o.robot_radius_m;
  so.separation_ratio = o.skeleton_separation_ratio;
  so.min_site_separation_cells = o.skeleton_min_separation_cells;
  out.skeleton = compute_skeleton(work, so);
  if (cancelled()) return unexpected(SpareError{K::kCancelled, "cancelled after the skeleton"});
  if (start_m) {
    auto kept = keep_reachable(out.skeleton, work, *start_m, o.robot_radius_m);
    if (!kept) return unexpected(kept.error());
  } else {
    keep_largest(out.skeleton);
  }
  if (out.skeleton.cells.empty()) {
    return unexpected(SpareError{K::kNoFreeSpace, "no skeleton cell with clearance >= robot_radius_m (" +
                                                      std::to_string(o.robot_radius_m) + " m)"});
  }
  detail::RawGraph raw = detail::trace_skeleton(out.skeleton, work);
  out.identified_vertices = raw.alive_vertices();
  if (cancelled()) return unexpected(SpareError{K::kCancelled, "cancelled after edge following"});
  detail::simplify(raw, o);
  detail::classify(raw, out.skeleton, work, o);
  out.filtered_vertices = raw.alive_vertices();
  out.graph = detail::finalize(raw, out.skeleton, work, o);
  out.coverage_vertices = detail::complete_coverage(out.graph, out.skeleton, work, o, out.unseen_fraction);
  if (coarse) to_input_cells(out.graph, work, grid);
  else out.work_grid = grid;
  if (out.graph.vertex_count() == 0) return unexpected(SpareError{K::kNoGraph, "the skeleton gave no vertex"});
  return out;
}

}  // namespace centibots::spare
