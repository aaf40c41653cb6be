#include "centibots/world/connectivity.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

namespace centibots::world {

namespace {
/// Trees kept per rebuild; beyond this the cache is dropped. At least 64, and as many as fit
/// in about 8 MB (a tree is two ints per node): 200 robots each sending to another keep all
/// 200 trees instead of recomputing a BFS for most frames (the cache thrashed at 64), while
/// 10k nodes keep 100 trees, 8 MB.
constexpr std::size_t kMinCachedTrees = 64;
constexpr std::size_t kCachedTreeBytes = std::size_t{8} << 20;
std::size_t max_cached_trees(std::size_t nodes) {
  return std::max(kMinCachedTrees, kCachedTreeBytes / (2 * sizeof(int) * std::max<std::size_t>(nodes, 1)));
}
}  // namespace

Connectivity::Connectivity(const WallMap& walls, const RadioConfig& config)
    : walls_(&walls), config_(config) {
  const OccupancyGrid& g = walls.grid();
  const double s = config_.cell_size_m;
  ncx_ = std::max(1, static_cast<int>(std::ceil(g.width() * g.resolution_m() / s)));
  ncy_ = std::max(1, static_cast<int>(std::ceil(g.height() * g.resolution_m() / s)));
  const auto n = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(ncy_);
  hostable_.assign(n, 0);
  links_.resize(n);
  links_ready_.assign(n, 0);
  cell_slot_.assign(n, -1);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (walls.blocked({x, y})) continue;
      hostable_[static_cast<std::size_t>(cell_of(g.cell_center({x, y})))] = 1;
    }
  }
}

double Connectivity::effective_range_m(int walls) const {
  if (config_.max_walls && walls > *config_.max_walls) return 0.0;
  return std::max(0.0, config_.range_m - walls * config_.range_loss_per_wall_m);
}

int Connectivity::cell_of(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d rel = (p - walls_->grid().origin_m()) / config_.cell_size_m;
  const int cx = std::clamp(static_cast<int>(std::floor(rel.x())), 0, ncx_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor(rel.y())), 0, ncy_ - 1);
  return cy * ncx_ + cx;
}

Eigen::Vector2d Connectivity::cell_center(int cell) const {
  const double s = config_.cell_size_m;
  return walls_->grid().origin_m() +
         Eigen::Vector2d(((cell % ncx_) + 0.5) * s, ((cell / ncx_) + 0.5) * s);
}

bool Connectivity::in_reach(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double d = (a - b).norm();
  if (d > config_.range_m) return false;
  const int ca = cell_of(a);
  const int cb = cell_of(b);
  for (int c : {ca, cb}) {
    if (!hostable_[static_cast<std::size_t>(c)]) make_hostable(c);
  }
  const auto& links = cell_links(ca);
  const auto it = std::lower_bound(links.begin(), links.end(), cb,
                                   [](const CellLink& l, int c) { return l.cell < c; });
  return it != links.end() && it->cell == cb && d <= it->range_m;
}

void Connectivity::make_hostable(int cell) {
  hostable_[static_cast<std::size_t>(cell)] = 1;
  // Lists computed before did not include this cell: recompute them lazily.
  std::fill(links_ready_.begin(), links_ready_.end(), 0);
}

const std::vector<Connectivity::CellLink>& Connectivity::cell_links(int cell) {
  auto& out = links_[static_cast<std::size_t>(cell)];
  if (links_ready_[static_cast<std::size_t>(cell)]) return out;
  out.clear();
  const double s = config_.cell_size_m;
  const int k = static_cast<int>(std::ceil(config_.range_m / s)) + 1;
  const int cx = cell % ncx_;
  const int cy = cell / ncx_;
  for (int y = std::max(0, cy - k); y <= std::min(ncy_ - 1, cy + k); ++y) {
    for (int x = std::max(0, cx - k); x <= std::min(ncx_ - 1, cx + k); ++x) {
      const int other = y * ncx_ + x;
      if (!hostable_[static_cast<std::size_t>(other)]) continue;
      if (other != cell && links_ready_[static_cast<std::size_t>(other)]) {
        // The rule is symmetric: reuse the other cell's entry (its list is sorted by cell).
        const auto& theirs = links_[static_cast<std::size_t>(other)];
        const auto it = std::lower_bound(theirs.begin(), theirs.end(), cell,
                                         [](const CellLink& l, int c) { return l.cell < c; });
        if (it != theirs.end() && it->cell == cell) out.push_back({other, it->range_m, it->full});
        continue;
      }
      const int ix = std::abs(x - cx);
      const int iy = std::abs(y - cy);
      const double d_min = s * std::hypot(std::max(ix - 1, 0), std::max(iy - 1, 0));
      const double d_max = s * std::hypot(ix + 1, iy + 1);
      if (d_min > config_.range_m) continue;
      int walls = 0;
      if (other != cell) {
        // Trace from the lower cell index so both cells see the same count; a wall the
        // centre itself sits in belongs to the cell, not to the path between them.
        const Eigen::Vector2d a = cell_center(std::min(cell, other));
        const Eigen::Vector2d b = cell_center(std::max(cell, other));
        // Stop tracing once more walls could not leave enough range (+2: the centres' own).
        int cap = config_.max_walls ? *config_.max_walls : 1 << 20;
        if (config_.range_loss_per_wall_m > 0.0) {
          cap = std::min(
              cap, static_cast<int>((config_.range_m - d_min) / config_.range_loss_per_wall_m));
        }
        cap += 2;
        walls = walls_->walls_crossed(a, b, cap);
        walls -= (walls_->blocked_at(a) ? 1 : 0) + (walls_->blocked_at(b) ? 1 : 0);
        walls = std::max(walls, 0);
      }
      const double r = effective_range_m(walls);
      if (r <= 0.0 || d_min > r) continue;
      out.push_back({other, static_cast<float>(r), d_max <= r});
    }
  }
  links_ready_[static_cast<std::size_t>(cell)] = 1;
  return out;
}

void Connectivity::precompute() {
  for (std::size_t c = 0; c < hostable_.size(); ++c) {
    if (hostable_[c]) cell_links(static_cast<int>(c));
  }
}

inline int Connectivity::find(int i) {
  while (uf_[static_cast<std::size_t>(i)] != i) {
    auto& p = uf_[static_cast<std::size_t>(i)];
    p = uf_[static_cast<std::size_t>(p)];
    i = p;
  }
  return i;
}

inline void Connectivity::unite(int a, int b) {
  a = find(a);
  b = find(b);
  if (a != b) uf_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

template <class F>
void Connectivity::for_each_node_in(int slot, F&& f) const {
  const auto s = static_cast<std::size_t>(slot);
  for (int i = occupied_start_[s]; i < occupied_start_[s + 1]; ++i) {
    f(sorted_nodes_[static_cast<std::size_t>(i)]);
  }
}

void Connectivity::rebuild(const std::vector<Eigen::Vector2d>& positions,
                           const std::vector<std::uint8_t>& alive) {
  positions_ = positions;
  alive_ = alive;
  alive_.resize(positions_.size(), 0);
  const std::size_t n = positions_.size();
  trees_.clear();
  for (const int c : occupied_) cell_slot_[static_cast<std::size_t>(c)] = -1;

  // Bin alive nodes by radio cell (sorted by cell, then node index: deterministic).
  node_cell_.assign(n, -1);
  sorted_nodes_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive_[i]) continue;
    const int c = cell_of(positions_[i]);
    if (!hostable_[static_cast<std::size_t>(c)]) make_hostable(c);
    node_cell_[i] = c;
    sorted_nodes_.push_back(static_cast<int>(i));
  }
  std::stable_sort(sorted_nodes_.begin(), sorted_nodes_.end(), [&](int a, int b) {
    return node_cell_[static_cast<std::size_t>(a)] < node_cell_[static_cast<std::size_t>(b)];
  });
  occupied_.clear();
  occupied_start_.clear();
  sorted_positions_.resize(sorted_nodes_.size());
  for (std::size_t k = 0; k < sorted_nodes_.size(); ++k) {
    const auto node = static_cast<std::size_t>(sorted_nodes_[k]);
    sorted_positions_[k] = positions_[node];
    const int c = node_cell_[node];
    if (occupied_.empty() || occupied_.back() != c) {
      cell_slot_[static_cast<std::size_t>(c)] = static_cast<int>(occupied_.size());
      occupied_.push_back(c);
      occupied_start_.push_back(static_cast<int>(k));
    }
  }
  occupied_start_.push_back(static_cast<int>(sorted_nodes_.size()));

  // Components over cells, not nodes: every cell is internally linked (cell_size_m *
  // sqrt(2) <= range_m, validated with the config), so one link between two cells joins
  // all their nodes. A cell pair is united once, not once per linked node pair.
  const std::size_t slots = occupied_.size();
  uf_.resize(slots);
  std::iota(uf_.begin(), uf_.end(), 0);
  if (full_adj_.size() < slots) full_adj_.resize(slots);
  for (std::size_t s = 0; s < slots; ++s) full_adj_[s].clear();
  self_full_.assign(slots, 0);
  partial_.clear();
  partial_start_.assign(n + 1, 0);

  // Node-level checks of one partial cell pair; nodes of slot a are at positions [a0, a1)
  // of the slot-sorted arrays. Returns whether any pair linked.
  const int* nodes = sorted_nodes_.data();
  const Eigen::Vector2d* pos = sorted_positions_.data();
  int* degree = partial_start_.data() + 1;
  const auto pair_checks = [&](int a0, int a1, int b0, int b1, bool same, double range_m) {
    const double r2 = range_m * range_m;
    bool any = false;
    for (int i = a0; i < a1; ++i) {
      const Eigen::Vector2d p = pos[i];
      for (int j = same ? i + 1 : b0; j < b1; ++j) {
        if ((p - pos[j]).squaredNorm() <= r2) {
          const int u = nodes[i];
          const int v = nodes[j];
          partial_.emplace_back(u, v);
          ++degree[u];
          ++degree[v];
          any = true;
        }
      }
    }
    return any;
  };
  for (std::size_t a = 0; a < slots; ++a) {
    const int cell = occupied_[a];
    const int a0 = occupied_start_[a];
    const int a1 = occupied_start_[a + 1];
    // Each cell pair once, from its lower cell: the list is sorted by cell, so start there.
    const auto& links = cell_links(cell);
    auto it = std::lower_bound(links.begin(), links.end(), cell,
                               [](const CellLink& l, int c) { return l.cell < c; });
    if (it != links.end() && it->cell == cell) {  // the cell with itself
      if (it->full) {
        self_full_[a] = 1;
      } else {
        (void)pair_checks(a0, a1, a0, a1, true, it->range_m);
      }
      ++it;
    }
    for (; it != links.end(); ++it) {
      const CellLink& l = *it;
      const int b = cell_slot_[static_cast<std::size_t>(l.cell)];
      if (b < 0) continue;
      const auto bs = static_cast<std::size_t>(b);
      if (l.full) {
        full_adj_[a].push_back(b);
        full_adj_[bs].push_back(static_cast<int>(a));
        unite(static_cast<int>(a), b);
      } else if (pair_checks(a0, a1, occupied_start_[bs], occupied_start_[bs + 1], false,
                             l.range_m)) {
        unite(static_cast<int>(a), b);
      }
    }
  }

  // Partial links as a CSR adjacency, both directions, each node's in list order.
  for (std::size_t i = 0; i < n; ++i) partial_start_[i + 1] += partial_start_[i];
  partial_adj_.resize(static_cast<std::size_t>(partial_start_[n]));
  partial_fill_.assign(partial_start_.begin(), partial_start_.end() - 1);
  for (const auto& [u, v] : partial_) {
    partial_adj_[static_cast<std::size_t>(partial_fill_[static_cast<std::size_t>(u)]++)] = v;
    partial_adj_[static_cast<std::size_t>(partial_fill_[static_cast<std::size_t>(v)]++)] = u;
  }

  // Numbered in order of each component's lowest node, as a node-level union-find would.
  component_.assign(n, -1);
  slot_component_.assign(slots, -1);
  component_count_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive_[i]) continue;
    const int slot = cell_slot_[static_cast<std::size_t>(node_cell_[i])];
    auto& id = slot_component_[static_cast<std::size_t>(find(slot))];
    if (id < 0) id = component_count_++;
    component_[i] = id;
  }
}

bool Connectivity::linked(int a, int b) const {
  if (a == b || !alive(a) || !alive(b)) return false;
  const int ca = node_cell_[static_cast<std::size_t>(a)];
  const int cb = node_cell_[static_cast<std::size_t>(b)];
  for (const CellLink& l : links_[static_cast<std::size_t>(ca)]) {
    if (l.cell != cb) continue;
    if (l.full) return true;
    const double r = l.range_m;
    return (positions_[static_cast<std::size_t>(a)] - positions_[static_cast<std::size_t>(b)])
               .squaredNorm() <= r * r;
  }
  return false;
}

std::vector<std::pair<int, int>> Connectivity::links() const {
  std::vector<std::pair<int, int>> out;
  const auto add = [&](int u, int v) { out.emplace_back(std::min(u, v), std::max(u, v)); };
  for (std::size_t a = 0; a < occupied_.size(); ++a) {
    if (self_full_[a]) {
      for (int i = occupied_start_[a]; i < occupied_start_[a + 1]; ++i) {
        for (int j = i + 1; j < occupied_start_[a + 1]; ++j) {
          add(sorted_nodes_[static_cast<std::size_t>(i)],
              sorted_nodes_[static_cast<std::size_t>(j)]);
        }
      }
    }
    for (const int b : full_adj_[a]) {
      if (b < static_cast<int>(a)) continue;
      for_each_node_in(static_cast<int>(a),
                       [&](int u) { for_each_node_in(b, [&](int v) { add(u, v); }); });
    }
  }
  for (std::size_t u = 0; u + 1 < partial_start_.size(); ++u) {
    for (int k = partial_start_[u]; k < partial_start_[u + 1]; ++k) {
      const int v = partial_adj_[static_cast<std::size_t>(k)];
      if (static_cast<int>(u) < v) out.emplace_back(static_cast<int>(u), v);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

const Connectivity::Tree& Connectivity::bfs(int root) {
  if (const auto it = trees_.find(root); it != trees_.end()) return it->second;
  if (trees_.size() >= max_cached_trees(positions_.size())) trees_.clear();
  Tree& t = trees_[root];
  const std::size_t n = positions_.size();
  t.hops.assign(n, -1);
  t.parent.assign(n, -1);
  if (root < 0 || static_cast<std::size_t>(root) >= n || !alive(root)) return t;
  std::vector<std::uint8_t> flooded(occupied_.size(), 0);
  std::deque<int> queue{root};
  t.hops[static_cast<std::size_t>(root)] = 0;
  const auto reach = [&](int from, int v) {
    auto& h = t.hops[static_cast<std::size_t>(v)];
    if (h >= 0) return;
    h = t.hops[static_cast<std::size_t>(from)] + 1;
    t.parent[static_cast<std::size_t>(v)] = from;
    queue.push_back(v);
  };
  // A cell flooded over a full link has every node reached at once: later floods skip it
  // (reach() would find each node done), so a BFS costs cell pairs, not node pairs.
  std::vector<std::uint8_t> filled(occupied_.size(), 0);
  const auto fill = [&](int u, int b) {
    auto& f = filled[static_cast<std::size_t>(b)];
    if (f) return;
    f = 1;
    for_each_node_in(b, [&](int v) { reach(u, v); });
  };
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    const int a = cell_slot_[static_cast<std::size_t>(node_cell_[static_cast<std::size_t>(u)])];
    // BFS pops in hop order, so the first node of a cell reaches its full neighbours best.
    if (!flooded[static_cast<std::size_t>(a)]) {
      flooded[static_cast<std::size_t>(a)] = 1;
      if (self_full_[static_cast<std::size_t>(a)]) fill(u, a);
      for (const int b : full_adj_[static_cast<std::size_t>(a)]) fill(u, b);
    }
    const auto us = static_cast<std::size_t>(u);
    for (int k = partial_start_[us]; k < partial_start_[us + 1]; ++k) {
      reach(u, partial_adj_[static_cast<std::size_t>(k)]);
    }
  }
  return t;
}

}  // namespace centibots::world
