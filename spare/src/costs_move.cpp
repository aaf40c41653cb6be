// Allocation::delta_relocate: the local delta of a robot moving u -> v, evaluated without
// applying it: the same terms as toggle(u) followed by toggle(v) (costs.cpp), over the
// vertices whose c5 counts or coverage either toggle touches. The annealer and the descents
// toggle u out and evaluate v instead (cheaper there); this is the reference for tests and
// callers that must not change the allocation.
#include <algorithm>

#include "centibots/spare/costs.hpp"
#include "allocation_ops.hpp"

namespace centibots::spare {

double Allocation::delta_relocate(int u, int v) const {
  const CostModel& m = *m_;
  const auto su = static_cast<std::size_t>(u);
  const auto sv = static_cast<std::size_t>(v);
  const int shift = m.level_shift_;
  const std::uint32_t level_of = (1U << shift) - 1;
  const std::uint32_t far_bit = 1U << m.levels_;
  const auto c5_of_mask = [&](std::uint32_t mask) { return static_cast<double>(detail::c5_of_mask(m.level_c5_, mask, far_bit)); };
  const std::uint32_t* packed = m.near_packed_.data();
  const std::uint32_t* u_begin = packed + m.near_begin_[su];
  const std::uint32_t* u_end = packed + m.near_begin_[su + 1];
  const std::uint32_t* v_begin = packed + m.near_begin_[sv];
  const std::uint32_t* v_end = packed + m.near_begin_[sv + 1];
  // x's mask with u's robot gone and v's added.
  const auto mask_after = [&](std::size_t x) {
    std::uint32_t mask = level_mask_[x];
    for (const std::uint32_t* e = u_begin; e != u_end; ++e) {
      if ((*e >> shift) != x) continue;
      const std::uint32_t level = *e & level_of;
      if (level_count_[*e] == 1) mask &= ~(1U << level);
    }
    for (const std::uint32_t* e = v_begin; e != v_end; ++e) {
      if ((*e >> shift) == x) mask |= 1U << (*e & level_of);
    }
    return mask;
  };
  double c5 = -c5_of_mask(level_mask_[su]) + c5_of_mask(mask_after(sv));
  // Every other robot whose counts change (once each: one in both lists is skipped in v's).
  for (const std::uint32_t* e = u_begin; e != u_end; ++e) {
    const std::size_t x = *e >> shift;
    if (x == su || x == sv || on_[x] == 0) continue;
    c5 += c5_of_mask(mask_after(x)) - c5_of_mask(level_mask_[x]);
  }
  for (const std::uint32_t* e = v_begin; e != v_end; ++e) {
    const std::size_t x = *e >> shift;
    if (x == su || x == sv || on_[x] == 0) continue;
    if (std::any_of(u_begin, u_end, [&](std::uint32_t f) { return (f >> shift) == x; })) continue;
    c5 += c5_of_mask(mask_after(x)) - c5_of_mask(level_mask_[x]);
  }
  // Coverage: a vertex is charged when unallocated and seen by no robot; only u, v and what
  // either sees can change.
  const double unc = m.uncovered_cost();
  if (unc != 0.0) {
    const auto& su_sees = m.sees(u);
    const auto& sv_sees = m.sees(v);
    const auto in = [](const std::vector<int>& list, int x) { return std::find(list.begin(), list.end(), x) != list.end(); };
    const auto charged_change = [&](int x) {
      const auto sx = static_cast<std::size_t>(x);
      const int seen_by = (cover_[sx] >> 1) - static_cast<int>(in(su_sees, x)) + static_cast<int>(in(sv_sees, x));
      const bool on_after = x == v || (x != u && on_[sx] != 0);
      return static_cast<double>(seen_by == 0 && !on_after) - static_cast<double>(cover_[sx] == 0);
    };
    double charged = charged_change(u) + charged_change(v);
    for (const int x : su_sees) {
      if (x != u && x != v) charged += charged_change(x);
    }
    for (const int x : sv_sees) {
      if (x != u && x != v && !in(su_sees, x)) charged += charged_change(x);
    }
    c5 += unc * charged;
  }
  return m.static_weighted(v) - m.static_weighted(u) + m.weights()[4] * c5;
}

}  // namespace centibots::spare
