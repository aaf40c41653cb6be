// A mapper process knows its teammates only from their scans heard over the radio
// (TeammatePoses): the disc it masks grows with how far each may have driven since, and a
// teammate not heard of for long is not masked at all.
#include <gtest/gtest.h>

#include <cmath>

#include "centibots/mapping/teammate_mask.hpp"

namespace centibots::mapping {
namespace {

TeammatePoseParams params() {
  TeammatePoseParams p;
  p.body_radius_m = 0.25;
  p.margin_m = 0.15;
  p.keyframe_travel_m = 0.3;
  p.max_speed_mps = 0.5;
  p.max_age_s = 6.0;
  return p;
}

TEST(TeammatePoses, TheDiscGrowsWithTheAgeOfTheNewestScanUpToTheKeyframeBound) {
  TeammatePoses poses(params());
  poses.heard(3, {2.0, 1.0}, 10.0, 10.4);  // heard 0.4 s after it was taken
  auto d = poses.discs(10.0);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].centre_m, Eigen::Vector2d(2.0, 1.0));
  EXPECT_NEAR(d[0].radius_m, 0.4, 1e-9);  // just taken: the body and the margin
  d = poses.discs(10.4);
  EXPECT_NEAR(d.at(0).radius_m, 0.4 + 0.5 * 0.4, 1e-9);  // it drove at most 0.2 m since
  // Later it moved less than a keyframe's travel, but for the scans still on the way (0.4 s).
  d = poses.discs(14.0);
  EXPECT_NEAR(d.at(0).radius_m, 0.4 + 0.3 + 0.5 * 0.4, 1e-9);
}

TEST(TeammatePoses, ANewerScanMovesTheDiscAnOlderOneDoesNot) {
  TeammatePoses poses(params());
  poses.heard(3, {2.0, 1.0}, 10.0, 10.1);
  poses.heard(3, {2.5, 1.0}, 11.0, 11.1);
  poses.heard(3, {0.0, 0.0}, 9.0, 11.2);  // handed on late by the digest exchange
  poses.heard(4, {7.0, 7.0}, 11.0, 11.1);
  const auto d = poses.discs(11.0);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].centre_m, Eigen::Vector2d(2.5, 1.0));
  EXPECT_EQ(d[1].centre_m, Eigen::Vector2d(7.0, 7.0));
}

TEST(TeammatePoses, ATeammateNotHeardOfForLongIsNotMasked) {
  TeammatePoses poses(params());
  poses.heard(3, {2.0, 1.0}, 10.0, 10.1);
  EXPECT_EQ(poses.discs(16.0).size(), 1u);
  EXPECT_TRUE(poses.discs(16.1).empty());
  EXPECT_EQ(poses.size(), 1u);
}

TEST(TeammatePoses, MasksTheBeamsEndingOnAHeardTeammate) {
  // 9 beams over 90 degrees from the origin, all 3 m long; a teammate was at 3.5 m along the
  // middle beam, 0.5 m beyond its end. 0.1 s after that scan it can be 0.45 m from there
  // at most (body, margin, 0.05 m of driving): the beam ends on a wall, and is kept. 0.4 s
  // after, it can be 0.6 m away: the beam may end on its body, and is masked.
  const double inc = M_PI / 16.0;
  TeammatePoses poses(params());
  poses.heard(3, {3.5, 0.0}, 10.0, 10.0);
  std::vector<float> ranges(9, 3.0f);
  EXPECT_EQ(mask_teammates(ranges, Eigen::Vector2d::Zero(), 0.0, -4 * inc, inc, poses.discs(10.1)), 0u);
  EXPECT_EQ(mask_teammates(ranges, Eigen::Vector2d::Zero(), 0.0, -4 * inc, inc, poses.discs(10.4)), 1u);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    EXPECT_EQ(ranges[i], i == 4 ? 0.0f : 3.0f) << "beam " << i;
  }
}

}  // namespace
}  // namespace centibots::mapping
