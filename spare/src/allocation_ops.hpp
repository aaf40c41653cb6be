#pragma once
// Allocation's toggle and toggle delta, inline: the annealer's picks and the descents' Gray
// walks (tracked.hpp) call them millions of times per second, and each is a short walk over
// one vertex's c5 neighbours and what it sees (costs.hpp explains the bookkeeping).
// Allocation::toggle and delta_toggle are these, out of line, for everyone else.
//
// Much of what the walk costs is mispredicted branches (callgrind's branch simulation of
// anneal() on willow_garage, shipped config, seeds 1-7, one thread: 1.96 M for 164 M
// instructions), so it has few: the c5 change of a neighbour is added masked (masked,
// below), and the neighbours and what v sees are one loop over CostModel::walk_ (one loop end
// to mispredict, not two). With the bitset seeds and the greedy fill's heap (baselines.cpp):
// 0.92 M mispredictions for 200 M instructions, and anneal() takes 23 % less CPU time on
// willow_garage, 18 % less on ipa_lab_a and 36 % less on the shipped office (interleaved
// runs, the fastest of each), with every placement of scripts/bench/spare bit for bit the
// same (the same floats are added, or +0).
#include <array>
#include <bit>
#include <cstdint>
#include <type_traits>

#include "centibots/spare/costs.hpp"

namespace centibots::spare::detail {

// In Allocation::level_mask_, above every level bit and the far bit: the vertex is allocated
// (so "a robot whose c5 changes" is one compare on one word).
constexpr std::uint32_t kOnBit = 1U << 31;
static_assert(kMaxC5Levels < 31, "the far bit must stay below kOnBit");

// c5 of a vertex whose non-empty levels are `mask`: the lowest one, or the far level.
inline float c5_of_mask(const std::array<float, 32>& level_c5, std::uint32_t mask, std::uint32_t far_bit) {
  return level_c5[static_cast<std::size_t>(std::countr_zero(mask | far_bit))];
}

// x when keep, else +0: the bits masked, not a branch. Whether a neighbour's c5 changes
// (v nearer than its nearest robot) follows no pattern the branch predictor learns: as a
// branch it was a third of the walk's mispredictions. The difference is computed every time
// (one more table read); alone, this took 9 % off willow_garage's annealing time.
inline float masked(float x, bool keep) {
  return std::bit_cast<float>(std::bit_cast<std::uint32_t>(x) & (0U - static_cast<std::uint32_t>(keep)));
}

// With a fixed level shift (c5 with up to 4 intervals, the shipped ones have 3), the entry
// decoding is constant shifts and masks (a shift by a variable count is 2 or 3 uops on x86).
struct AllocationOps {
  static double delta_toggle(const Allocation& a, int v) {
    return a.m_->level_shift_ == kFixedLevelShift ? walk<true, false>(a, v) : walk<false, false>(a, v);
  }
  static double toggle(Allocation& a, int v) {
    return a.m_->level_shift_ == kFixedLevelShift ? walk<true, true>(a, v) : walk<false, true>(a, v);
  }
  /// One walk over v's neighbourhood that accumulates the toggle's delta and, with kApply,
  /// applies the change on the way (so an accepted move costs a single walk, and the delta
  /// and the toggle cannot drift apart).
  template <bool kFixed, bool kApply>
  static double walk(std::conditional_t<kApply, Allocation, const Allocation>& a, int v);
};

// The deltas below add the same terms as a full recomputation (costs.cpp, breakdown); with
// the costs we ship (small integers and halves) they are exact in any order, so the
// decisions are those a full recomputation would take.
template <bool kFixed, bool kApply>
inline double AllocationOps::walk(std::conditional_t<kApply, Allocation, const Allocation>& a, int v) {
  const CostModel& m = *a.m_;
  const auto& w = m.weights();
  const auto sv = static_cast<std::size_t>(v);
  auto* cover = a.cover_.data();
  auto* mask = a.level_mask_.data();
  auto* count = a.level_count_.data();
  const int shift = kFixed ? kFixedLevelShift : m.level_shift_;
  const auto& level_bit = m.level_bit_;
  const auto& level_below = m.level_below_;
  const std::uint32_t level_of = (1U << shift) - 1;
  const std::uint32_t far_bit = 1U << m.levels_;
  const auto& table = m.level_c5_;
  const CostModel::WalkSlot* e = m.walk_.data() + m.walk_begin_[sv];
  const CostModel::WalkSlot* e_end = m.walk_.data() + m.walk_begin_[sv + 1];
  double c5 = c5_of_mask(table, mask[sv], far_bit);  // v's own term, + when added, - when removed
  int charged = 0;  // vertices whose uncovered charge appears (+) or goes (-)
  double d = 0.0;
  if (a.on_[sv] == 0) {
    // Coverage: v stops being charged.
    charged -= static_cast<int>(cover[sv] == 0);
    if constexpr (kApply) cover[sv] += 1;
    for (; e != e_end; ++e) {
      // Each robot u near v: its c5 with v's level set.
      const std::uint32_t entry = e->near;
      const std::size_t u = entry >> shift;
      const std::uint32_t level = entry & level_of;
      const std::uint32_t before = mask[u];
      if constexpr (kApply) {
        mask[u] = before | level_bit[level];
        ++count[entry];
      }
      // A robot's c5 changes only when v is nearer than its nearest (no level at or below
      // v's set). Added without a branch (masked, above).
      c5 += masked(table[level] - c5_of_mask(table, before, far_bit), (before & level_below[level]) == kOnBit);
      // Coverage: the vertices only v will see stop being charged.
      const auto x = static_cast<std::size_t>(e->sees);
      charged -= static_cast<int>(cover[x] == 0);
      if constexpr (kApply) cover[x] += 2;
    }
    d = m.static_weighted(v) + w[9] * a.c10_delta(+1);
    if constexpr (kApply) {
      a.on_[sv] = 1;
      mask[sv] |= kOnBit;
      ++a.count_;
    }
  } else {
    c5 = -c5;
    // Coverage: v (allocated, seen by no other) starts being charged.
    const std::int32_t left_v = cover[sv] - 1;
    if constexpr (kApply) cover[sv] = left_v;
    charged += static_cast<int>(left_v == 0);
    for (; e != e_end; ++e) {
      // Each robot u near v: its c5 with v's level cleared when v was its only robot there.
      const std::uint32_t entry = e->near;
      const std::size_t u = entry >> shift;
      const std::uint32_t level = entry & level_of;
      const std::uint32_t before = mask[u];
      const std::int32_t left = count[entry] - 1;
      const std::uint32_t cleared = (0U - static_cast<std::uint32_t>(left == 0)) & level_bit[level];  // bit or 0
      const std::uint32_t after = before & ~cleared;
      if constexpr (kApply) {
        count[entry] = left;
        mask[u] = after;
      }
      // Changes only when v was alone at the robot's lowest level (bit set, as v is counted:
      // equality needs cleared == bit).
      c5 += masked(c5_of_mask(table, after, far_bit) - table[level], (before & level_below[level]) == (kOnBit | cleared));
      // Coverage: the vertices only v saw start being charged.
      const auto x = static_cast<std::size_t>(e->sees);
      const std::int32_t c = cover[x] - 2;
      if constexpr (kApply) cover[x] = c;
      charged += static_cast<int>(c == 0);
    }
    d = -m.static_weighted(v) + w[9] * a.c10_delta(-1);
    if constexpr (kApply) {
      a.on_[sv] = 0;
      mask[sv] &= ~kOnBit;
      --a.count_;
    }
  }
  const double delta = d + w[4] * (c5 + charged * m.uncovered_cost());
  if constexpr (kApply) a.cost_ += delta;
  return delta;
}

}  // namespace centibots::spare::detail
