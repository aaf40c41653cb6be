// The paper's random baseline, the greedy baseline, and what the annealer ends with (see
// annealer.hpp): the single-move descent, the exact window descent and the iterated local
// search built on it.
#include <algorithm>
#include <bit>
#include <cstdlib>
#include <numeric>
#include <string>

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
  // The greedy rule (add the vertex with the best delta while it is negative) with each
  // vertex's delta cached: adding b changes only the deltas for_each_affected lists, and the
  // c10 term, which is the same for every vertex and changes only when the count crosses
  // N_R*. The cached values are the ones a full scan would compute, so the allocation is that
  // of the plain rescanning greedy, at a fraction of the evaluations. The best is the top of
  // a heap of (delta, vertex), the smallest delta first and ties to the smallest id (the
  // first minimum of a scan in id order); an entry is stale when its vertex was allocated or
  // its delta refreshed since, and is dropped when it comes up. A scan of every vertex per
  // robot added took a twentieth of an annealing of willow_garage, its branch mispredicted.
  const int n = m.size();
  const auto sn = static_cast<std::size_t>(n);
  std::vector<double> delta(sn, 0.0);
  std::vector<std::uint32_t> mark(sn, 0);
  std::uint32_t stamp = 0;
  long moves = 0;
  struct Entry {
    double d;
    int v;
  };
  const auto after = [](const Entry& a, const Entry& b) { return a.d > b.d || (a.d == b.d && a.v > b.v); };
  std::vector<Entry> heap;
  const auto refresh = [&](int v) {
    if (t.a.allocated(v)) return;
    const double d = t.delta_toggle(v);
    delta[static_cast<std::size_t>(v)] = d;
    ++moves;
    if (d < -1e-9) {  // only improving additions can be chosen
      heap.push_back({d, v});
      std::push_heap(heap.begin(), heap.end(), after);
    }
  };
  const auto refresh_all = [&] {
    heap.clear();
    for (int v = 0; v < n; ++v) refresh(v);
  };
  // Only additions: the c10 term of an addition changes when the count reaches N_R*.
  const auto c10_step = [&] { return t.a.count() < m.desired_robots(); };
  refresh_all();
  bool step = c10_step();
  while (true) {
    while (!heap.empty() && (t.a.allocated(heap.front().v) || delta[static_cast<std::size_t>(heap.front().v)] != heap.front().d)) {
      std::pop_heap(heap.begin(), heap.end(), after);
      heap.pop_back();
    }
    if (heap.empty()) break;
    const int best = heap.front().v;
    t.toggle(best);
    if (c10_step() != step) {  // reached N_R*: every delta's c10 term changed
      step = c10_step();
      refresh_all();
      continue;
    }
    ++stamp;
    for_each_affected(m, t, best, [&](int v) {
      if (mark[static_cast<std::size_t>(v)] == stamp) return;
      mark[static_cast<std::size_t>(v)] = stamp;
      refresh(v);
    });
  }
  return moves;
}

long polish(const CostModel& m, Tracked& t, int max_passes, const std::vector<int>* changed_only) {
  // Incremental bookkeeping: changed[y] is the clock of the last toggle that could change y's
  // toggle delta (for_each_affected), or of the count crossing N_R*; a vertex evaluated since
  // then would give the same, not improving, delta and is skipped, and so is a robot none of
  // whose relocation targets (near it) nor itself changed since its last scan. The moves
  // taken are those of the full rescan, in the same order.
  const auto sn = static_cast<std::size_t>(m.size());
  // With changed_only, t was a local minimum before those vertices were toggled: every
  // vertex counts as seen then (clock 0) and only what their toggles affect as changed since.
  std::vector<long> changed(sn, 0);
  std::vector<long> toggle_seen(sn, changed_only != nullptr ? 0 : -1);
  std::vector<long> reloc_seen(sn, changed_only != nullptr ? 0 : -1);
  long clock = 0;
  if (changed_only != nullptr) {
    clock = 1;
    for (const int x : *changed_only) for_each_affected(m, t, x, [&](int y) { changed[static_cast<std::size_t>(y)] = clock; });
  }
  long regime_at = 0;
  int regime = count_regime(m, t);
  const auto apply = [&](int x) {
    t.toggle(x);
    ++clock;
    for_each_affected(m, t, x, [&](int y) { changed[static_cast<std::size_t>(y)] = clock; });
    if (count_regime(m, t) != regime) {
      regime = count_regime(m, t);
      regime_at = clock;
    }
  };
  long moves = 0;
  std::vector<int> robots;
  for (int pass = 0; pass < max_passes; ++pass) {
    bool improved = false;
    for (int v = 0; v < m.size(); ++v) {
      const auto sv = static_cast<std::size_t>(v);
      if (toggle_seen[sv] >= std::max(changed[sv], regime_at)) continue;
      toggle_seen[sv] = clock;
      ++moves;
      if (t.delta_toggle(v) < -1e-9) {
        apply(v);
        improved = true;
      }
    }
    robots = t.allocated_list();  // a copy: relocations reorder the list
    for (const int u : robots) {
      const auto su = static_cast<std::size_t>(u);
      if (!t.a.allocated(u)) continue;
      // A relocation's delta reads what the toggles of u and of its target read (no c10).
      bool stale = reloc_seen[su] < changed[su];
      for (const CostModel::Near& nb : m.near(u)) stale = stale || reloc_seen[su] < changed[static_cast<std::size_t>(nb.v)];
      if (!stale) continue;
      reloc_seen[su] = clock;
      // u out, then each target's toggle delta, then u back: the deltas of delta_relocate at
      // about a third of its cost (one walk of each target's neighbourhood instead of two).
      // Allocation's own toggle, not Tracked's, so the robot list keeps its order.
      int best = -1;
      double best_d = -1e-9;
      const double out = t.toggle_unlisted(u);
      for (const CostModel::Near& nb : m.near(u)) {
        if (nb.v == u || t.a.allocated(nb.v)) continue;
        ++moves;
        const double d = out + t.delta_toggle(nb.v);
        if (d < best_d) {
          best_d = d;
          best = nb.v;
        }
      }
      t.toggle_unlisted(u);
      if (best >= 0) {
        apply(u);
        apply(best);
        improved = true;
      }
    }
    if (!improved) break;
  }
  return moves;
}

namespace {

// The toggles a kick and its descent made, for undoing them, and how many vertices were
// toggled an odd number of times: none means the allocation is back where the kick started.
struct Journal {
  std::vector<int> toggled;
  std::vector<std::uint8_t> odd;
  int odd_count = 0;
  explicit Journal(int n) : odd(static_cast<std::size_t>(n), 0) {}
  void push(int v) {
    toggled.push_back(v);
    auto& o = odd[static_cast<std::size_t>(v)];
    o ^= 1U;
    odd_count += o != 0 ? 1 : -1;
  }
  [[nodiscard]] bool back_at_start() const { return odd_count == 0; }
  void clear() {
    for (const int v : toggled) odd[static_cast<std::size_t>(v)] = 0;
    toggled.clear();
    odd_count = 0;
  }
};

// The vertices w set to their cheapest subset by a Gray-code walk (one toggle per subset).
// Returns true when it changed; `journal` (when given) gets every vertex toggled, so the
// caller can undo. `moves` counts a move per subset visited.
//
// The walk visits the subsets in the order of the Gray code over all of w, but w[0], the bit
// that code flips on every other step, is never toggled: each state of the others is paired
// with its w[0]-flipped twin, read as a delta (Allocation::delta_toggle, no writes). About
// half the toggles (7 toggles and 8 deltas instead of 15 toggles for a window of 4), the
// same subsets compared in the same order, the same choice (the costs are exact sums). The
// robot list is kept as the toggles of w[0] would have left it (Tracked::relist), so the
// random picks after it, and every placement, are those of the plain walk.
bool cheapest_subset(Tracked& t, const std::vector<int>& w, long& moves, Journal* journal) {
  const auto k = static_cast<unsigned>(w.size());
  if (k == 0) return false;
  const unsigned half = 1U << (k - 1);  // states of w[1..k-1]
  const double start = t.a.cost();
  double best = start;
  unsigned best_code = 0;  // Gray code of the best subset over all of w, relative to the start
  const int first = w[0];
  for (unsigned j = 0; j < half; ++j) {
    if (j > 0) t.toggle(w[static_cast<std::size_t>(std::countr_zero(j) + 1)]);  // code step 2j
    const unsigned high = (j ^ (j >> 1)) << 1;  // the others' state, as bits 1..k-1
    const double here = t.a.cost();
    const double flipped = here + t.delta_toggle(first);
    // Code step 2j has w[0] flipped when j is odd, step 2j + 1 the other way round.
    const bool odd = (j & 1U) != 0;
    const double a = odd ? flipped : here;
    const double b = odd ? here : flipped;
    if (j > 0 && a < best - 1e-6) {
      best = a;
      best_code = high | (odd ? 1U : 0U);
    }
    if (b < best - 1e-6) {
      best = b;
      best_code = high | (odd ? 0U : 1U);
    }
    t.relist(first);  // code step 2j + 1 toggled w[0]
  }
  moves += static_cast<long>(2 * half - 1);
  // Now at the others' last Gray state, w[0] as at the start (listed as the walk left it);
  // toggle to the best subset, w[0] first, as the plain walk does.
  const unsigned walked = ((2 * half - 1) ^ ((2 * half - 1) >> 1)) ^ best_code;
  if ((walked & 1U) != 0) t.relist(first);
  if ((best_code & 1U) != 0) t.toggle_unlisted(first);
  for (unsigned bit = 1; bit < k; ++bit) {
    if ((walked >> bit) & 1U) t.toggle(w[bit]);
  }
  if (journal != nullptr) {
    for (unsigned bit = 0; bit < k; ++bit) {
      if ((best_code >> bit) & 1U) journal->push(w[bit]);
    }
  }
  return best_code != 0;
}

// One window: vertex c and its window - 1 nearest vertices.
bool best_window(const CostModel& m, Tracked& t, int c, int window, std::vector<int>& w, long& moves,
                 Journal* journal) {
  w.assign(1, c);
  for (const CostModel::Near& nb : m.near(c)) {
    if (static_cast<int>(w.size()) >= window) break;
    w.push_back(nb.v);
  }
  return cheapest_subset(t, w, moves, journal);
}

// A set of vertex ids as a bitset, read out in increasing order: the windows' seed lists are
// sorted and without duplicates, and a std::sort and std::unique of each list took ~3 % of
// an annealing of willow_garage; this gives the same lists.
class VertexSet {
 public:
  explicit VertexSet(int n) : words_((static_cast<std::size_t>(n) + 63) / 64, 0) {}
  void insert(int v) {
    const auto w = static_cast<std::size_t>(v) >> 6;
    words_[w] |= std::uint64_t{1} << (static_cast<unsigned>(v) & 63U);
    lo_ = std::min(lo_, w);
    hi_ = std::max(hi_, w + 1);
  }
  /// Appends the set's ids to out in increasing order and empties the set.
  void drain(std::vector<int>& out) {
    for (std::size_t w = lo_; w < hi_; ++w) {
      for (std::uint64_t b = words_[w]; b != 0; b &= b - 1) out.push_back(static_cast<int>(w * 64 + static_cast<std::size_t>(std::countr_zero(b))));
      words_[w] = 0;
    }
    lo_ = words_.size();
    hi_ = 0;
  }
  void clear() {
    std::fill(words_.begin() + static_cast<std::ptrdiff_t>(std::min(lo_, hi_)), words_.begin() + static_cast<std::ptrdiff_t>(hi_), 0);
    lo_ = words_.size();
    hi_ = 0;
  }

 private:
  std::vector<std::uint64_t> words_;
  std::size_t lo_ = words_.size();
  std::size_t hi_ = 0;
};

// Scratch reused across window descents.
struct WindowScratch {
  VertexSet next;
  std::vector<int> w;
  explicit WindowScratch(int n) : next(n) {}
};

// Windows centred on the robots among `seeds`, then on the robots near any change, until
// none changes or max_passes rounds (`seeds` is used up). With a journal (a kick's descent),
// it stops as soon as a window takes the allocation back to where the kick started: the kick
// failed, and the windows after it would only re-examine the local minimum it came from
// (2,140 of 4,294 kicks on willow_garage end so; stopping there cuts the kick search's
// toggles by a third, 504,668 -> 341,251 over the benchmark's 14 runs).
long window_descent(const CostModel& m, Tracked& t, std::vector<int>& seeds, int window, int max_passes,
                    Journal* journal, WindowScratch& s) {
  long moves = 0;
  auto& w = s.w;
  auto& next = s.next;
  for (int pass = 0; pass < max_passes && !seeds.empty(); ++pass) {
    for (const int c : seeds) {
      if (!t.a.allocated(c)) continue;  // moved by an earlier window of this pass
      if (!best_window(m, t, c, window, w, moves, journal)) continue;
      if (journal != nullptr && journal->back_at_start()) {
        next.clear();  // for the next descent
        return moves;
      }
      for (const int x : w) {
        for (const CostModel::Near& nb : m.near(x)) next.insert(nb.v);
        next.insert(x);
      }
    }
    seeds.clear();
    next.drain(seeds);
  }
  return moves;
}

}  // namespace

long window_polish(const CostModel& m, Tracked& t, int window, int max_passes, const std::vector<int>* changed_only) {
  // Every subset of a small window (a robot and the vertices nearest it along paths) is
  // visited in Gray-code order, so each step is one toggle with its local delta; the window
  // ends on its cheapest subset. This shifts two or three robots at once (a chain of robots
  // along a corridor moving by one vertex), which no single toggle or relocation can do
  // without going uphill. The start subset is a candidate, so the cost never increases.
  // After the first pass only windows near a change are looked at again.
  window = std::clamp(window, 1, 16);
  std::vector<int> seeds;
  if (changed_only == nullptr) {
    seeds = t.allocated_list();
    std::sort(seeds.begin(), seeds.end());
  } else {
    // The windows a change can reach, as window_descent's later passes pick them.
    for (const int x : *changed_only) {
      seeds.push_back(x);
      for (const CostModel::Near& nb : m.near(x)) seeds.push_back(nb.v);
    }
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  }
  WindowScratch scratch(m.size());
  return window_descent(m, t, seeds, window, max_passes, nullptr, scratch);
}

long coverage_windows(const CostModel& m, Tracked& t, int window, int robots, int max_passes) {
  // A vertex no robot sees costs c5's deallocate value. Seeing it often takes several robots
  // moved at once: on willow_garage, one robot off a junction and three onto the vertices
  // around it, two of them dead ends (-48), which is uphill for every single move and outside
  // every window centred on a robot. So the window here is centred on the unseen vertex: it, the robots nearest
  // it and its nearest free vertices, all subsets tried; never raises the cost.
  window = std::clamp(window, 1, 16);
  robots = std::clamp(robots, 0, window - 1);
  long moves = 0;
  std::vector<int> w;
  const auto seen = [&](int x) {
    for (const int u : m.seen_from(x)) {
      if (t.a.allocated(u)) return true;
    }
    return false;
  };
  for (int pass = 0; pass < max_passes; ++pass) {
    bool changed = false;
    for (int x = 0; x < m.size(); ++x) {
      if (t.a.allocated(x) || seen(x)) continue;
      w.assign(1, x);
      for (const CostModel::Near& nb : m.near(x)) {
        if (static_cast<int>(w.size()) > robots) break;
        if (t.a.allocated(nb.v)) w.push_back(nb.v);
      }
      for (const CostModel::Near& nb : m.near(x)) {
        if (static_cast<int>(w.size()) >= window) break;
        if (!t.a.allocated(nb.v)) w.push_back(nb.v);
      }
      changed = cheapest_subset(t, w, moves, nullptr) || changed;
    }
    if (!changed) break;
  }
  return moves;
}

long kick_search(const CostModel& m, Tracked& t, Fast& f, int window, long kicks, long min_moves,
                 const std::function<bool()>& stop) {
  // Iterated local search: a random robot jumps to a random vertex near it, the windows
  // around it descend, and the result is kept unless it is worse (ties are kept, so the
  // search drifts across plateaus); otherwise every toggle is undone.
  long moves = 0;
  window = std::clamp(window, 1, 16);
  WindowScratch scratch(m.size());
  Journal journal(m.size());
  std::vector<int> seeds;
  // Each attempt counts as a move, so the floor ends even when no kick is possible.
  for (long it = 0; (it < kicks || moves < min_moves) && t.any(); ++it, ++moves) {
    if (stop && it % 32 == 31 && stop()) break;
    const double start = t.a.cost();
    seeds.clear();
    journal.clear();
    const int u = t.random_allocated(f);
    const auto& near = m.near(u);
    if (near.empty()) continue;
    const int v = near[static_cast<std::size_t>(f.below(static_cast<int>(near.size())))].v;
    if (t.a.allocated(v)) continue;
    journal.push(u);
    journal.push(v);
    t.toggle(u);
    t.toggle(v);
    scratch.next.insert(v);
    for (const CostModel::Near& nb : m.near(v)) scratch.next.insert(nb.v);
    for (const CostModel::Near& nb : near) scratch.next.insert(nb.v);
    scratch.next.drain(seeds);
    // In id order. The kicked robot's own window last (the windows around it adapting to the
    // kick first) lowered the mean search cost over 31 seeds on 11 of 12 benchmark maps
    // (willow_garage 1965 -> 1939) but raised the shipped office's (-1386 -> -1382), and the
    // protect placement it gave there put guard posts beyond radio reach of the base in the
    // twin (Twin.ProtectStageOccupiesEveryGuardPost: 11 of 16 held). Not taken.
    moves += 2 + window_descent(m, t, seeds, window, 3, &journal, scratch);
    if (t.a.cost() > start + 1e-6) {
      for (auto r = journal.toggled.rbegin(); r != journal.toggled.rend(); ++r) t.toggle(*r);
    }
  }
  return moves;
}

long partition_crossover(const CostModel& m, Tracked& t, const std::vector<std::uint8_t>& other) {
  // Two allocations that are each a local minimum mostly differ in separate places; with the
  // count beyond N_R* in both (c10 then adds w10 per robot wherever it is), the cost is about
  // a sum over places, so taking each place from the parent cheaper there gives a child
  // cheaper than both. Places: union-find over the differing vertices, joined when one is
  // near the other (c5's horizon) or one sees the other (coverage). Not every interaction
  // (two robots can share a nearest robot, or a vertex both see), so each place is applied
  // alone and kept only when the exact cost fell: the joins for every interaction
  // (for_each_affected) left 5 to 12 places of willow_garage's ~100 differences and a
  // child little better than its parents (mean of 4 seeds with 4 parents 1927, against
  // 1886 with these joins; 31 seeds: 1887, a single run 1965).
  const int n = m.size();
  const auto sn = static_cast<std::size_t>(n);
  std::vector<int> parent(sn, -1);
  std::vector<int> diff;
  for (int v = 0; v < n; ++v) {
    if (t.a.allocated(v) != (other[static_cast<std::size_t>(v)] != 0)) {
      parent[static_cast<std::size_t>(v)] = v;
      diff.push_back(v);
    }
  }
  const auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      const int up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      parent[static_cast<std::size_t>(x)] = up;
      x = up;
    }
    return x;
  };
  const auto join = [&](int x, int y) {
    if (parent[static_cast<std::size_t>(y)] < 0) return;  // not a difference
    const int a = find(x);
    const int b = find(y);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  };
  for (const int x : diff) {
    for (const int y : m.near_rev(x)) join(x, y);
    for (const int y : m.seen_from(x)) join(x, y);
    for (const int u : m.sees(x)) join(x, u);
  }
  // Each place (in the order of its smallest vertex) toggled to other's version, kept when
  // the cost fell.
  std::vector<std::vector<int>> groups(sn);
  for (const int v : diff) groups[static_cast<std::size_t>(find(v))].push_back(v);
  long moves = 0;
  for (const int root : diff) {
    const auto& g = groups[static_cast<std::size_t>(root)];
    if (g.empty()) continue;
    const double before = t.a.cost();
    for (const int v : g) t.toggle(v);
    moves += static_cast<long>(g.size());
    if (t.a.cost() > before - 1e-9) {
      for (const int v : g) t.toggle(v);
      moves += static_cast<long>(g.size());
    }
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

Expected<AnnealResult, SpareError> crossover(const CostModel& m, const std::vector<std::uint8_t>& a,
                                             const std::vector<std::uint8_t>& b) {
  const auto n = static_cast<std::size_t>(m.size());
  if (a.size() != n || b.size() != n) {
    return unexpected(SpareError{SpareError::Kind::kBadRequest, "crossover: allocations of " + std::to_string(a.size()) +
                                                                    " and " + std::to_string(b.size()) + " vertices for a TG of " +
                                                                    std::to_string(n)});
  }
  const bool a_first = m.total(a) <= m.total(b);
  detail::Tracked t(m, a_first ? a : b);
  const long moves = detail::partition_crossover(m, t, a_first ? b : a);
  return detail::finish(m, t.a.flags(), moves);
}

}  // namespace centibots::spare
