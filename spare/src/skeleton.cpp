#include "centibots/spare/skeleton.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace centibots::spare {
namespace {

constexpr std::int32_t kInf = std::numeric_limits<std::int32_t>::max();
// Neighbours in circular order E, NE, N, NW, W, SW, S, SE (the order the connectivity number
// below relies on).
constexpr std::array<int, 8> kDx = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr std::array<int, 8> kDy = {0, 1, 1, 1, 0, -1, -1, -1};

// The wavefront result: squared distance (cells^2) to and coordinates of the nearest site.
struct Wavefront {
  std::vector<std::int32_t> dist2;
  std::vector<std::int16_t> sx;
  std::vector<std::int16_t> sy;
};

// Brushfire from the obstacle boundary, bucketed by squared Euclidean distance so that each
// cell settles with (almost always exactly) its nearest site; only free cells are touched.
Wavefront propagate(const OccupancyGrid& grid) {
  const int w = grid.width();
  const int h = grid.height();
  const std::size_t n = grid.cell_count();
  Wavefront f{std::vector<std::int32_t>(n, 0), std::vector<std::int16_t>(n, 0),
              std::vector<std::int16_t>(n, 0)};
  const auto& data = grid.data();
  const auto is_free = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    const std::int8_t v = data[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                               static_cast<std::size_t>(x)];
    return v >= 0 && v < OccupancyGrid::kOccupied / 2;
  };
  std::vector<std::vector<std::uint32_t>> buckets(3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                            static_cast<std::size_t>(x);
      if (!is_free(x, y)) continue;
      f.dist2[i] = kInf;
      // Seed the first layer: the nearest obstacle (or off-map) neighbour is the site.
      for (int k = 0; k < 8; ++k) {
        const int d2 = kDx[k] * kDx[k] + kDy[k] * kDy[k];
        if (!is_free(x + kDx[k], y + kDy[k]) && d2 < f.dist2[i]) {
          f.dist2[i] = d2;
          f.sx[i] = static_cast<std::int16_t>(x + kDx[k]);
          f.sy[i] = static_cast<std::int16_t>(y + kDy[k]);
        }
      }
      if (f.dist2[i] != kInf) buckets[static_cast<std::size_t>(f.dist2[i])].push_back(static_cast<std::uint32_t>(i));
    }
  }
  for (std::size_t b = 1; b < buckets.size(); ++b) {
    for (std::size_t k = 0; k < buckets[b].size(); ++k) {
      const std::uint32_t i = buckets[b][k];
      if (f.dist2[i] != static_cast<std::int32_t>(b)) continue;  // stale entry
      const int x = static_cast<int>(i % static_cast<std::uint32_t>(w));
      const int y = static_cast<int>(i / static_cast<std::uint32_t>(w));
      for (int d = 0; d < 8; ++d) {
        const int nx = x + kDx[d];
        const int ny = y + kDy[d];
        if (!is_free(nx, ny)) continue;
        const std::size_t j = static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(nx);
        const int dx = nx - f.sx[i];
        const int dy = ny - f.sy[i];
        const std::int32_t d2 = dx * dx + dy * dy;
        if (d2 >= f.dist2[j]) continue;
        f.dist2[j] = d2;
        f.sx[j] = f.sx[i];
        f.sy[j] = f.sy[i];
        const auto slot = static_cast<std::size_t>(std::max<std::int32_t>(d2, static_cast<std::int32_t>(b)));
        if (slot >= buckets.size()) buckets.resize(slot + 1);
        buckets[slot].push_back(static_cast<std::uint32_t>(j));
      }
    }
    std::vector<std::uint32_t>().swap(buckets[b]);
  }
  return f;
}

// 8-connectivity number (Yokoi): 1 means deleting the cell keeps the local topology.
std::array<bool, 256> make_simple_table() {
  std::array<bool, 256> t{};
  for (int m = 0; m < 256; ++m) {
    int n8 = 0;
    for (int k = 0; k < 8; k += 2) {
      const int a = 1 - ((m >> k) & 1);
      const int b = 1 - ((m >> ((k + 1) % 8)) & 1);
      const int c = 1 - ((m >> ((k + 2) % 8)) & 1);
      n8 += a - a * b * c;
    }
    t[static_cast<std::size_t>(m)] = n8 == 1;
  }
  return t;
}

float clearance_of(std::int32_t d2, double res) {
  // Centre to the nearest edge of the site cell: centre-to-centre minus half a cell.
  return static_cast<float>(std::max(0.0, (std::sqrt(static_cast<double>(d2)) - 0.5) * res));
}

}  // namespace

std::vector<float> wavefront_clearance(const OccupancyGrid& grid) {
  const Wavefront f = propagate(grid);
  std::vector<float> c(f.dist2.size(), 0.0F);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = f.dist2[i] > 0 ? clearance_of(f.dist2[i], grid.resolution_m()) : 0.0F;
  return c;
}

Skeleton compute_skeleton(const OccupancyGrid& grid, const SkeletonOptions& options) {
  const int w = grid.width();
  const int h = grid.height();
  const double res = grid.resolution_m();
  Skeleton s;
  s.width = w;
  s.height = h;
  s.on.assign(grid.cell_count(), 0);
  s.clearance_m.assign(grid.cell_count(), 0.0F);
  if (w == 0 || h == 0) return s;
  const Wavefront f = propagate(grid);
  for (std::size_t i = 0; i < f.dist2.size(); ++i) {
    if (f.dist2[i] > 0) s.clearance_m[i] = clearance_of(f.dist2[i], res);
  }
  // Where waves from well separated sites meet: test each 4-adjacent pair once.
  const double min_sep = std::max(options.min_site_separation_cells, options.min_gap_m / res);
  const double min_sep2 = min_sep * min_sep;
  const double ratio2 = options.separation_ratio ? *options.separation_ratio * *options.separation_ratio : 0.0;
  const auto min_c = static_cast<float>(options.min_clearance_m);
  std::vector<std::uint32_t> band;
  const auto mark = [&](std::size_t i) {
    if (s.on[i] == 0 && s.clearance_m[i] >= min_c) {
      s.on[i] = 1;
      band.push_back(static_cast<std::uint32_t>(i));
    }
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (f.dist2[p] <= 0) continue;
      for (int k = 0; k < 2; ++k) {
        const int nx = x + (k == 0 ? 1 : 0);
        const int ny = y + (k == 0 ? 0 : 1);
        if (nx >= w || ny >= h) continue;
        const std::size_t q = static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) + static_cast<std::size_t>(nx);
        if (f.dist2[q] <= 0) continue;
        const double dx = f.sx[p] - f.sx[q];
        const double dy = f.sy[p] - f.sy[q];
        const double sep2 = dx * dx + dy * dy;
        const double c2 = std::max(f.dist2[p], f.dist2[q]);
        if (sep2 > min_sep2 && sep2 > ratio2 * c2) {
          mark(p);
          mark(q);
        }
      }
    }
  }
  // Distance-ordered homotopic thinning (Pudney 1998): delete simple, non-end cells,
  // lowest clearance first, so the line that remains follows the clearance ridge.
  std::sort(band.begin(), band.end(), [&](std::uint32_t a, std::uint32_t b) {
    return f.dist2[a] != f.dist2[b] ? f.dist2[a] < f.dist2[b] : a < b;
  });
  static const std::array<bool, 256> simple = make_simple_table();
  const auto mask_of = [&](std::uint32_t i) {
    const int x = static_cast<int>(i % static_cast<std::uint32_t>(w));
    const int y = static_cast<int>(i / static_cast<std::uint32_t>(w));
    int m = 0;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (nx >= 0 && ny >= 0 && nx < w && ny < h &&
          s.on[static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) + static_cast<std::size_t>(nx)] != 0) {
        m |= 1 << k;
      }
    }
    return m;
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (const std::uint32_t i : band) {
      if (s.on[i] == 0) continue;
      const int m = mask_of(i);
      if (std::popcount(static_cast<unsigned>(m)) > 1 && simple[static_cast<std::size_t>(m)]) {
        s.on[i] = 0;
        changed = true;
      }
    }
  }
  for (const std::uint32_t i : band) {
    if (s.on[i] != 0) s.cells.push_back(i);
  }
  return s;
}

}  // namespace centibots::spare
