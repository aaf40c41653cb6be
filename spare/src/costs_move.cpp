// Allocation::delta_relocate: the local delta of a robot moving u -> v (the annealer's
// relocation move), evaluated without applying it. The same terms as toggle(u) followed by
// toggle(v) (costs.cpp), over near(u), near(v), sees(u) and sees(v) only.
#include <algorithm>
#include <limits>

#include "centibots/spare/costs.hpp"

namespace centibots::spare {

double Allocation::delta_relocate(int u, int v) const {
  const auto n = on_.size();
  if (mark_.size() != n) {
    mark_.assign(n, 0);
    seen_mark_.assign(n, 0);
    via_v_d_.assign(n, 0.0F);
    via_v_c5_.assign(n, 0.0F);
    seen_change_.assign(n, 0);
  }
  if (++stamp_ == 0) {  // wrapped: reset the marks once
    std::fill(mark_.begin(), mark_.end(), 0);
    std::fill(seen_mark_.begin(), seen_mark_.end(), 0);
    stamp_ = 1;
  }
  const auto su = static_cast<std::size_t>(u);
  const auto sv = static_cast<std::size_t>(v);
  const float far = m_->far_c5();
  double c5 = -nn_c5_[su];  // u's own term goes
  // v's own nearest robot (u excluded), and robots for which v becomes the nearest.
  bool own = false;
  for (const CostModel::Near& nb : m_->near(v)) {
    const auto sw = static_cast<std::size_t>(nb.v);
    if (on_[sw] == 0 || nb.v == u) continue;
    if (!own) {
      c5 += nb.c5;
      own = true;
    }
    mark_[sw] = stamp_;
    via_v_d_[sw] = nb.d;
    via_v_c5_[sw] = nb.c5;
    if (nn_[sw] != u && nb.d < nn_d_[sw]) c5 += nb.c5 - nn_c5_[sw];
  }
  if (!own) c5 += far;
  // Robots whose nearest was u: their next nearest, or v when that is nearer.
  for (const CostModel::Near& nb : m_->near(u)) {
    const auto sw = static_cast<std::size_t>(nb.v);
    if (on_[sw] == 0 || nn_[sw] != u) continue;
    float d2 = std::numeric_limits<float>::infinity();
    float c2 = far;
    for (const CostModel::Near& nb2 : m_->near(nb.v)) {
      if (nb2.v != u && on_[static_cast<std::size_t>(nb2.v)] != 0) {
        d2 = nb2.d;
        c2 = nb2.c5;
        break;
      }
    }
    if (mark_[sw] == stamp_ && via_v_d_[sw] < d2) c2 = via_v_c5_[sw];
    c5 += c2 - nn_c5_[sw];
  }
  // Coverage: a vertex is charged when unallocated and seen by no robot.
  const double unc = m_->uncovered_cost();
  if (unc != 0.0) {
    for (const int x : m_->sees(u)) {
      const auto sx = static_cast<std::size_t>(x);
      if (seen_mark_[sx] != stamp_) {
        seen_mark_[sx] = stamp_;
        seen_change_[sx] = 0;
      }
      --seen_change_[sx];
    }
    for (const int x : m_->sees(v)) {
      const auto sx = static_cast<std::size_t>(x);
      if (seen_mark_[sx] != stamp_) {
        seen_mark_[sx] = stamp_;
        seen_change_[sx] = 0;
      }
      ++seen_change_[sx];
    }
    const auto charged_change = [&](std::size_t x) {
      const int change = seen_mark_[x] == stamp_ ? seen_change_[x] : 0;
      const int seen_by = cover_[x] >> 1;
      const bool was = cover_[x] == 0;
      const bool on_after = x == sv ? true : (x == su ? false : on_[x] != 0);
      const bool now = seen_by + change == 0 && !on_after;
      return static_cast<double>(now) - static_cast<double>(was);
    };
    // Every vertex whose charge can change: u, v and what either sees (once each).
    double charged = charged_change(su) + charged_change(sv);
    for (const auto* list : {&m_->sees(u), &m_->sees(v)}) {
      for (const int x : *list) {
        const auto sx = static_cast<std::size_t>(x);
        if (sx == su || sx == sv || seen_change_[sx] == std::numeric_limits<std::int32_t>::min()) continue;
        charged += charged_change(sx);
        seen_change_[sx] = std::numeric_limits<std::int32_t>::min();  // counted
      }
    }
    c5 += unc * charged;
  }
  return m_->static_weighted(v) - m_->static_weighted(u) + m_->weights()[4] * c5;
}

}  // namespace centibots::spare
