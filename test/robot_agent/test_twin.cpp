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
  // Ground truth, not the rosters: a robot at every post, no post with two.
  EXPECT_EQ(r->guard_posts_held_truth, r->guard_posts) << r->final_modes;
  EXPECT_EQ(r->guard_posts_doubled_truth, 0U) << r->final_modes;
}

// A short radio (12 m) puts guard posts beyond the base station's reach: their guards are
// never heard there. A replacement relieves the guard it finds on the spot, and the relieved
// guard carries the news back (PostHandover), so the protect stage ends with a robot at every
// post and none with two, and without rotating robots through the silent posts.
TEST(Twin, ProtectHoldsEveryPostOnceWithPostsBeyondTheBasesRadioReach) {
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    auto c = office(20);
    c.congestion = false;
    c.radio_range_m = 12.0;
    c.seed = seed;
    // A guard whose arrival nobody heard drives back into reach to report it, then back to its
    // post (RobotBrain::report_arrival): the post is held again once it is back.
    c.protect_hold_s = 60.0;
    const auto r = run_twin(c);
    ASSERT_TRUE(r.has_value()) << r.error();
    ASSERT_GT(r->guard_posts, 0U);
    EXPECT_GT(r->handovers_heard, 0U) << "no post was beyond reach: the test tests nothing";
    ASSERT_TRUE(r->protect_complete_s.has_value()) << r->final_modes;
    EXPECT_EQ(r->guard_posts_occupied, r->guard_posts) << r->final_modes;
    EXPECT_EQ(r->guard_posts_held_truth, r->guard_posts) << r->final_modes;
    EXPECT_EQ(r->guard_posts_doubled_truth, 0U) << r->final_modes;
    EXPECT_LT(r->replacements_created, r->guard_posts);  // no rotation through silent posts
  }
}

// With congestion the guards' reports and the re-queued guard jobs race each other; the
// rosters must still match where the robots really are (before: the rosters said every post
// was held while, for seed 4, only 9 of 16 were).
TEST(Twin, WithCongestionTheProtectStageHoldsEveryPostInGroundTruth) {
  for (std::uint64_t seed : {1, 3, 4}) {
    SCOPED_TRACE(seed);
    auto c = office(20);
    c.seed = seed;
    c.protect_hold_s = 60.0;  // as above: reporting guards are back on their posts
    const auto r = run_twin(c);
    ASSERT_TRUE(r.has_value()) << r.error();
    ASSERT_TRUE(r->protect_complete_s.has_value()) << r->final_modes;
    EXPECT_EQ(r->guard_posts_held_truth, r->guard_posts) << r->final_modes;
    EXPECT_EQ(r->guard_posts_doubled_truth, 0U) << r->final_modes;
  }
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


/// The sim times of `kind` events, optionally of one robot.
std::vector<double> times_of(const MissionRecord& record, EventKind kind, std::optional<std::uint32_t> robot = {}) {
  std::vector<double> out;
  for (const auto& e : record.events())
    if (e.kind == kind && (!robot || e.robot == robot)) out.push_back(e.time_s);
  return out;
}

FailureSpec kill_ids_at(std::vector<int> ids, double at_s, const std::string& role = "robot_agent") {
  FailureSpec f;
  f.at_s = at_s;
  KillSpec k;
  k.role = role;
  k.victims.ids = std::move(ids);
  f.kill = k;
  return f;
}

// The same spec centibots_inject follows: the kill fires at its sim time, the robots die then
// (deaths are recorded at the next whole-second check) and no one else dies.
TEST(TwinFailures, KillFiresAtItsSimTime) {
  auto c = office(8);
  c.protect = false;
  c.max_sim_s = 120.0;
  constexpr double kAt = 45.0;
  c.failures = {kill_ids_at({1, 5}, kAt)};
  const auto r = run_twin(c);
  ASSERT_TRUE(r.has_value()) << r.error();
  const auto fired = times_of(r->record, EventKind::kFailure);
  ASSERT_EQ(fired.size(), 1U);
  EXPECT_GE(fired[0], kAt);
  EXPECT_LT(fired[0], kAt + 0.5);
  EXPECT_EQ(r->robots_killed, 2U);
  const auto deaths = times_of(r->record, EventKind::kRobotDeath);
  ASSERT_EQ(deaths.size(), 2U);
  for (std::uint32_t id : {1U, 5U}) {
    const auto t = times_of(r->record, EventKind::kRobotDeath, id);
    ASSERT_EQ(t.size(), 1U) << "robot " << id;
    EXPECT_GE(t[0], kAt);
    EXPECT_LE(t[0], kAt + 1.5);
  }
}

TEST(TwinFailures, KillFractionShorthandAndSpecAgree) {
  auto c = office(10);
  c.protect = false;
  c.max_sim_s = 40.0;
  c.kill_fraction = 0.3;
  c.kill_at_s = 20.0;
  const auto a = run_twin(c);
  c.kill_fraction.reset();
  c.failures = {kill_fraction_at(0.3, 20.0)};
  const auto b = run_twin(c);
  ASSERT_TRUE(a.has_value() && b.has_value());
  EXPECT_EQ(a->robots_killed, 3U);
  EXPECT_EQ(a->record.events(), b->record.events());
}

// Hierarchical dispatching (paper 4.2): a killed team dispatcher's jobs move to the other
// team, whose robots finish the whole search.
TEST(TwinFailures, KilledDispatcherLosesNoSearchJob) {
  auto c = office(12);
  c.protect = false;
  c.congestion = false;  // transparent robots: what is tested is the hand-over, not traffic jams
  c.dispatchers = 2;
  c.failures = {kill_ids_at({1}, 40.0, "dispatcher")};
  const auto r = run_twin(c);
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_EQ(r->dispatchers_killed, 1U);
  EXPECT_EQ(r->search_jobs_done, r->search_jobs) << r->final_modes;
  bool moved = false;
  for (const auto& e : r->record.events())
    moved = moved || (e.kind == EventKind::kJobRequeued && e.team == 1U && e.time_s >= 40.0 &&
                      e.detail.find("dispatcher died") != std::string::npos);
  EXPECT_TRUE(moved);
  for (const auto& e : r->record.events()) {
    if (e.kind == EventKind::kJobCompleted && e.time_s > 41.0) {
      EXPECT_NE(e.team, 1U) << "a dead team completed a job";
    }
  }
}

TEST(TwinFailures, DrainedBatteryToZeroKillsAndOtherRolesAreReportedNotHonoured) {
  auto c = office(6);
  c.protect = false;
  c.max_sim_s = 60.0;
  FailureSpec drain;
  drain.at_s = 30.0;
  drain.drain_battery = DrainBatterySpec{};
  drain.drain_battery->victims.ids = std::vector<int>{2};
  drain.drain_battery->to = 0.0;
  c.failures = {drain, kill_ids_at({0}, 10.0, "sim_world")};
  const auto r = run_twin(c);
  ASSERT_TRUE(r.has_value()) << r.error();
  const auto t = times_of(r->record, EventKind::kRobotDeath, 2U);
  ASSERT_EQ(t.size(), 1U);
  EXPECT_GE(t[0], 30.0);
  EXPECT_EQ(times_of(r->record, EventKind::kRobotDeath).size(), 1U);
  ASSERT_EQ(r->failures_not_honoured.size(), 1U);
  EXPECT_NE(r->failures_not_honoured[0].find("sim_world"), std::string::npos);
}

TEST(TwinFailures, RadioBlackoutOverTheStartSilencesTheRadioForItsDuration) {
  auto c = office(6);
  c.protect = false;
  c.max_sim_s = 60.0;
  FailureSpec b;
  // Early, while the robots are still near the start: some hear the base when it ends (at
  // 20-30 s, robots that drive at speed have all left the base's reach by its end).
  b.at_s = 5.0;
  b.radio_blackout = RadioBlackoutSpec{0.0, 0.0, 1000.0, 10.0};  // the whole building
  c.failures = {b};
  const auto r = run_twin(c);
  ASSERT_TRUE(r.has_value()) << r.error();
  // Robots' radios are dead: nothing is sent or relayed by a robot during the blackout, so
  // the medium delivers nothing to anyone but what the base station sends into the void.
  for (const auto& e : r->record.events()) {
    if (e.kind != EventKind::kRadioLoad || e.time_s < 6.5 || e.time_s > 14.5) continue;
    EXPECT_NE(e.detail.find(" delivered=0 "), std::string::npos) << e.time_s << " " << e.detail;
  }
  bool after = false;
  for (const auto& e : r->record.events())
    after = after || (e.kind == EventKind::kRadioLoad && e.time_s > 17.0 && e.detail.find(" delivered=0 ") == std::string::npos);
  EXPECT_TRUE(after) << "the radio came back";
}

TEST(TwinFailures, BadSpecIsRefusedWithItsKeyPath) {
  auto c = office(4);
  FailureSpec f = kill_fraction_at(1.5, 10.0);
  c.failures = {f};
  const auto r = run_twin(c);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("mission.failures[0].kill.fraction"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace centibots::twin
