// Hierarchical dispatching (paper 4.2): the commander's spatial split, the robot's fallback
// among dispatchers, and the hand-over of a dead dispatcher's jobs with none lost.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>
#include <string>

#include "centibots/dispatch/dispatcher_chooser.hpp"
#include "centibots/dispatch/hierarchy.hpp"
#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;
using testing::of_type;
const EuclideanTravelCost kEuclid;

std::vector<Job> three_rooms() {
  // Three groups of six jobs, around x = -30, 0 + 30 up, and +30.
  std::vector<Job> jobs;
  JobId id = 0;
  for (const Point2 c : {Point2{-30, 0}, Point2{0, 30}, Point2{30, 0}}) {
    for (int i = 0; i < 6; ++i) jobs.push_back(job_at(id++, c.x_m + i % 3, c.y_m + i / 3));
  }
  return jobs;
}

TEST(Split, RobotsAreDealtToTheirPreferredTeamsRoundRobin) {
  const std::vector<TeamId> teams{10, 20, 30};
  EXPECT_EQ(preferred_team(0, teams), 10U);
  EXPECT_EQ(preferred_team(4, teams), 20U);
  EXPECT_EQ(preferred_team(8, teams), 30U);
  std::size_t total = 0;
  for (TeamId t : teams) {
    const std::size_t n = robots_preferring(t, 100, teams);
    EXPECT_TRUE(n == 33U || n == 34U) << n;
    total += n;
  }
  EXPECT_EQ(total, 100U);
  EXPECT_EQ(robots_preferring(40, 100, teams), 0U);  // not a team
  EXPECT_EQ(robots_preferring(10, 100, {}), 0U);
}

TEST(Split, EveryJobGoesToExactlyOneTeamBySpace) {
  const auto split = split_jobs_among_teams(three_rooms(), {10, 20, 30}, {0, 0}, kEuclid);
  ASSERT_EQ(split.size(), 3U);
  std::set<JobId> seen;
  for (const auto& tj : split) {
    EXPECT_EQ(tj.jobs.size(), 6U);
    const JobId group = tj.jobs.front().id / 6;
    for (const Job& j : tj.jobs) {
      EXPECT_EQ(j.team, tj.team);
      EXPECT_EQ(j.id / 6, group) << "a team's jobs span two rooms";
      EXPECT_TRUE(seen.insert(j.id).second);
    }
  }
  EXPECT_EQ(seen.size(), 18U);
}

TEST(Split, EachTeamsDispatcherPlansForTheRobotsThatPreferIt) {
  // As the commander does (Commander::start_search): each team's count is robots_preferring,
  // and its dispatcher, told it (expect_robots), plans a region for each from the first
  // request. Eight robots, three teams: robots 0, 3, 6 prefer team 0; 1, 4, 7 team 1; 2, 5 team 2.
  const std::vector<TeamId> teams{0, 1, 2};
  constexpr std::size_t kRobots = 8;
  TeamLedger ledger;
  auto split = ledger.split(three_rooms(), teams, {0, 0}, kEuclid);
  ASSERT_EQ(split.size(), teams.size());
  for (auto& tj : split) {
    EXPECT_FALSE(tj.robots.has_value()) << "the split alone does not know the robots";
    tj.robots = robots_preferring(tj.team, kRobots, teams);
  }
  std::map<TeamId, std::unique_ptr<Dispatcher>> live;
  for (const auto& tj : split) {
    DispatcherConfig c;
    c.team = tj.team;
    c.mode = DispatchMode::managed;
    c.strategy = StrategyKind::partition;
    c.nearby.enabled = false;
    auto d = std::make_unique<Dispatcher>(c, testing::euclid());
    d->expect_robots(*tj.robots);
    d->add_jobs(tj.jobs);
    // The first robot that prefers the team asks.
    const RobotId first = static_cast<RobotId>(tj.team);
    ASSERT_EQ(preferred_team(first, teams), tj.team);
    ASSERT_EQ(of_type<JobAssignment>(d->handle(testing::request(first, 0, 0), 0.0)).size(), 1U);
    live[tj.team] = std::move(d);
  }
  const std::map<TeamId, std::size_t> preferring{{0, 3}, {1, 3}, {2, 2}};
  for (const auto& [team, d] : live) {
    SCOPED_TRACE("team " + std::to_string(team));
    EXPECT_EQ(d->expected_robots(), preferring.at(team));
    EXPECT_EQ(d->partition().regions_requested(), preferring.at(team));
    EXPECT_EQ(d->partition().clusters().size(), preferring.at(team));
  }
  // Team 1 dies: the hand-over says nothing of robots, and the others keep their counts.
  live.erase(1);
  const auto moved = ledger.team_died(1, kEuclid);
  ASSERT_FALSE(moved.empty());
  for (const auto& tj : moved) {
    EXPECT_FALSE(tj.robots.has_value());
    live.at(tj.team)->add_jobs(tj.jobs);
    EXPECT_EQ(live.at(tj.team)->expected_robots(), preferring.at(tj.team));
  }
}

ChooserConfig chooser_config() {
  ChooserConfig c;
  c.answer_timeout_s = 3.0;
  c.retry_unreachable_after_s = 20.0;
  c.retry_empty_after_s = 10.0;
  return c;
}

TEST(Chooser, FallsBackWhenThePreferredDispatcherDoesNotAnswer) {
  DispatcherChooser ch({1, 2, 3}, 2, chooser_config());
  EXPECT_EQ(ch.begin_request(0.0), 2U);  // preferred first
  EXPECT_FALSE(ch.poll(2.9).has_value());
  EXPECT_EQ(ch.poll(3.0), 1U);  // no answer within the timeout: the next one
  ch.on_job(1, 3.5);
  EXPECT_EQ(ch.current(), 1U);
  // The unreachable preferred one is skipped until its retry time, then tried first again.
  EXPECT_EQ(ch.begin_request(10.0), 1U);
  ch.on_job(1, 10.1);
  EXPECT_EQ(ch.begin_request(23.0), 2U);
}

TEST(Chooser, FallsBackWhenThePreferredDispatcherIsOutOfJobs) {
  DispatcherChooser ch({1, 2}, 1, chooser_config());
  EXPECT_EQ(ch.begin_request(0.0), 1U);
  EXPECT_EQ(ch.on_no_jobs(1, 0.2), 2U);             // load balancing: ask the other team
  EXPECT_FALSE(ch.on_no_jobs(2, 0.4).has_value());  // nobody has work
  EXPECT_FALSE(ch.begin_request(5.0).has_value());
  EXPECT_EQ(ch.begin_request(10.2), 1U);  // empty marks expire: it may have had a hand-over
}

TEST(Chooser, DeadDispatchersAreNotAskedAndPendingRequestsMoveOn) {
  DispatcherChooser ch({1, 2}, 1, chooser_config());
  EXPECT_EQ(ch.begin_request(0.0), 1U);
  EXPECT_EQ(ch.mark_dead(1, 0.5), 2U);
  EXPECT_EQ(ch.candidates(100.0), (std::vector<DispatcherId>{2}));
  ch.mark_alive(1);
  EXPECT_EQ(ch.candidates(100.0), (std::vector<DispatcherId>{1, 2}));
}

// Three team dispatchers, robots working instantly; the busiest dies mid-mission; the
// commander hands its unfinished jobs to the others; every job still gets done.
TEST(HandOver, DeadDispatchersJobsGoToTheOthersNoneLost) {
  const auto jobs = three_rooms();
  TeamLedger ledger;
  const std::vector<TeamId> teams{0, 1, 2};
  std::map<TeamId, std::unique_ptr<Dispatcher>> live;
  for (const auto& tj : ledger.split(jobs, teams, {0, 0}, kEuclid)) {
    DispatcherConfig c;
    c.team = tj.team;
    c.strategy = StrategyKind::closest;
    c.nearby.enabled = false;
    live[tj.team] = std::make_unique<Dispatcher>(c, testing::euclid());
    live[tj.team]->add_jobs(tj.jobs);
  }
  std::map<RobotId, DispatcherChooser> robots;
  for (RobotId r = 0; r < 6; ++r)
    robots.emplace(r, DispatcherChooser(teams, r % 3, chooser_config()));
  std::set<JobId> done;
  std::map<RobotId, std::optional<std::pair<TeamId, JobId>>> holding;
  std::map<RobotId, std::optional<TeamId>> asking;

  for (double t = 0.0; t < 200.0; t += 1.0) {
    if (t == 4.0) {  // team 1 dies: its dispatcher is gone with whatever it knew
      live.erase(1);
      for (const auto& tj : ledger.team_died(1, kEuclid)) live.at(tj.team)->add_jobs(tj.jobs);
    }
    for (auto& [r, ch] : robots) {
      if (auto& h = holding[r]) {  // finish the held job, report it
        done.insert(h->second);
        if (live.contains(h->first)) {
          live.at(h->first)->handle(JobDone{r, h->second}, t);
          ledger.record_completion(h->second);
        }
        h.reset();
        continue;
      }
      auto& a = asking[r];
      if (!a)
        a = ch.begin_request(t);
      else if (auto next = ch.poll(t))
        a = next;
      if (!a || !live.contains(*a)) continue;  // dead dispatchers never answer
      const auto out = live.at(*a)->handle(testing::request(r, 0, 0), t);
      if (const auto got = of_type<JobAssignment>(out); !got.empty()) {
        ch.on_job(*a, t);
        holding[r] = std::make_pair(*a, got[0].job.id);
        a.reset();
      } else {
        a = ch.on_no_jobs(*a, t);
      }
    }
    for (auto& [team, d] : live) d->tick(t);
  }
  for (const Job& j : jobs) EXPECT_TRUE(done.contains(j.id)) << "job " << j.id << " lost";
  for (const auto& [team, d] : live) EXPECT_TRUE(d->finished()) << "team " << team;
  EXPECT_TRUE(ledger.unfinished(1).empty());
  EXPECT_EQ(ledger.live_teams(), (std::vector<TeamId>{0, 2}));
}

}  // namespace
}  // namespace centibots::dispatch
