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

namespace detail {
struct AllocationOps;  // Allocation's inner loops, inline for the annealer (src/allocation_ops.hpp)
}

constexpr int kCostCount = 10;
/// c5 intervals an allocation can track (a bit each, see Allocation)
constexpr int kMaxC5Levels = 30;
/// Allocation's count stride (as a shift) whenever c5 has at most 4 intervals
constexpr int kFixedLevelShift = 2;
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
  /// c5's intervals as levels: 0 .. c5_levels() - 1 the intervals in order, c5_levels() the
  /// far cost (beyond the last bound); at most kMaxC5Levels intervals
  [[nodiscard]] int c5_levels() const { return levels_; }
  /// the level of a distance (what c5_of(d) picks)
  [[nodiscard]] int c5_level(double d) const;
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
  // Allocation's inner loops read these flat copies: per v, the u with v in near(u), as
  // (u << level_shift_ | the level of u's distance to v) where that level is not the far one,
  // which is also the index of u's count at that level; sees(v)
  friend class Allocation;
  friend struct detail::AllocationOps;
  int levels_ = 0;
  int level_shift_ = 0;  // bits for a level below the far one, at least kFixedLevelShift
  std::array<std::uint32_t, 32> level_bit_{};    // 1 << level
  std::array<std::uint32_t, 32> level_below_{};  // the bits of levels 0..level and bit 31 ("allocated")
  std::array<float, 32> level_c5_{};  // c5 per level, index levels_ = far
  std::vector<std::uint32_t> near_begin_;  // n + 1 offsets
  std::vector<std::uint32_t> near_packed_;
  // The toggle's walk (allocation_ops.hpp): per v, max(near, sees) slots, each one entry of
  // near_packed_ and one of sees(v), the shorter list padded with entries on the spare slot
  // n of Allocation's arrays (a count, a mask without the allocated bit and a cover that
  // never reaches 0, so a pad changes no delta)
  struct WalkSlot {
    std::uint32_t near;
    std::int32_t sees;
  };
  std::vector<std::uint32_t> walk_begin_;  // n + 1 offsets
  std::vector<WalkSlot> walk_;
};

/// An allocation with the bookkeeping for local deltas: toggling v touches only v and the
/// vertices within c5's horizon (never a full recomputation).
///
/// c5 of an allocated vertex depends only on the interval of its nearest robot, so instead
/// of each robot's nearest robot (which a removal must search for again, robot by robot) it
/// keeps, for every vertex u, how many robots of near(u) lie in each interval and a bit per
/// non-empty interval: c5(u) is the cost of the lowest set bit. A toggle of v then adds or
/// subtracts one in each neighbour's count at the level precomputed for the pair, with no
/// search and one branch, seldom taken (a robot whose c5 changes): more instructions than
/// the nearest-robot bookkeeping (+20 % over an annealing of willow_garage, callgrind) but a
/// fifth fewer mispredicted branches; the annealing took 5-20 % less thread CPU time
/// (interleaved runs on the shared 2-core machine, the spread is its load), with the same
/// placement for every seed, bit for bit. The deltas are those of a full recomputation,
/// exactly (allocation_ops.hpp).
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
  /// anything
  [[nodiscard]] double delta_relocate(int u, int v) const;

 private:
  friend struct detail::AllocationOps;
  [[nodiscard]] double c10_delta(int change) const {
    const int want = m_->desired_robots();
    return std::abs(want - (count_ + change)) - std::abs(want - count_);
  }

  const CostModel* m_;
  std::vector<std::uint8_t> on_;
  // per vertex u and c5 interval j (index u << CostModel::level_shift_ | j): allocated
  // vertices of near(u) whose distance to u falls in interval j
  std::vector<std::int32_t> level_count_;
  // per vertex, bit j set when level_count_ of interval j is not 0, and bit 31 when allocated
  std::vector<std::uint32_t> level_mask_;
  // per vertex, 2 x (how many allocated vertices see it) + (1 when allocated): 0 exactly when
  // the vertex is charged c5's deallocate value, so the coverage loops read one array
  std::vector<std::int32_t> cover_;
  int count_ = 0;
  double cost_ = 0.0;
};

}  // namespace centibots::spare
