// Scenario tests (issue 5, item 2): the mission as real processes over DDS, launched by
// scripts/launch with the default mission config — sim_world, map_publisher, spare, the
// commander, team dispatchers and the robot processes — each with a checked end condition
// read from the commander's summary.json:
//  (a) search finds the OOI and the protect stage ends with every guard post occupied;
//  (b) 10 % of the robots are SIGKILLed during the search: every search job still completes;
//  (c) three team dispatchers, the busiest one SIGKILLed mid-search: no job is lost.
// The robot count is CENTIBOTS_SCENARIO_ROBOTS (default 30, so CI stays within its time; the
// issue's 100-robot runs use the same test with the variable set, and CENTIBOTS_SCENARIO_RTF=1).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "launched_run.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::kSource;
using testing_support::run_command;
using testing_support::slurp;

int scenario_robots() {
  const char* v = std::getenv("CENTIBOTS_SCENARIO_ROBOTS");
  return v != nullptr ? std::max(5, std::atoi(v)) : 30;
}

/// Sim time runs this many times faster than wall time (CENTIBOTS_SCENARIO_RTF, default 4;
/// 100 robot processes on 2 cores keep up with about 1).
std::string scenario_rtf() {
  const char* v = std::getenv("CENTIBOTS_SCENARIO_RTF");
  return v != nullptr && std::atof(v) > 0 ? std::string(v) : std::string("4");
}

/// A launched mission, stopped (by pid, through scripts/stop) whatever the test's outcome.
class LaunchedRun : public testing_support::LaunchedRun {
 public:
  LaunchedRun(const std::string& name, int robots, int dispatchers, bool protect, int port_offset)
      : testing_support::LaunchedRun(
            "mission_" + name, 21000 + port_offset * 1000,
            "--robots " + std::to_string(robots) + " --dispatchers " + std::to_string(dispatchers) +
                " --seed 5 --config " + kSource + "/config/missions/default.yaml" +
                " --set mission.wait_for_robots=" + std::to_string(robots) +
                " --set mission.dispatchers=" + std::to_string(dispatchers) +
                " --set mission.protect=" + (protect ? "true" : "false") + " --set mission.record_dir=" +
                testing_support::temp_path("mission_" + name) + "/record --set mission.max_sim_s=3000" +
                " --set sim_world.real_time_factor=" + scenario_rtf()) {}

  /// Search jobs done and total from the commander's latest progress line.
  [[nodiscard]] std::pair<int, int> search_progress() const {
    static const std::regex re(R"(search jobs (\d+)/(\d+))");
    const std::string text = log("commander-0");
    std::pair<int, int> last{0, 0};
    for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it)
      last = {std::stoi((*it)[1]), std::stoi((*it)[2])};
    return last;
  }
  /// The summary the commander writes when the mission ends.
  [[nodiscard]] std::optional<nlohmann::json> summary() const {
    const std::string text = slurp(dir() + "/record/summary.json");
    if (text.empty()) return std::nullopt;
    auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    return j;
  }
  std::optional<nlohmann::json> wait_for_summary(double timeout_s) const {
    std::optional<nlohmann::json> s;
    eventually([&] { return (s = summary()).has_value(); }, timeout_s, pause);
    return s;
  }
  bool wait_for_search_fraction(double fraction, double timeout_s) const {
    return eventually([&] {
      const auto [done, total] = search_progress();
      return total > 0 && done >= fraction * total;
    }, timeout_s, pause);
  }
};

/// Wall time a mission may take: an hour of sim time (mission.max_sim_s is 3000 s).
const double kMissionTimeoutS = 3600.0 / std::stod(scenario_rtf());

// (a) The search finds the OOI and the protect stage ends with every guard post occupied
// and held for mission.protect_hold_s.
TEST(MissionScenario, SearchFindsTheOoiAndProtectOccupiesEveryPost) {
  const int robots = scenario_robots();
  LaunchedRun run("protect", robots, 1, /*protect=*/true, 0);
  ASSERT_TRUE(run.launched()) << run.launch_error();
  const auto s = run.wait_for_summary(kMissionTimeoutS);
  ASSERT_TRUE(s.has_value()) << "no summary.json; commander log tail:\n" << run.log("commander-0").substr(0, 4000);
  EXPECT_EQ((*s)["reason"], "protect held") << s->dump();
  EXPECT_GT((*s)["search_jobs"].get<int>(), 0);
  EXPECT_EQ((*s)["search_jobs_done"], (*s)["search_jobs"]) << s->dump();
  EXPECT_FALSE((*s)["ooi_found_s"].is_null()) << s->dump();
  EXPECT_GT((*s)["guard_posts"].get<int>(), 0);
  EXPECT_EQ((*s)["guard_posts_occupied"], (*s)["guard_posts"]) << s->dump();
}

TEST(MissionScenario, TenPercentOfTheRobotsKilledDuringTheSearchLoseNoJob) {
  const int robots = scenario_robots();
  LaunchedRun run("kills", robots, 1, /*protect=*/false, 1);
  ASSERT_TRUE(run.launched()) << run.launch_error();
  ASSERT_TRUE(run.wait_for_search_fraction(0.2, kMissionTimeoutS)) << "the search did not get going";
  const auto k = run_command(kSource + "/scripts/kill --run-dir " + run.dir() + " --role robot_agent --fraction 0.1 --seed 9");
  ASSERT_EQ(k.status, 0) << k.err;
  const auto killed = testing_support::line_count(k.out);
  EXPECT_EQ(killed, static_cast<std::size_t>(std::lround(0.1 * robots)));
  const auto s = run.wait_for_summary(kMissionTimeoutS);
  ASSERT_TRUE(s.has_value()) << "no summary.json";
  EXPECT_EQ((*s)["reason"], "search complete") << s->dump();
  EXPECT_EQ((*s)["search_jobs_done"], (*s)["search_jobs"]) << s->dump();
  EXPECT_GE((*s)["robots_lost"].get<std::size_t>(), killed) << s->dump();
}

TEST(MissionScenario, HierarchicalBusiestDispatcherKilledLosesNoJob) {
  const int robots = scenario_robots();
  LaunchedRun run("hierarchical", robots, 3, /*protect=*/false, 2);
  ASSERT_TRUE(run.launched()) << run.launch_error();
  ASSERT_TRUE(run.wait_for_search_fraction(0.2, kMissionTimeoutS)) << "the search did not get going";
  // The busiest team: the most jobs known, from each dispatcher's "(N known)" lines.
  static const std::regex known(R"(\((\d+) known\))");
  int busiest = 0, most = -1;
  for (int t = 0; t < 3; ++t) {
    const std::string text = run.log("dispatcher-" + std::to_string(t));
    int n = 0;
    for (std::sregex_iterator it(text.begin(), text.end(), known), end; it != end; ++it) n = std::stoi((*it)[1]);
    if (n > most) most = n, busiest = t;
  }
  ASSERT_GT(most, 0);
  const auto k = run_command(kSource + "/scripts/kill --run-dir " + run.dir() + " --role dispatcher --id " +
                             std::to_string(busiest));
  ASSERT_EQ(k.status, 0) << k.err;
  const auto s = run.wait_for_summary(kMissionTimeoutS);
  ASSERT_TRUE(s.has_value()) << "no summary.json";
  EXPECT_EQ((*s)["reason"], "search complete") << s->dump();
  EXPECT_EQ((*s)["dispatchers_lost"], 1) << s->dump();
  EXPECT_EQ((*s)["search_jobs_done"], (*s)["search_jobs"]) << s->dump();
}

}  // namespace
}  // namespace centibots
