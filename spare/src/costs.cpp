#include "centibots/spare/costs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centibots::spare {

void read_config(ConfigReader& r, CostParams& p) {
  r.get("sensor_range_m", p.sensor_range_m);
  r.get("c5_far_cost", p.c5_far_cost);
  r.get("c5_uncovered_cost", p.c5_uncovered_cost);
  r.get("ooi_threshold_m", p.ooi_threshold_m);
  r.get("desired_robots", p.desired_robots);
  const YAML::Node list = r.raw("c5_intervals");
  if (!list) return;
  if (!list.IsSequence()) {
    r.require(false, "c5_intervals", "expected a list of {max_ratio, cost}");
    return;
  }
  p.c5_intervals.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    C5Interval iv;
    ConfigReader item(list[i], r.path_of("c5_intervals[" + std::to_string(i) + "]"), r.errors());
    item.get("max_ratio", iv.max_ratio);
    item.get("cost", iv.cost);
    p.c5_intervals.push_back(iv);
  }
}

void validate(const CostParams& p, const std::string& path, ConfigErrors& e) {
  const auto key = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  if (!(p.sensor_range_m > 0)) e.add(key("sensor_range_m"), "must be > 0, got " + std::to_string(p.sensor_range_m));
  if (p.ooi_threshold_m < 0) e.add(key("ooi_threshold_m"), "must be >= 0");
  if (p.desired_robots < 0) e.add(key("desired_robots"), "must be >= 0, got " + std::to_string(p.desired_robots));
  for (std::size_t i = 1; i < p.c5_intervals.size(); ++i) {
    if (p.c5_intervals[i].max_ratio <= p.c5_intervals[i - 1].max_ratio) {
      e.add(key("c5_intervals[" + std::to_string(i) + "].max_ratio"), "bounds must increase");
    }
  }
  // Finite costs: Allocation's inner loops multiply them by 0 or 1 (costs.cpp), and inf x 0 is NaN.
  for (std::size_t i = 0; i < p.c5_intervals.size(); ++i) {
    if (!std::isfinite(p.c5_intervals[i].cost)) e.add(key("c5_intervals[" + std::to_string(i) + "].cost"), "must be finite");
  }
  if (!std::isfinite(p.c5_far_cost)) e.add(key("c5_far_cost"), "must be finite");
  if (!std::isfinite(p.c5_uncovered_cost)) e.add(key("c5_uncovered_cost"), "must be finite");
  if (!p.c5_intervals.empty() && p.c5_intervals.front().max_ratio < -1.0) {
    e.add(key("c5_intervals[0].max_ratio"), "must be >= -1 (d >= 0)");
  }
}

CostModel::CostModel(const TopoGraph& g, const GraphFacts& facts, const CostWeights& weights,
                     const CostParams& params, const MissionFacts& mission)
    : n_(g.vertex_count()), w_(weights), params_(params) {
  const double R = params.sensor_range_m;
  // c5's horizon: past the last interval whose cost differs from the far cost, the nearest
  // robot's distance no longer matters, so only vertices within it need tracking.
  horizon_m_ = 0.0;
  far_c5_ = static_cast<float>(c5_of(std::numeric_limits<double>::infinity()));
  for (const C5Interval& iv : params.c5_intervals) {
    if (iv.cost != params.c5_far_cost) horizon_m_ = R * (1.0 + iv.max_ratio);
  }
  const auto n = static_cast<std::size_t>(n_);
  c_.assign(n, {});
  static_.assign(n, 0.0);
  near_.assign(n, {});
  sees_.assign(n, {});
  const int max_deg = facts.size() == n_ ? facts.max_degree() : g.max_degree();
  for (int v = 0; v < n_; ++v) {
    const TgVertex& tv = g.vertex(v);
    auto& c = c_[static_cast<std::size_t>(v)];
    const bool corridor = tv.type == AreaType::kCorridor;
    c[0] = corridor ? -1.0F : 1.0F;
    c[1] = corridor ? 1.0F : -1.0F;
    c[2] = c[0];
    c[3] = c[1];
    const bool bb = !mission.backbone.empty() && mission.backbone[static_cast<std::size_t>(v)] != 0;
    c[5] = bb ? -1.0F : 1.0F;
    if (mission.ooi_vertex) {
      c[6] = facts.distance_m(v, *mission.ooi_vertex) > params.ooi_threshold_m ? 1.0F : -1.0F;
    }
    c[7] = static_cast<float>(max_deg - g.degree(v));
    c[8] = facts.is_articulation(v) ? 0.0F : 1.0F;
    double s = 0.0;
    for (int i = 0; i < kCostCount; ++i) {
      if (i != 4 && i != 9) s += w_[static_cast<std::size_t>(i)] * c[static_cast<std::size_t>(i)];
    }
    static_[static_cast<std::size_t>(v)] = s;
    // c5's horizon: beyond it the cost is constant, so only nearer vertices matter.
    auto& nl = near_[static_cast<std::size_t>(v)];
    for (int u = 0; u < n_; ++u) {
      const double d = facts.distance_m(v, u);
      if (u != v && d <= horizon_m_) nl.push_back({static_cast<float>(d), u, static_cast<float>(c5_of(d))});
    }
    std::sort(nl.begin(), nl.end(), [](const Near& a, const Near& b) { return a.d != b.d ? a.d < b.d : a.v < b.v; });
    if (params.c5_uncovered_cost != 0.0) {
      if (mission.sees != nullptr && mission.sees->size() == n) {
        sees_[static_cast<std::size_t>(v)] = (*mission.sees)[static_cast<std::size_t>(v)];
      } else {
        for (int u = 0; u < n_; ++u) {
          if (u != v && (g.vertex(u).position_m - tv.position_m).norm() <= R) sees_[static_cast<std::size_t>(v)].push_back(u);
        }
      }
    }
  }
  // Who reaches whom: the vertices whose local delta a toggle can change (detail::for_each_affected).
  near_rev_.assign(n, {});
  seen_from_.assign(n, {});
  for (int v = 0; v < n_; ++v) {
    for (const Near& nb : near_[static_cast<std::size_t>(v)]) near_rev_[static_cast<std::size_t>(nb.v)].push_back(v);
    for (const int u : sees_[static_cast<std::size_t>(v)]) seen_from_[static_cast<std::size_t>(u)].push_back(v);
  }
}

double CostModel::static_cost(int i, int v) const {
  return c_[static_cast<std::size_t>(v)][static_cast<std::size_t>(i)];
}

double CostModel::c5_of(double d) const {
  if (!std::isfinite(d)) return params_.c5_far_cost;
  const double R = params_.sensor_range_m;
  const double x = (d - R) / R;
  for (const C5Interval& iv : params_.c5_intervals) {
    if (x <= iv.max_ratio) return iv.cost;
  }
  return params_.c5_far_cost;
}

std::array<double, kCostCount> CostModel::breakdown(const std::vector<std::uint8_t>& alloc) const {
  std::array<double, kCostCount> out{};
  int count = 0;
  std::vector<std::uint8_t> seen(alloc.begin(), alloc.end());
  for (int v = 0; v < n_; ++v) {
    if (alloc[static_cast<std::size_t>(v)] == 0) continue;
    for (const int u : sees(v)) seen[static_cast<std::size_t>(u)] = 1;
  }
  for (int v = 0; v < n_; ++v) {
    if (seen[static_cast<std::size_t>(v)] == 0) out[4] += params_.c5_uncovered_cost;
  }
  for (int v = 0; v < n_; ++v) {
    if (alloc[static_cast<std::size_t>(v)] == 0) continue;
    ++count;
    for (int i = 0; i < kCostCount; ++i) out[static_cast<std::size_t>(i)] += static_cost(i, v);
    double d = std::numeric_limits<double>::infinity();
    for (const Near& nb : near(v)) {
      if (alloc[static_cast<std::size_t>(nb.v)] != 0) {
        d = nb.d;
        break;
      }
    }
    out[4] += c5_of(d);
  }
  out[9] = std::abs(params_.desired_robots - count);
  return out;
}

double CostModel::total(const std::vector<std::uint8_t>& alloc) const {
  const auto b = breakdown(alloc);
  double t = 0.0;
  for (int i = 0; i < kCostCount; ++i) t += w_[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(i)];
  return t;
}

// Bookkeeping invariant (what makes the inner loops branch-light): an unallocated vertex has
// nn_ = -1, nn_d_ = -infinity and nn_c5_ = 0, so "v is nearer to u than u's nearest robot"
// (nb.d < nn_d_[u]) is false for it without looking at on_, and nn_[u] == v only for
// allocated u.
namespace {
constexpr float kNoRobot = -std::numeric_limits<float>::infinity();
}

Allocation::Allocation(const CostModel& model, std::vector<std::uint8_t> alloc)
    : m_(&model), on_(std::move(alloc)) {
  const auto n = static_cast<std::size_t>(model.size());
  on_.resize(n, 0);
  nn_.assign(n, -1);
  nn_d_.assign(n, kNoRobot);
  nn_c5_.assign(n, 0.0F);
  cover_.assign(n, 0);
  for (int v = 0; v < model.size(); ++v) {
    if (!allocated(v)) continue;
    ++count_;
    cover_[static_cast<std::size_t>(v)] += 1;
    for (const int u : model.sees(v)) cover_[static_cast<std::size_t>(u)] += 2;
    const auto sv = static_cast<std::size_t>(v);
    const CostModel::Near* nb = nearest(v);
    nn_[sv] = nb != nullptr ? nb->v : -1;
    nn_d_[sv] = nb != nullptr ? nb->d : std::numeric_limits<float>::infinity();
    nn_c5_[sv] = nb != nullptr ? nb->c5 : model.far_c5();
  }
  cost_ = model.total(on_);
}

double Allocation::delta_toggle(int v) const {
  const auto& w = m_->weights();
  const auto sv = static_cast<std::size_t>(v);
  const auto& near = m_->near(v);
  const auto& sees = m_->sees(v);
  const std::uint8_t* on = on_.data();
  const std::int32_t* cover = cover_.data();
  double c5 = 0.0;
  int charged = 0;  // vertices whose uncovered charge appears (+) or goes (-)
  double d = 0.0;
  if (on[sv] == 0) {
    // v's own nearest robot: the first allocated vertex of near(v) (sorted by distance).
    const CostModel::Near* own = nearest(v);
    c5 += own != nullptr ? own->c5 : m_->far_c5();
    // Robots for which v becomes the nearest (false for unallocated ones, see above).
    for (const CostModel::Near& nb : near) {
      const auto su = static_cast<std::size_t>(nb.v);
      if (nb.d < nn_d_[su]) c5 += nb.c5 - nn_c5_[su];  // seldom (see toggle)
    }
    // Coverage: v and the vertices only v will see stop being charged.
    charged -= static_cast<int>(cover[sv] == 0);
    for (const int u : sees) charged -= static_cast<int>(cover[static_cast<std::size_t>(u)] == 0);
    d = m_->static_weighted(v) + w[9] * c10_delta(+1);
  } else {
    c5 -= nn_c5_[sv];
    for (const CostModel::Near& nb : near) {
      if (nn_[static_cast<std::size_t>(nb.v)] != v) continue;
      const auto su = static_cast<std::size_t>(nb.v);
      const CostModel::Near* next = nearest(nb.v, v);
      c5 += (next != nullptr ? next->c5 : m_->far_c5()) - nn_c5_[su];
    }
    charged += static_cast<int>(cover[sv] == 1);  // allocated, seen by no other
    for (const int u : sees) charged += static_cast<int>(cover[static_cast<std::size_t>(u)] == 2);
    d = -m_->static_weighted(v) + w[9] * c10_delta(-1);
  }
  return d + w[4] * (c5 + charged * m_->uncovered_cost());
}

double Allocation::toggle(int v) {
  // One pass that applies the change and accumulates its delta (the same terms as
  // delta_toggle), so an accepted move costs a single walk over v's neighbourhood.
  const auto& w = m_->weights();
  const auto sv = static_cast<std::size_t>(v);
  const auto& near = m_->near(v);
  const auto& sees = m_->sees(v);
  double c5 = 0.0;
  int charged = 0;
  double d = 0.0;
  if (on_[sv] == 0) {
    const CostModel::Near* own = nearest(v);
    on_[sv] = 1;
    nn_[sv] = own != nullptr ? own->v : -1;
    nn_d_[sv] = own != nullptr ? own->d : std::numeric_limits<float>::infinity();
    nn_c5_[sv] = own != nullptr ? own->c5 : m_->far_c5();
    c5 += nn_c5_[sv];
    for (const CostModel::Near& nb : near) {
      const auto su = static_cast<std::size_t>(nb.v);
      // An allocated vertex that v is now nearest to. A branch: the compiler made the
      // selects this was written with one anyway (conditional stores), and it is seldom
      // taken (never for the unallocated majority), so the float product that added 0 for
      // every other vertex is gone (the same sum: adding 0 changes nothing).
      if (nb.d < nn_d_[su]) {
        c5 += nb.c5 - nn_c5_[su];
        nn_[su] = v;
        nn_d_[su] = nb.d;
        nn_c5_[su] = nb.c5;
      }
    }
    charged -= static_cast<int>(cover_[sv] == 0);
    cover_[sv] += 1;
    for (const int u : sees) {
      auto& c = cover_[static_cast<std::size_t>(u)];
      charged -= static_cast<int>(c == 0);
      c += 2;
    }
    d = m_->static_weighted(v) + w[9] * c10_delta(+1);
    ++count_;
  } else {
    on_[sv] = 0;
    c5 -= nn_c5_[sv];
    nn_[sv] = -1;
    nn_d_[sv] = kNoRobot;
    nn_c5_[sv] = 0.0F;
    for (const CostModel::Near& nb : near) {
      const auto su = static_cast<std::size_t>(nb.v);
      if (nn_[su] != v) continue;
      const CostModel::Near* best = nearest(nb.v);  // v is off already
      const float nc5 = best != nullptr ? best->c5 : m_->far_c5();
      c5 += nc5 - nn_c5_[su];
      nn_[su] = best != nullptr ? best->v : -1;
      nn_d_[su] = best != nullptr ? best->d : std::numeric_limits<float>::infinity();
      nn_c5_[su] = nc5;
    }
    cover_[sv] -= 1;
    charged += static_cast<int>(cover_[sv] == 0);
    for (const int u : sees) {
      auto& c = cover_[static_cast<std::size_t>(u)];
      c -= 2;
      charged += static_cast<int>(c == 0);
    }
    d = -m_->static_weighted(v) + w[9] * c10_delta(-1);
    --count_;
  }
  const double delta = d + w[4] * (c5 + charged * m_->uncovered_cost());
  cost_ += delta;
  return delta;
}

}  // namespace centibots::spare
