#include "centibots/spare/annealer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "centibots/common/rng.hpp"

namespace centibots::spare {

void read_config(ConfigReader& r, AnnealOptions& o) {
  r.get("cooling_steps", o.cooling_steps);
  r.get("initial_temperature", o.initial_temperature);
  r.get("initial_acceptance", o.initial_acceptance);
  r.get("relocate_probability", o.relocate_probability);
  r.get("polish", o.polish);
}

void validate(const AnnealOptions& o, const std::string& path, ConfigErrors& e) {
  const auto key = [&](const char* k) { return path.empty() ? std::string(k) : path + "." + k; };
  if (o.cooling_steps < 1) e.add(key("cooling_steps"), "must be >= 1, got " + std::to_string(o.cooling_steps));
  if (o.initial_temperature && !(*o.initial_temperature > 0)) e.add(key("initial_temperature"), "must be > 0");
  if (!(o.initial_acceptance > 0 && o.initial_acceptance < 1)) e.add(key("initial_acceptance"), "must be in (0, 1)");
  if (o.relocate_probability < 0 || o.relocate_probability > 1) e.add(key("relocate_probability"), "must be in [0, 1]");
}

namespace {

// A small fast generator for the inner loop, seeded from the component stream.
struct Fast {
  std::uint64_t s;
  std::uint64_t next() { return s = splitmix64(s); }
  // Lemire's multiply-shift: a uniform index without a division.
  int below(int n) { return static_cast<int>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32); }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// An Allocation plus the list of allocated vertices, for O(1) random picks.
class Tracked {
 public:
  Tracked(const CostModel& m, std::vector<std::uint8_t> alloc) : a(m, std::move(alloc)), pos_(a.flags().size(), -1) {
    for (int v = 0; v < m.size(); ++v) {
      if (a.allocated(v)) add(v);
    }
  }
  double toggle(int v) {
    const double d = a.toggle(v);
    if (a.allocated(v)) add(v);
    else remove(v);
    return d;
  }
  int random_allocated(Fast& f) const { return list_[static_cast<std::size_t>(f.below(static_cast<int>(list_.size())))]; }
  [[nodiscard]] bool any() const { return !list_.empty(); }
  Allocation a;

 private:
  void add(int v) {
    pos_[static_cast<std::size_t>(v)] = static_cast<int>(list_.size());
    list_.push_back(v);
  }
  void remove(int v) {
    const int p = pos_[static_cast<std::size_t>(v)];
    const int last = list_.back();
    list_[static_cast<std::size_t>(p)] = last;
    pos_[static_cast<std::size_t>(last)] = p;
    list_.pop_back();
    pos_[static_cast<std::size_t>(v)] = -1;
  }
  std::vector<int> pos_;
  std::vector<int> list_;
};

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

// Relocation u -> v: returns the delta and leaves it applied (caller reverts if rejected).
double relocate(Tracked& t, int u, int v) { return t.toggle(u) + t.a.delta_toggle(v); }

// Steepest-descent-like polish: improving toggles and improving relocations to nearby vertices.
long polish(const CostModel& m, Tracked& t) {
  long moves = 0;
  for (int pass = 0; pass < 50; ++pass) {
    bool improved = false;
    for (int v = 0; v < m.size(); ++v) {
      if (t.a.delta_toggle(v) < -1e-9) {
        t.toggle(v);
        improved = true;
      }
      ++moves;
    }
    for (int u = 0; u < m.size(); ++u) {
      if (!t.a.allocated(u)) continue;
      for (const CostModel::Near& nb : m.near(u)) {
        if (t.a.allocated(nb.v)) continue;
        ++moves;
        const double d = relocate(t, u, nb.v);
        if (d < -1e-9) {
          t.toggle(nb.v);
          improved = true;
          break;
        }
        t.toggle(u);
      }
    }
    if (!improved) break;
  }
  return moves;
}

}  // namespace

Expected<AnnealResult, SpareError> anneal(const CostModel& m, const AnnealOptions& o, std::uint64_t seed,
                                          const StopWhen& stop) {
  const int n = m.size();
  if (n == 0) return unexpected(SpareError{SpareError::Kind::kNoGraph, "the TG has no vertex"});
  Fast f{derive_seed(seed, "spare.anneal")};
  const bool count_matters = m.weights()[9] != 0.0;
  Tracked t(m, random_allocation(m, f, count_matters));
  // T0 from the mean uphill delta of random single toggles.
  double t0 = 0.0;
  if (o.initial_temperature) {
    t0 = *o.initial_temperature;
  } else {
    double sum = 0.0;
    int ups = 0;
    for (int i = 0; i < 200; ++i) {
      const double d = t.a.delta_toggle(f.below(n));
      if (d > 0) {
        sum += d;
        ++ups;
      }
    }
    t0 = ups > 0 ? (sum / ups) / -std::log(o.initial_acceptance) : 1.0;
  }
  const double dt = t0 / o.cooling_steps;
  std::vector<std::uint8_t> best = t.a.flags();
  double best_cost = t.a.cost();
  long moves = 0;
  bool deadline = false;
  const bool relocations = count_matters && o.relocate_probability > 0;
  for (int step = 0; step < o.cooling_steps; ++step) {
    const double temp = t0 - step * dt;
    const double inv_t = 1.0 / temp;
    for (int k = 0; k < n; ++k, ++moves) {
      if (relocations && t.any() && f.unit() < o.relocate_probability) {
        const int u = t.random_allocated(f);
        const auto& near = m.near(u);
        const int v = near.empty() ? f.below(n) : near[static_cast<std::size_t>(f.below(static_cast<int>(near.size())))].v;
        if (t.a.allocated(v)) continue;
        const double d = relocate(t, u, v);
        if (d < 0 || f.unit() < std::exp(-d * inv_t)) t.toggle(v);
        else t.toggle(u);
      } else {
        const int v = f.below(n);
        const double d = t.a.delta_toggle(v);
        if (d < 0 || f.unit() < std::exp(-d * inv_t)) t.toggle(v);
      }
    }
    if (t.a.cost() < best_cost - 1e-9) {
      best_cost = t.a.cost();
      best = t.a.flags();
    }
    if (stop.cancel && stop.cancel()) return unexpected(SpareError{SpareError::Kind::kCancelled, "annealing cancelled"});
    if (stop.deadline && std::chrono::steady_clock::now() >= *stop.deadline) {
      deadline = true;
      break;
    }
  }
  if (o.polish && !deadline) {
    if (t.a.cost() > best_cost) t = Tracked(m, best);
    moves += polish(m, t);
    if (t.a.cost() < best_cost) best = t.a.flags();
  }
  AnnealResult r = finish(m, std::move(best), moves);
  r.deadline_reached = deadline;
  return r;
}

AnnealResult random_baseline(const CostModel& m, std::uint64_t seed, int samples) {
  Fast f{derive_seed(seed, "spare.random_baseline")};
  double sum = 0.0;
  std::vector<std::uint8_t> first;
  for (int i = 0; i < std::max(1, samples); ++i) {
    auto alloc = random_allocation(m, f, true);
    sum += m.total(alloc);
    if (i == 0) first = std::move(alloc);
  }
  AnnealResult r = finish(m, std::move(first), 0);
  r.cost = sum / std::max(1, samples);
  return r;
}

AnnealResult greedy_baseline(const CostModel& m) {
  Tracked t(m, std::vector<std::uint8_t>(static_cast<std::size_t>(m.size()), 0));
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
  return finish(m, t.a.flags(), moves);
}

}  // namespace centibots::spare
