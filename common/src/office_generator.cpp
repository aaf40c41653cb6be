#include "centibots/common/office_generator.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "centibots/common/rng.hpp"

namespace centibots {

void read_config(ConfigReader& r, OfficeGeneratorConfig& c) {
  r.get("seed", c.seed);
  r.get("width_m", c.width_m);
  r.get("height_m", c.height_m);
  r.get("resolution_m", c.resolution_m);
  r.get("wall_thickness_m", c.wall_thickness_m);
  r.get("corridor_width_m", c.corridor_width_m);
  r.get("door_width_m", c.door_width_m);
  r.get("room_depth_m", c.room_depth_m);
  r.get("room_width_min_m", c.room_width_min_m);
  r.get("room_width_max_m", c.room_width_max_m);
  r.get("block_length_m", c.block_length_m);
  r.get("open_area_probability", c.open_area_probability);
  r.get("connecting_door_probability", c.connecting_door_probability);
  r.get("clutter_per_room_max", c.clutter_per_room_max);
  r.get("margin_m", c.margin_m);
}

void validate(const OfficeGeneratorConfig& c, const std::string& path, ConfigErrors& e) {
  const auto key = [&](const char* k) { return path.empty() ? std::string(k) : path + "." + k; };
  const auto positive = [&](const char* k, double v) {
    if (!(v > 0.0)) e.add(key(k), "must be > 0, got " + std::to_string(v));
  };
  positive("resolution_m", c.resolution_m);
  positive("wall_thickness_m", c.wall_thickness_m);
  positive("corridor_width_m", c.corridor_width_m);
  positive("door_width_m", c.door_width_m);
  positive("room_depth_m", c.room_depth_m);
  positive("room_width_min_m", c.room_width_min_m);
  positive("block_length_m", c.block_length_m);
  if (c.room_width_max_m < c.room_width_min_m) {
    e.add(key("room_width_max_m"), "must be >= room_width_min_m");
  }
  if (c.width_m < 2.0 * c.room_depth_m || c.height_m < 2.0 * c.room_depth_m + c.corridor_width_m) {
    e.add(key("width_m"), "building too small for two rows of rooms and a corridor");
  }
  if (c.door_width_m + 2.0 * c.wall_thickness_m > c.room_width_min_m) {
    e.add(key("door_width_m"), "does not fit in the narrowest room");
  }
  for (const auto& [k, v] : {std::pair<const char*, double>{"open_area_probability", c.open_area_probability},
                             {"connecting_door_probability", c.connecting_door_probability}}) {
    if (v < 0.0 || v > 1.0) e.add(key(k), "must be in [0, 1], got " + std::to_string(v));
  }
  if (c.clutter_per_room_max < 0) e.add(key("clutter_per_room_max"), "must be >= 0");
  if (c.margin_m < 0.0) e.add(key("margin_m"), "must be >= 0");
}

namespace {

struct Rect {
  double x0, y0, x1, y1;
};

// Paints on the grid in building metres (interior lower-left at 0, 0).
class Painter {
 public:
  explicit Painter(OccupancyGrid& g) : g_(g) {}
  void fill(const Rect& r, std::int8_t v) {
    const double res = g_.resolution_m();
    const Eigen::Vector2d& o = g_.origin_m();
    // Cells whose centre lies inside the rectangle.
    const int cx0 = std::max(0, static_cast<int>(std::ceil((r.x0 - o.x()) / res - 0.5)));
    const int cy0 = std::max(0, static_cast<int>(std::ceil((r.y0 - o.y()) / res - 0.5)));
    const int cx1 = std::min(g_.width() - 1, static_cast<int>(std::floor((r.x1 - o.x()) / res - 0.5)));
    const int cy1 = std::min(g_.height() - 1, static_cast<int>(std::floor((r.y1 - o.y()) / res - 0.5)));
    for (int y = cy0; y <= cy1; ++y) {
      for (int x = cx0; x <= cx1; ++x) g_.set({x, y}, v);
    }
  }
  void hwall(double x0, double x1, double y, double t) { fill({x0 - t / 2, y - t / 2, x1 + t / 2, y + t / 2}, 100); }
  void vwall(double x, double y0, double y1, double t) { fill({x - t / 2, y0 - t / 2, x + t / 2, y1 + t / 2}, 100); }
  // Door gaps are a little deeper than the wall so that nothing of it remains.
  void hgap(double x0, double x1, double y, double t) { fill({x0, y - t, x1, y + t}, 0); }
  void vgap(double x, double y0, double y1, double t) { fill({x - t, y0, x + t, y1}, 0); }

 private:
  OccupancyGrid& g_;
};

double uniform(Rng& rng, double a, double b) {
  return a >= b ? a : std::uniform_real_distribution<double>(a, b)(rng);
}
bool chance(Rng& rng, double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }

// A strip of rooms between y0 and y1; the flags say which long sides have a
// corridor (a double strip has both and gets a spine wall).
struct Strip {
  double y0, y1;
  bool corridor_below, corridor_above;
};

class Builder {
 public:
  Builder(const OfficeGeneratorConfig& c, OfficeFloor& f)
      : c_(c), f_(f), paint_(f.grid), rng_(make_rng(c.seed, "office_generator")) {}

  void build() {
    const double t = c_.wall_thickness_m;
    paint_.fill({0, 0, c_.width_m, c_.height_m}, 0);
    paint_.hwall(0, c_.width_m, 0, t);
    paint_.hwall(0, c_.width_m, c_.height_m, t);
    paint_.vwall(0, 0, c_.height_m, t);
    paint_.vwall(c_.width_m, 0, c_.height_m, t);
    const std::vector<Strip> strips = layout_strips();
    const std::vector<double> vx = vertical_corridors();
    for (const Strip& s : strips) {
      const bool inner = s.corridor_below && s.corridor_above;
      // Inner strips are cut by the vertical corridors; outer ones run the whole width.
      std::vector<std::pair<double, double>> spans;
      double x = 0.0;
      if (inner) {
        for (double cx : vx) {
          spans.emplace_back(x, cx - c_.corridor_width_m / 2);
          x = cx + c_.corridor_width_m / 2;
        }
      }
      spans.emplace_back(x, c_.width_m);
      for (const auto& [a, b] : spans) block(s, a, b);
    }
  }

 private:
  std::vector<Strip> layout_strips() {
    const double s = c_.room_depth_m;
    const double cw = c_.corridor_width_m;
    // total = 2 single rows + (k - 1) double rows + k corridors
    const int k = std::max(1, static_cast<int>(std::lround((c_.height_m - 2 * s + 2 * s) / (2 * s + cw))));
    const double scale = (c_.height_m - k * cw) / (2 * s + (k - 1) * 2 * s);
    std::vector<double> depths;  // row depths of the k + 1 strips
    depths.push_back(s * scale);
    for (int i = 1; i < k; ++i) depths.push_back(2 * s * scale);
    depths.push_back(s * scale);
    // Jitter the corridor positions a little, keeping the total.
    for (std::size_t i = 0; i + 1 < depths.size(); ++i) {
      const double d = uniform(rng_, -0.1, 0.1) * std::min(depths[i], depths[i + 1]) / 2;
      depths[i] += d;
      depths[i + 1] -= d;
    }
    std::vector<Strip> strips;
    double y = 0.0;
    for (std::size_t i = 0; i < depths.size(); ++i) {
      strips.push_back({y, y + depths[i], i > 0, i + 1 < depths.size()});
      y += depths[i] + cw;
    }
    return strips;
  }

  std::vector<double> vertical_corridors() {
    const int n = std::max(0, static_cast<int>(std::lround(c_.width_m / c_.block_length_m)) - 1);
    std::vector<double> xs;
    for (int i = 1; i <= n; ++i) {
      const double step = c_.width_m / (n + 1);
      xs.push_back(i * step + uniform(rng_, -0.15, 0.15) * step);
    }
    return xs;
  }

  void block(const Strip& s, double x0, double x1) {
    const double t = c_.wall_thickness_m;
    paint_.hwall(x0, x1, s.y0, t);
    paint_.hwall(x0, x1, s.y1, t);
    paint_.vwall(x0, s.y0, s.y1, t);
    paint_.vwall(x1, s.y0, s.y1, t);
    const bool two_rows = s.corridor_below && s.corridor_above;
    const double ymid = (s.y0 + s.y1) / 2;
    // One optional open area per block, placed at a random unit index.
    const bool has_open = (x1 - x0) > 14.0 && chance(rng_, c_.open_area_probability);
    const double open_w = uniform(rng_, 8.0, std::min(14.0, (x1 - x0) * 0.6));
    const double open_at = uniform(rng_, x0, x1 - open_w);
    bool open_done = !has_open;
    double x = x0;
    double prev_wall = -1.0;
    while (x1 - x > 0.5) {
      if (!open_done && x >= open_at - c_.room_width_min_m) {
        double end = std::min(x1, x + open_w);
        if (x1 - end < c_.room_width_min_m) end = x1;
        open_area(s, x, end);
        x = end;
        open_done = true;
      } else {
        double w = uniform(rng_, c_.room_width_min_m, c_.room_width_max_m);
        if (x1 - (x + w) < c_.room_width_min_m) w = x1 - x;  // last room takes the rest
        if (two_rows) {
          room(x, x + w, s.y0, ymid, /*door_above=*/false);
          room(x, x + w, ymid, s.y1, /*door_above=*/true);
          paint_.hwall(x, x + w, ymid, t);
        } else {
          room(x, x + w, s.y0, s.y1, /*door_above=*/s.corridor_above);
        }
        if (prev_wall >= 0.0 && chance(rng_, c_.connecting_door_probability)) {
          const double ya = two_rows ? (chance(rng_, 0.5) ? s.y0 : ymid) : s.y0;
          const double yb = two_rows ? ya + (s.y1 - s.y0) / 2 : s.y1;
          const double yc = uniform(rng_, ya + 0.8, yb - 0.8 - c_.door_width_m);
          paint_.vgap(prev_wall, yc, yc + c_.door_width_m, t);
        }
        x += w;
      }
      if (x < x1 - 0.5) {
        paint_.vwall(x, s.y0, s.y1, t);
        prev_wall = x;
      }
    }
  }

  void room(double x0, double x1, double y0, double y1, bool door_above) {
    const double t = c_.wall_thickness_m;
    const double dw = c_.door_width_m;
    const double dx = uniform(rng_, x0 + t + 0.3, std::max(x0 + t + 0.3, x1 - t - 0.3 - dw));
    const double door_y = door_above ? y1 : y0;
    paint_.hgap(dx, dx + dw, door_y, t);
    ++f_.room_count;
    // Clutter against the walls, away from the door.
    const int n = std::uniform_int_distribution<int>(0, c_.clutter_per_room_max)(rng_);
    for (int i = 0; i < n; ++i) {
      const double w = uniform(rng_, 0.5, 1.6);
      const double d = uniform(rng_, 0.5, 0.8);
      const bool along_x = chance(rng_, 0.5);
      const double ww = along_x ? w : d;
      const double hh = along_x ? d : w;
      if (x1 - x0 < ww + 2 * t + 1.6 || y1 - y0 < hh + 2 * t + 1.6) continue;
      double cx = uniform(rng_, x0 + t / 2, x1 - t / 2 - ww);
      double cy = uniform(rng_, y0 + t / 2, y1 - t / 2 - hh);
      // Snap to the nearest side wall (cabinets and desks stand against walls).
      if (along_x) cy = (chance(rng_, 0.5) == door_above) ? y0 + t / 2 : y1 - t / 2 - hh;
      else cx = chance(rng_, 0.5) ? x0 + t / 2 : x1 - t / 2 - ww;
      const double door_cx = dx + dw / 2;
      const double near_door = std::abs(door_y - (cy + hh / 2)) < hh / 2 + 1.4 &&
                               std::abs(door_cx - (cx + ww / 2)) < ww / 2 + dw / 2 + 0.8;
      if (near_door) continue;
      paint_.fill({cx, cy, cx + ww, cy + hh}, 100);
      ++f_.clutter_count;
    }
  }

  void open_area(const Strip& s, double x0, double x1) {
    const double t = c_.wall_thickness_m;
    ++f_.open_area_count;
    // Wide openings on every corridor side.
    for (const auto& [has, y] : {std::pair<bool, double>{s.corridor_below, s.y0}, {s.corridor_above, s.y1}}) {
      if (!has) continue;
      const int openings = std::uniform_int_distribution<int>(1, 2)(rng_);
      for (int i = 0; i < openings; ++i) {
        const double seg = (x1 - x0) / openings;
        const double ox = uniform(rng_, x0 + i * seg + 0.5, x0 + (i + 1) * seg - 3.0);
        paint_.hgap(ox, ox + 2.5, y, t);
      }
    }
    // Desk islands on a 3.2 m pitch with 1.6 m aisles, kept off the walls.
    const double pitch = 3.2;
    for (double ix = x0 + 1.8; ix + 1.6 < x1 - 1.6; ix += pitch) {
      for (double iy = s.y0 + 1.8; iy + 1.6 < s.y1 - 1.6; iy += pitch) {
        if (!chance(rng_, 0.55)) continue;
        paint_.fill({ix, iy, ix + uniform(rng_, 0.8, 1.6), iy + uniform(rng_, 0.8, 1.6)}, 100);
        ++f_.clutter_count;
      }
    }
  }

  const OfficeGeneratorConfig& c_;
  OfficeFloor& f_;
  Painter paint_;
  Rng rng_;
};

// Keeps the largest 4-connected free region; pockets sealed by clutter become occupied.
void keep_largest_region(OccupancyGrid& g) {
  const auto n = g.cell_count();
  std::vector<int> label(n, -1);
  std::vector<std::size_t> sizes;
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0 || g.data()[s] != 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    stack.push_back(s);
    label[s] = id;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++sizes.back();
      const CellIndex c = g.cell_of_index(i);
      const CellIndex nb[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
      for (const CellIndex& q : nb) {
        if (!g.in_bounds(q)) continue;
        const std::size_t j = g.index(q);
        if (label[j] < 0 && g.data()[j] == 0) {
          label[j] = id;
          stack.push_back(j);
        }
      }
    }
  }
  if (sizes.empty()) return;
  const int best = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t i = 0; i < n; ++i) {
    if (g.data()[i] == 0 && label[i] != best) g.data()[i] = OccupancyGrid::kOccupied;
  }
}

}  // namespace

OfficeFloor generate_office(const OfficeGeneratorConfig& c) {
  OfficeFloor f;
  const double border = c.margin_m + c.wall_thickness_m;
  const int w = static_cast<int>(std::ceil((c.width_m + 2 * border) / c.resolution_m));
  const int h = static_cast<int>(std::ceil((c.height_m + 2 * border) / c.resolution_m));
  f.grid = OccupancyGrid(w, h, c.resolution_m, Eigen::Vector2d(-border, -border), OccupancyGrid::kUnknown);
  Builder(c, f).build();
  keep_largest_region(f.grid);
  std::size_t free_cells = 0;
  for (const auto v : f.grid.data()) free_cells += v == 0 ? 1 : 0;
  f.free_area_m2 = static_cast<double>(free_cells) * c.resolution_m * c.resolution_m;
  return f;
}

}  // namespace centibots
