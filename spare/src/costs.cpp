#include "centibots/spare/costs.hpp"

#include "allocation_ops.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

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
  // Finite costs: Allocation's inner loops subtract them from each other, and inf - inf is NaN.
  for (std::size_t i = 0; i < p.c5_intervals.size(); ++i) {
    if (!std::isfinite(p.c5_intervals[i].cost)) e.add(key("c5_intervals[" + std::to_string(i) + "].cost"), "must be finite");
  }
  if (!std::isfinite(p.c5_far_cost)) e.add(key("c5_far_cost"), "must be finite");
  if (!std::isfinite(p.c5_uncovered_cost)) e.add(key("c5_uncovered_cost"), "must be finite");
  if (p.c5_intervals.size() > static_cast<std::size_t>(kMaxC5Levels)) {
    e.add(key("c5_intervals"), "at most " + std::to_string(kMaxC5Levels) + " intervals, got " + std::to_string(p.c5_intervals.size()));
  }
  if (!p.c5_intervals.empty() && p.c5_intervals.front().max_ratio < -1.0) {
    e.add(key("c5_intervals[0].max_ratio"), "must be >= -1 (d >= 0)");
  }
}

CostModel::CostModel(const TopoGraph& g, const GraphFacts& facts, const CostWeights& weights,
                     const CostParams& params, const MissionFacts& mission)
    : n_(g.vertex_count()), w_(weights), params_(params) {
  const double R = params.sensor_range_m;
  if (params.c5_intervals.size() > static_cast<std::size_t>(kMaxC5Levels)) {
    throw std::invalid_argument("CostModel: more than " + std::to_string(kMaxC5Levels) + " c5 intervals (see validate)");
  }
  levels_ = static_cast<int>(params.c5_intervals.size());
  for (int j = 0; j < levels_; ++j) level_c5_[static_cast<std::size_t>(j)] = static_cast<float>(params.c5_intervals[static_cast<std::size_t>(j)].cost);
  level_c5_[static_cast<std::size_t>(levels_)] = static_cast<float>(params.c5_far_cost);
  level_shift_ = std::max(kFixedLevelShift, static_cast<int>(std::bit_width(static_cast<unsigned>(std::max(levels_, 1) - 1))));
  for (int j = 0; j < 31; ++j) {
    level_bit_[static_cast<std::size_t>(j)] = 1U << j;
    level_below_[static_cast<std::size_t>(j)] = detail::kOnBit | ((2U << j) - 1);
  }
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
  // Allocation's flat lists. A toggle of v updates the counts of each u with v in near(u), at
  // the level of u's own entry for v (so the counts are those total() reads, even where the
  // two directions of a path distance differ in their last bit). An entry at the far level
  // would add nothing.
  std::vector<std::vector<std::uint32_t>> rev(n);
  for (int u = 0; u < n_; ++u) {
    for (const Near& nb : near_[static_cast<std::size_t>(u)]) {
      const int level = c5_level(nb.d);
      if (level < levels_) rev[static_cast<std::size_t>(nb.v)].push_back(static_cast<std::uint32_t>(u) << level_shift_ | static_cast<std::uint32_t>(level));
    }
  }
  near_begin_.assign(n + 1, 0);
  walk_begin_.assign(n + 1, 0);
  const auto spare = static_cast<std::uint32_t>(n);
  for (std::size_t v = 0; v < n; ++v) {
    near_packed_.insert(near_packed_.end(), rev[v].begin(), rev[v].end());
    near_begin_[v + 1] = static_cast<std::uint32_t>(near_packed_.size());
    const std::size_t slots = std::max(rev[v].size(), sees_[v].size());
    for (std::size_t i = 0; i < slots; ++i) {
      walk_.push_back({i < rev[v].size() ? rev[v][i] : spare << level_shift_, i < sees_[v].size() ? sees_[v][i] : static_cast<std::int32_t>(spare)});
    }
    walk_begin_[v + 1] = static_cast<std::uint32_t>(walk_.size());
  }
}

int CostModel::c5_level(double d) const {
  if (!std::isfinite(d)) return levels_;
  const double R = params_.sensor_range_m;
  const double x = (d - R) / R;
  for (int j = 0; j < levels_; ++j) {
    if (x <= params_.c5_intervals[static_cast<std::size_t>(j)].max_ratio) return j;
  }
  return levels_;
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


Allocation::Allocation(const CostModel& model, std::vector<std::uint8_t> alloc) : m_(&model), on_(std::move(alloc)) {
  const auto n = static_cast<std::size_t>(model.size());
  const int shift = model.level_shift_;
  on_.resize(n, 0);
  // the spare slot n for the walk's pads (CostModel::walk_): its cover never reaches 0
  level_count_.assign((n + 1) << shift, 0);
  level_mask_.assign(n + 1, 0);
  cover_.assign(n + 1, 0);
  cover_[n] = 1 << 29;
  for (int v = 0; v < model.size(); ++v) {
    if (!allocated(v)) continue;
    const auto sv = static_cast<std::size_t>(v);
    ++count_;
    level_mask_[sv] |= detail::kOnBit;
    cover_[sv] += 1;
    for (const int u : model.sees(v)) cover_[static_cast<std::size_t>(u)] += 2;
    // v is within the horizon of u exactly when u is within v's (path distances are symmetric).
    for (std::uint32_t i = model.near_begin_[sv]; i < model.near_begin_[sv + 1]; ++i) {
      const std::uint32_t e = model.near_packed_[i];
      const std::size_t u = e >> shift;
      const std::uint32_t level = e & ((1U << shift) - 1);
      ++level_count_[e];
      level_mask_[u] |= 1U << level;
    }
  }
  cost_ = model.total(on_);
}

double Allocation::delta_toggle(int v) const { return detail::AllocationOps::delta_toggle(*this, v); }

double Allocation::toggle(int v) { return detail::AllocationOps::toggle(*this, v); }

}  // namespace centibots::spare
