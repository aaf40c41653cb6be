// The paper's random baseline, the greedy baseline and the deterministic local descent the
// annealer ends with (see annealer.hpp).
#include <algorithm>
#include <numeric>

#include "centibots/spare/annealer.hpp"
#include "tracked.hpp"

namespace centibots::spare {
namespace detail {

std::vector<std::uint8_t> random_allocation(const CostModel& m, Fast& f, bool respect_count) {
  const int n = m.size();
  std::vector<std::uint8_t> alloc(static_cast<std::size_t>(n), 0);
  if (!respect_count) {
    for (auto& x : alloc) x = f.unit() < 0.5 ? 1 : 0;
    return alloc;
  }
  std::vector<int> ids(static_cast<std::size_t>(n));
  std::iota(ids.begin(), ids.end(), 0);
  const int k = std::min(n, m.desired_robots());
  for (int i = 0; i < k; ++i) {  // partial Fisher-Yates
    std::swap(ids[static_cast<std::size_t>(i)], ids[static_cast<std::size_t>(i + f.below(n - i))]);
    alloc[static_cast<std::size_t>(ids[static_cast<std::size_t>(i)])] = 1;
  }
  return alloc;
}

long greedy_fill(const CostModel& m, Tracked& t) {
  long moves = 0;
  while (true) {
    int best = -1;
    double best_d = -1e-9;
    for (int v = 0; v < m.size(); ++v) {
      if (t.a.allocated(v)) continue;
      ++moves;
      const double d = t.a.delta_toggle(v);
      if (d < best_d) {
        best_d = d;
        best = v;
      }
    }
    if (best < 0) break;
    t.toggle(best);
  }
  return moves;
}

long polish(const CostModel& m, Tracked& t, int max_passes) {
  long moves = 0;
  std::vector<int> robots;
  for (int pass = 0; pass < max_passes; ++pass) {
    bool improved = false;
    for (int v = 0; v < m.size(); ++v, ++moves) {
      if (t.a.delta_toggle(v) < -1e-9) {
        t.toggle(v);
        improved = true;
      }
    }
    robots = t.allocated_list();  // a copy: relocations reorder the list
    for (const int u : robots) {
      if (!t.a.allocated(u)) continue;
      int best = -1;
      double best_d = -1e-9;
      for (const CostModel::Near& nb : m.near(u)) {
        if (t.a.allocated(nb.v)) continue;
        ++moves;
        const double d = t.a.delta_relocate(u, nb.v);
        if (d < best_d) {
          best_d = d;
          best = nb.v;
        }
      }
      if (best >= 0) {
        t.toggle(u);
        t.toggle(best);
        improved = true;
      }
    }
    if (!improved) break;
  }
  return moves;
}

AnnealResult finish(const CostModel& m, std::vector<std::uint8_t> alloc, long moves) {
  AnnealResult r;
  r.cost = m.total(alloc);
  for (int v = 0; v < m.size(); ++v) {
    if (alloc[static_cast<std::size_t>(v)] != 0) r.placements.push_back(v);
  }
  r.alloc = std::move(alloc);
  r.moves = moves;
  return r;
}

}  // namespace detail

AnnealResult random_baseline(const CostModel& m, std::uint64_t seed, int samples) {
  detail::Fast f{derive_seed(seed, "spare.random_baseline")};
  double sum = 0.0;
  std::vector<std::uint8_t> first;
  for (int i = 0; i < std::max(1, samples); ++i) {
    auto alloc = detail::random_allocation(m, f, true);
    sum += m.total(alloc);
    if (i == 0) first = std::move(alloc);
  }
  AnnealResult r = detail::finish(m, std::move(first), 0);
  r.cost = sum / std::max(1, samples);
  return r;
}

AnnealResult greedy_baseline(const CostModel& m) {
  detail::Tracked t(m, std::vector<std::uint8_t>(static_cast<std::size_t>(m.size()), 0));
  const long moves = detail::greedy_fill(m, t);
  return detail::finish(m, t.a.flags(), moves);
}

}  // namespace centibots::spare
