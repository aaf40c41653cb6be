// Skeleton invariants: connected wherever free space is connected; cells free with their
// clearance; unknown never free.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "centibots/spare/skeleton.hpp"
#include "test_helpers.hpp"

namespace centibots::spare {
namespace {

// 4-connected components of `inside` cells.
std::vector<int> components4(const OccupancyGrid& g, const std::vector<std::uint8_t>& inside) {
  std::vector<int> comp(g.cell_count(), -1);
  int next = 0;
  for (std::size_t s = 0; s < comp.size(); ++s) {
    if (inside[s] == 0 || comp[s] >= 0) continue;
    std::vector<std::size_t> st{s};
    comp[s] = next;
    while (!st.empty()) {
      const CellIndex c = g.cell_of_index(st.back());
      st.pop_back();
      for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                                CellIndex{c.x, c.y - 1}}) {
        if (g.in_bounds(n) && inside[g.index(n)] != 0 && comp[g.index(n)] < 0) {
          comp[g.index(n)] = next;
          st.push_back(g.index(n));
        }
      }
    }
    ++next;
  }
  return comp;
}

// Number of 8-connected components of the skeleton cells in each free component.
std::map<int, int> skeleton_pieces(const OccupancyGrid& g, const Skeleton& s, const std::vector<int>& free_comp) {
  std::map<int, int> pieces;
  std::vector<std::uint8_t> seen(s.on.size(), 0);
  for (const std::uint32_t c0 : s.cells) {
    if (seen[c0] != 0) continue;
    ++pieces[free_comp[c0]];
    std::vector<std::uint32_t> st{c0};
    seen[c0] = 1;
    while (!st.empty()) {
      const CellIndex c = g.cell_of_index(st.back());
      st.pop_back();
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const CellIndex n{c.x + dx, c.y + dy};
          if (s.is_on(n) && seen[g.index(n)] == 0) {
            seen[g.index(n)] = 1;
            st.push_back(static_cast<std::uint32_t>(g.index(n)));
          }
        }
      }
    }
  }
  return pieces;
}

void expect_connected_where_free_space_is(const OccupancyGrid& g, double radius_m) {
  SkeletonOptions o;
  o.min_clearance_m = radius_m;
  o.min_gap_m = 2 * radius_m;
  const Skeleton s = compute_skeleton(g, o);
  ASSERT_FALSE(s.cells.empty());
  // The free space the robot fits in: cells with clearance >= its radius.
  std::vector<std::uint8_t> cspace(g.cell_count(), 0);
  for (std::size_t i = 0; i < cspace.size(); ++i) cspace[i] = s.clearance_m[i] >= radius_m ? 1 : 0;
  const std::vector<int> comp = components4(g, cspace);
  for (const std::uint32_t c : s.cells) {
    ASSERT_TRUE(g.is_free(g.cell_of_index(c)));
    ASSERT_GE(s.clearance_m[c], radius_m);
  }
  for (const auto& [component, pieces] : skeleton_pieces(g, s, comp)) {
    EXPECT_EQ(pieces, 1) << "free component " << component << " holds " << pieces << " skeleton pieces";
  }
}

TEST(Skeleton, ConnectedInTwoRooms) { expect_connected_where_free_space_is(test::two_rooms(), 0.2); }

TEST(Skeleton, ConnectedOnGeneratedOffices) {
  for (std::uint64_t seed : {1U, 2U, 3U}) {
    SCOPED_TRACE(seed);
    expect_connected_where_free_space_is(test::office(seed), 0.2);
  }
}

TEST(Skeleton, ClearanceIsDistanceToObstacles) {
  const OccupancyGrid g = test::box(4.0, 2.0);
  const std::vector<float> c = wavefront_clearance(g);
  // The middle row of a 2 m wide corridor is about 1 m from both walls.
  const CellIndex mid{20, 10};
  EXPECT_NEAR(c[g.index(mid)], 0.95, 0.11);
  EXPECT_EQ(c[g.index({0, 0})], 0.0F);
}

TEST(Skeleton, UnknownIsNeverFree) {
  OccupancyGrid g = test::box(6.0, 6.0);
  test::fill(g, 0.0, 0.0, 3.0, 6.2, OccupancyGrid::kUnknown);
  const Skeleton s = compute_skeleton(g, {});
  for (const std::uint32_t c : s.cells) EXPECT_GT(g.cell_center(g.cell_of_index(c)).x(), 3.0);
}

TEST(Skeleton, EmptyMapGivesNothing) {
  const Skeleton s = compute_skeleton(OccupancyGrid(), {});
  EXPECT_TRUE(s.cells.empty());
}

}  // namespace
}  // namespace centibots::spare
