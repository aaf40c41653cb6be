// Scenario test (issue 7, recorder durability as processes): the commander streams its run
// record. A known-map mission is launched by scripts/launch; once the search has started and
// a job is done, the commander is SIGKILLed. What it recorded until then is intact and
// readable: events.jsonl (read back by read_record_jsonl) with the search stage and the
// completion, events.csv, the map and TG it planned on, and the search jobs; no summary.json,
// since the mission never ended. The team dispatcher streams its part beside it
// (dispatcher-0/events.jsonl): the assignments of the search jobs. This is what the report of
// a killed run draws from.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <thread>

#include "centibots/common/map_io.hpp"
#include "centibots/twin/mission_record.hpp"
#include "launched_run.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::kSource;
using testing_support::run_command;
using testing_support::slurp;
constexpr int kRobots = 8;

bool has_event(const std::vector<twin::MissionEvent>& events, twin::EventKind kind, const std::string& detail = "") {
  for (const auto& e : events)
    if (e.kind == kind && (detail.empty() || e.detail == detail)) return true;
  return false;
}

TEST(CommanderRecord, AKilledCommanderLeavesItsRecordIntact) {
  const std::string record = testing_support::temp_path("commander_record") + "/record";
  const testing_support::LaunchedRun run(
      "commander_record", 27000,
      "--robots " + std::to_string(kRobots) + " --seed 11 --config " + kSource + "/config/missions/default.yaml" +
          " --set mission.wait_for_robots=" + std::to_string(kRobots) + " --set mission.protect=false" +
          " --set mission.record_dir=" + record + " --set sim_world.real_time_factor=4");
  ASSERT_TRUE(run.launched()) << run.launch_error();
  const std::string& dir = run.dir();

  // Bounded wait for the search to start and one job to be done, read from the streamed file.
  const auto pause = testing_support::LaunchedRun::pause;
  const bool started = eventually([&] {
    auto r = twin::read_record_jsonl(record + "/events.jsonl");
    return r && has_event(r->events, twin::EventKind::kStageChange, "search") &&
           has_event(r->events, twin::EventKind::kJobCompleted);
  }, 600.0, pause);
  ASSERT_TRUE(started) << "no search stage and completion in the record; commander log:\n"
                       << testing_support::last_lines(slurp(dir + "/logs/commander-0.log"), 30);
  ASSERT_FALSE(std::filesystem::exists(record + "/summary.json")) << "the mission ended before the kill";
  const auto kill = run_command(kSource + "/scripts/kill --run-dir " + dir + " --role commander");
  ASSERT_EQ(kill.status, 0) << kill.err;

  auto r = twin::read_record_jsonl(record + "/events.jsonl");
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_TRUE(has_event(r->events, twin::EventKind::kStageChange, "search"));
  EXPECT_TRUE(has_event(r->events, twin::EventKind::kJobCompleted));
  const std::string csv = slurp(record + "/events.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time_s,kind,robot,job,team,detail");
  // The same events plus the header; a kill between an event's two lines leaves the CSV one ahead.
  const std::size_t csv_events = testing_support::line_count(csv) - 1;
  EXPECT_TRUE(csv_events == r->events.size() || csv_events == r->events.size() + 1)
      << csv_events << " CSV events, " << r->events.size() << " JSON lines";

  const auto jobs = nlohmann::json::parse(slurp(record + "/search_jobs.json"), nullptr, false);
  ASSERT_TRUE(jobs.is_array() && !jobs.empty()) << slurp(record + "/search_jobs.json");
  for (const auto& e : r->events)
    if (e.kind == twin::EventKind::kJobCompleted) {
      bool known = false;
      for (const auto& j : jobs) known = known || j["id"].get<std::uint32_t>() == e.job;
      EXPECT_TRUE(known) << "completed job " << e.job.value_or(0) << " is not among the recorded search jobs";
    }
  auto team = twin::read_record_jsonl(record + "/dispatcher-0/events.jsonl");
  ASSERT_TRUE(team.has_value()) << team.error();
  ASSERT_TRUE(has_event(team->events, twin::EventKind::kJobAssigned));
  for (const auto& e : team->events)
    if (e.kind == twin::EventKind::kJobAssigned) {
      bool known = false;
      for (const auto& j : jobs) known = known || j["id"].get<std::uint32_t>() == e.job;
      EXPECT_TRUE(known) << "assigned job " << e.job.value_or(0) << " is not among the recorded search jobs";
      EXPECT_EQ(e.team, 0U);
    }
  const auto tg = nlohmann::json::parse(slurp(record + "/tg.json"), nullptr, false);
  ASSERT_FALSE(tg.is_discarded());
  EXPECT_FALSE(tg["vertices"].empty());
  EXPECT_FALSE(tg["edges"].empty());
  auto map = load_map_server(record + "/mission_map.yaml");
  ASSERT_TRUE(map.has_value()) << map.error().to_string();
  const auto office = load_map_server(kSource + "/config/buildings/office.yaml");
  ASSERT_TRUE(office.has_value());
  EXPECT_EQ(map->width(), office->width());
  EXPECT_EQ(map->height(), office->height());
  EXPECT_FALSE(std::filesystem::exists(record + "/summary.json"));
}

}  // namespace
}  // namespace centibots
