#pragma once
// The cost C(alpha) = sum_i w_i sum_j c_i(v_j, alpha) of an allocation alpha (a robot or not
// on each TG vertex) with the ten local costs of the paper (section 3.1). Every c_i has an
// allocate value (the local cost of an allocated vertex, as the paper's rules state) and a
// deallocate value (the local cost of a vertex without a robot: 0 for c1..c9). c10 is the
// one global term: |N_R* - N_R|, so allocating returns -1 while N_R < N_R* and +1 beyond,
// and deallocating the opposite (the paper's "N_R* - N_R" as a penalty on the robot count).
//   c1  corridor occupancy      -1 on a corridor vertex, 1 otherwise
//   c2  office occupancy        -1 on a room vertex, 1 otherwise
//   c3  corridor only           as printed in the paper, the same rule as c1 (its weight
//                               makes it "more exclusive")
//   c4  offices only            likewise the same rule as c2
//   c5  sensor coverage         a cost per interval of (d - R) / R, d = shortest-path
//                               distance to the closest other allocated vertex; its
//                               deallocate value (ours, c5_uncovered_cost; 0 gives the paper's
//                               c5) charges a vertex no robot sees: none within R in line of
//                               sight. This is what makes the search cover every room.
//   c6  communication coverage  -1 on a backbone ("BB") vertex, 1 otherwise
//   c7  protection of the OOI   1 when the path distance to the OOI exceeds a threshold, -1 else
//   c8  visibility              N_Emax - N_E
//   c9  unique path             0 on an articulation point ("AP"), 1 otherwise
//   c10 number of robots        see above
#include <array>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/config.hpp"
#include "centibots/spare/topo_graph.hpp"

namespace centibots::spare {

constexpr int kCostCount = 10;
/// w[0] is w1 ... w[9] is w10.
using CostWeights = std::array<double, kCostCount>;

struct C5Interval {
  /// applies when (d - R) / R <= max_ratio (the first matching interval wins)
  double max_ratio = 0.0;
  double cost = 0.0;
};

struct CostParams {
  double sensor_range_m = 5.0;  ///< R
  /// (d - R) / R intervals; d beyond the last bound (or no other robot) costs c5_far_cost
  std::vector<C5Interval> c5_intervals = {{-0.6, 4.0}, {-0.3, 1.0}, {0.0, -2.0}, {0.5, 0.0}};
  double c5_far_cost = 0.0;
  /// deallocate value of c5: an unallocated vertex that no allocated vertex sees
  /// (more than one robot beyond N_R* costs: w10 + w8 (N_Emax - 1) with the search weights,
  /// else a dead-end room that only its own vertex sees is left unsearched)
  double c5_uncovered_cost = 4.5;
  double ooi_threshold_m = 6.0;  ///< c7, path distance
  int desired_robots = 10;       ///< N_R*
};

void read_config(ConfigReader& reader, CostParams& params);
void validate(const CostParams& params, const std::string& path, ConfigErrors& errors);

/// Per-vertex facts the costs need beyond the graph: backbone and the OOI.
struct MissionFacts {
  std::vector<std::uint8_t> backbone;  ///< 1 on BB vertices (empty: none)
  std::optional<int> ooi_vertex;
  /// sees[v] for c5's coverage (see visibility.hpp); null: every vertex within R is seen
  const std::vector<std::vector<int>>* sees = nullptr;
};

/// Everything precomputed once per (TG, mission): static local costs, c5's neighbour lists.
class CostModel {
 public:
  CostModel(const TopoGraph& g, const GraphFacts& facts, const CostWeights& weights,
            const CostParams& params, const MissionFacts& mission);

  [[nodiscard]] int size() const { return n_; }
  /// c_i(v) for the static costs (index 0..9; c5 and c10 give 0 here)
  [[nodiscard]] double static_cost(int i, int v) const;
  /// sum of w_i c_i(v) over the static costs
  [[nodiscard]] double static_weighted(int v) const { return static_[static_cast<std::size_t>(v)]; }
  /// c5 for a nearest-robot distance d (metres; infinity when none)
  [[nodiscard]] double c5_of(double d) const;
  /// c5 of a robot with no other within c5's horizon: c5_of(infinity), cached
  [[nodiscard]] float far_c5() const { return far_c5_; }
  /// neighbours within c5's horizon, nearest first
  struct Near {
    float d;
    int v;
    float c5;  ///< c5_of(d), cached
  };
  [[nodiscard]] const std::vector<Near>& near(int v) const { return near_[static_cast<std::size_t>(v)]; }
  /// vertices an allocated v sees, v excluded
  [[nodiscard]] const std::vector<int>& sees(int v) const { return sees_[static_cast<std::size_t>(v)]; }
  /// the reverse lists: vertices u with v in near(u), and vertices u with v in sees(u)
  [[nodiscard]] const std::vector<int>& near_rev(int v) const { return near_rev_[static_cast<std::size_t>(v)]; }
  [[nodiscard]] const std::vector<int>& seen_from(int v) const { return seen_from_[static_cast<std::size_t>(v)]; }
  [[nodiscard]] double uncovered_cost() const { return params_.c5_uncovered_cost; }
  [[nodiscard]] const CostWeights& weights() const { return w_; }
  [[nodiscard]] int desired_robots() const { return params_.desired_robots; }

  /// Full evaluation (for reports and tests): unweighted sum of each c_i over the vertices.
  [[nodiscard]] std::array<double, kCostCount> breakdown(const std::vector<std::uint8_t>& alloc) const;
  /// Full evaluation: C(alpha).
  [[nodiscard]] double total(const std::vector<std::uint8_t>& alloc) const;

 private:
  int n_;
  CostWeights w_;
  CostParams params_;
  double horizon_m_;
  float far_c5_ = 0.0F;
  std::vector<std::array<float, kCostCount>> c_;  // static c_i per vertex
  std::vector<double> static_;
  std::vector<std::vector<Near>> near_;
  std::vector<std::vector<int>> sees_;
  std::vector<std::vector<int>> near_rev_;
  std::vector<std::vector<int>> seen_from_;
};

/// An allocation with the bookkeeping for local deltas: toggling v touches only v and the
/// vertices within c5's horizon (never a full recomputation).
class Allocation {
 public:
  Allocation(const CostModel& model, std::vector<std::uint8_t> alloc);
  [[nodiscard]] double cost() const { return cost_; }
  [[nodiscard]] int count() const { return count_; }
  [[nodiscard]] bool allocated(int v) const { return on_[static_cast<std::size_t>(v)] != 0; }
  [[nodiscard]] const std::vector<std::uint8_t>& flags() const { return on_; }
  /// C' - C for toggling v, without changing anything
  [[nodiscard]] double delta_toggle(int v) const;
  /// toggles v; returns the delta
  double toggle(int v);
  /// C' - C for moving the robot on u (allocated) to v (not allocated), without changing
  /// anything: one walk over both neighbourhoods instead of toggling u out and back
  [[nodiscard]] double delta_relocate(int u, int v) const;

 private:
  // Inline: the annealer's inner loop calls it on every pick.
  [[nodiscard]] double c10_delta(int change) const {
    const int want = m_->desired_robots();
    return std::abs(want - (count_ + change)) - std::abs(want - count_);
  }
  // nearest allocated vertex other than v and `except` (null: none), from near(v). Inline:
  // every toggle of a robot calls it for each robot whose nearest that was.
  [[nodiscard]] const CostModel::Near* nearest(int v, int except) const {
    for (const CostModel::Near& nb : m_->near(v)) {
      if (nb.v != except && on_[static_cast<std::size_t>(nb.v)] != 0) return &nb;
    }
    return nullptr;
  }
  // nearest(v, -1) without the compare per vertex (most callers have no exception)
  [[nodiscard]] const CostModel::Near* nearest(int v) const {
    const std::uint8_t* on = on_.data();
    for (const CostModel::Near& nb : m_->near(v)) {
      if (on[static_cast<std::size_t>(nb.v)] != 0) return &nb;
    }
    return nullptr;
  }

  const CostModel* m_;
  std::vector<std::uint8_t> on_;
  std::vector<std::int32_t> nn_;  // nearest allocated neighbour of allocated vertices
  std::vector<float> nn_d_;
  std::vector<float> nn_c5_;  // c5 of allocated vertices (cached)
  // per vertex, 2 x (how many allocated vertices see it) + (1 when allocated): 0 exactly when
  // the vertex is charged c5's deallocate value, so the coverage loops read one array
  std::vector<std::int32_t> cover_;
  int count_ = 0;
  double cost_ = 0.0;
  // delta_relocate's scratch, stamped per call (no clearing)
  mutable std::vector<std::uint32_t> mark_;
  mutable std::vector<std::uint32_t> seen_mark_;
  mutable std::vector<float> via_v_d_;
  mutable std::vector<float> via_v_c5_;
  mutable std::vector<std::int32_t> seen_change_;
  mutable std::uint32_t stamp_ = 0;
};

}  // namespace centibots::spare
