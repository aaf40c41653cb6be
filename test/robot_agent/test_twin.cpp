// The in-process twin on the shipped office: search finds the OOI and completes every
// job; the same seed gives the same record; killed robots lose no job; protect occupies
// every post.
#include <gtest/gtest.h>

#include "centibots/twin/twin.hpp"

namespace centibots::twin {
namespace {

TwinConfig office(int robots) {
  TwinConfig c;
  c.map_yaml = std::string(CENTIBOTS_SOURCE_DIR) + "/config/buildings/office.yaml";
  c.robots = robots;
  c.max_sim_s = 2400.0;
  return c;
}

TEST(Twin, TwentyRobotsSearchFindsOoiAndCompletesEveryJob) {
  auto c = office(20);
  c.protect = false;
  const auto r = run_twin(c);
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_GT(r->search_jobs, 0U);
  EXPECT_EQ(r->search_jobs_done, r->search_jobs) << r->final_modes;
  EXPECT_TRUE(r->ooi_found_s.has_value());
  ASSERT_TRUE(r->search_completion_s.has_value());
  EXPECT_GE(*r->search_completion_s, r->lower_bound_s);
}

// Transparent robots, as in the paper's simulator (section 4.1): with congestion, guards
// parked in corridors can block the last posts (see the report's open issues).
TEST(Twin, ProtectStageOccupiesEveryGuardPost) {
  auto c = office(20);
  c.congestion = false;
  const auto r = run_twin(c);
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_EQ(r->search_jobs_done, r->search_jobs);
  ASSERT_GT(r->guard_posts, 0U);
  EXPECT_EQ(r->guard_posts_occupied, r->guard_posts) << r->final_modes;
  EXPECT_TRUE(r->protect_complete_s.has_value());
  EXPECT_EQ(r->record.count(EventKind::kOoiFound), 1U);
}

TEST(Twin, SameSeedSameRecord) {
  auto c = office(8);
  c.protect = false;
  c.max_sim_s = 300.0;
  const auto a = run_twin(c);
  const auto b = run_twin(c);
  ASSERT_TRUE(a.has_value() && b.has_value());
  EXPECT_EQ(a->record.events(), b->record.events());
}

TEST(Twin, KilledRobotsLoseNoSearchJob) {
  auto c = office(12);
  c.protect = false;
  c.kill_fraction = 3.0 / 12.0;
  c.kill_at_s = 60.0;
  const auto r = run_twin(c);
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_EQ(r->robots_killed, 3U);
  EXPECT_EQ(r->record.count(EventKind::kRobotDeath), 3U);
  EXPECT_EQ(r->search_jobs_done, r->search_jobs) << r->final_modes;
}

}  // namespace
}  // namespace centibots::twin
