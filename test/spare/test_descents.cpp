// The annealer's resumed descents (spare/src/descents.hpp): from an allocation that differs
// from where a descent last converged in a few places, the resumed single-move descent ends
// at a local minimum of toggles and relocations, as a full one does; neither descent raises
// the cost, and the tracked cost stays exact.
#include <gtest/gtest.h>

#include <utility>

#include "centibots/spare/planner.hpp"
#include "descents.hpp"
#include "office_planner_suite.hpp"
#include "test_helpers.hpp"

namespace centibots::spare {
namespace {

class Descents : public test::OfficePlannerSuite {};

// No toggle and no relocation to a vertex within c5's horizon lowers the full cost.
void expect_local_minimum(const CostModel& m, const std::vector<std::uint8_t>& alloc, const std::string& what) {
  const double base = m.total(alloc);
  std::vector<std::uint8_t> alt = alloc;
  for (int v = 0; v < m.size(); ++v) {
    alt[static_cast<std::size_t>(v)] ^= 1;
    EXPECT_GE(m.total(alt), base - 1e-6) << what << " toggle " << v;
    alt[static_cast<std::size_t>(v)] ^= 1;
  }
  for (int u = 0; u < m.size(); ++u) {
    if (alloc[static_cast<std::size_t>(u)] == 0) continue;
    alt[static_cast<std::size_t>(u)] = 0;
    for (const CostModel::Near& nb : m.near(u)) {
      if (alt[static_cast<std::size_t>(nb.v)] != 0) continue;
      alt[static_cast<std::size_t>(nb.v)] = 1;
      EXPECT_GE(m.total(alt), base - 1e-6) << what << " " << u << " -> " << nb.v;
      alt[static_cast<std::size_t>(nb.v)] = 0;
    }
    alt[static_cast<std::size_t>(u)] = 1;
  }
}

TEST_F(Descents, ResumedDescentsEndAtALocalMinimumAndNeverRaiseTheCost) {
  for (const char* mission : {"search", "protect"}) {
    for (const int robots : {10, 30, 80}) {
      const auto model = model_of(mission, robots);
      ASSERT_TRUE(model);
      const CostModel& m = *model;
      detail::Fast f{static_cast<std::uint64_t>(robots) * 7919U + 1U};
      detail::Tracked t(m, detail::random_allocation(m, f, true));
      detail::Descents d(m, 4, 3);
      d.polish(t);
      d.windows(t);
      d.polish(t);
      // Rounds of a few random toggles (sometimes across N_R*, which restarts the descents
      // from scratch), each followed by the resumed descents.
      for (int round = 0; round < 12; ++round) {
        const int changes = 1 + f.below(6);
        for (int k = 0; k < changes; ++k) t.toggle(f.below(m.size()));
        const std::string what = std::string(mission) + " robots " + std::to_string(robots) + " round " + std::to_string(round);
        double before = t.a.cost();
        d.polish(t);
        EXPECT_LE(t.a.cost(), before + 1e-9) << what;
        expect_local_minimum(m, t.a.flags(), what);
        before = t.a.cost();
        d.windows(t);
        EXPECT_LE(t.a.cost(), before + 1e-9) << what;
        before = t.a.cost();
        d.polish(t);
        EXPECT_LE(t.a.cost(), before + 1e-9) << what;
        EXPECT_NEAR(t.a.cost(), m.total(t.a.flags()), 1e-6) << what;
        // Nothing changed since: a resumed call makes no move.
        EXPECT_EQ(d.polish(t), 0) << what;
      }
    }
  }
}

// converged_at: the caller vouches for the allocation (the child's copies start where the
// child's descents ended); a resumed polish from there after more toggles still ends at a
// local minimum.
TEST_F(Descents, ConvergedAtResumesFromAVouchedAllocation) {
  const auto model = model_of("search", 30);
  ASSERT_TRUE(model);
  const CostModel& m = *model;
  detail::Fast f{99};
  detail::Tracked t(m, detail::random_allocation(m, f, true));
  detail::polish(m, t, 50);
  detail::Descents d(m, 4, 3);
  d.converged_at(t);
  for (int round = 0; round < 8; ++round) {
    t.toggle(f.below(m.size()));
    t.toggle(f.below(m.size()));
    const double before = t.a.cost();
    d.polish(t);
    EXPECT_LE(t.a.cost(), before + 1e-9);
    expect_local_minimum(m, t.a.flags(), "round " + std::to_string(round));
  }
}

}  // namespace
}  // namespace centibots::spare
