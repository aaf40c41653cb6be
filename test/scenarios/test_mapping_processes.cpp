// Scenario test (issue 6, item 2): the mission from an unknown building as real processes
// over DDS, launched by scripts/launch with config/missions/mapping.yaml — sim_world,
// map_publisher in fuse mode, spare, the commander with mission.mapping on, one dispatcher,
// 4 mapper robot processes on the shipped office. Checked: the mappers'
// scans reach the map_publisher, mapping ends (every mapper done, or the mapping time limit
// the test sets to bound its length), the fused map saved by map_publisher covers at least
// kMinMappedFraction of the office's reachable free space with few wrong cells, spare builds
// its TG on that map and places the search, the commander starts the search stage with
// every robot counted, and the mappers, turned explorers, search on the fused map.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <thread>

#include <centibots_idl/Map.h>
#include <centibots_idl/MapPubSubTypes.h>

#include "centibots/common/map_io.hpp"
#include "centibots/mapping/map_quality.hpp"
#include "centibots/services/participant.hpp"
#include "centibots/services/topic_names.hpp"
#include "centibots/world/command_center.hpp"
#include "launched_run.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::kSource;
using testing_support::slurp;

constexpr int kMappers = 4;
/// Mappers only: an explorer idling near the command center during mapping is a wall on the
/// mappers' lasers (sim_world's laser sees robots), which in the first runs boxed them in the
/// start room. The search stage starts with the robots registered: the mappers, which turn
/// explorers when the map is final.
constexpr int kRobots = 4;
/// The test's bound, in sim seconds: each mapper explores for kMapperBudgetS (its
/// mapper.time_budget_s), then drives home into radio range and hands over every scan the
/// team gave it; map_publisher.max_mapping_s is only a safety net (cutting mapping there
/// while the mappers are out of range loses what they hold: 0.33 in one run). At a
/// real-time factor of kRealTimeFactor: about two and a half minutes of wall time.
constexpr double kMapperBudgetS = 1000.0;
constexpr double kMaxMappingS = 1500.0;
constexpr double kRealTimeFactor = 8.0;
/// In-process, 4 mappers map 99.9 % of the office in ~1650 sim s (scripts/bench/mapping).
/// As processes, before the mappers shared their scans (2026-12-14): 0.22 and 0.33 in 900 s.
/// With the digest exchange (mapping/scan_sync.hpp) and the wedge/boxed-in recoveries of
/// the mapper role (2026-12-16): 0.972 with 4 mappers and a 1000 s budget; 6 mappers end on
/// their own (every mapper done) at ~1200 s with 0.9985. The floor leaves room for the
/// run-to-run spread of a multi-process run.
constexpr double kMinMappedFraction = 0.85;
constexpr double kMaxWrongFraction = 0.01;
constexpr double kWallTimeoutS = 240.0;

/// The mapping mission, launched; stopped by pid whatever the test's outcome.
class LaunchedMappingRun : public testing_support::LaunchedRun {
 public:
  LaunchedMappingRun()
      : LaunchedRun("mapping_mission", 25000,
                    "--robots " + std::to_string(kRobots) + " --mappers " + std::to_string(kMappers) +
                        " --dispatchers 1 --seed 5 --config " + kSource + "/config/missions/mapping.yaml" +
                        " --set mission.wait_for_robots=" + std::to_string(kRobots) +
                        " --set mission.protect=false --set mission.record_dir=" +
                        testing_support::temp_path("mapping_mission") + "/record --set mission.max_sim_s=3000" +
                        " --set map_publisher.max_mapping_s=" + std::to_string(kMaxMappingS) +
                        " --set mapper.time_budget_s=" + std::to_string(kMapperBudgetS) +
                        " --set sim_world.real_time_factor=" + std::to_string(kRealTimeFactor)) {}
};

/// A viewer joining after the map was published: the topic's durability hands it the
/// latest (final) map at once. Returns that sample's `final` and size, or nullopt.
std::optional<msg::OccupancyGridMsg> late_joiner_map(int ds_port) {
  DdsConfig c = testing_support::private_dds_config();
  c.discovery_server = DiscoveryServerAddress{"127.0.0.1", ds_port, 0};
  auto p = Participant::create(c, "test_map_viewer");
  if (!p) return std::nullopt;
  Participant& part = **p;
  auto* topic = part.topic<msg::OccupancyGridMsgPubSubType>(topics::kOccupancyGrid);
  auto* reader = part.make_reader(topic, "map_grid_reader", nullptr, 1);
  std::optional<msg::OccupancyGridMsg> got;
  eventually([&] {
    msg::OccupancyGridMsg m;
    dds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) got = m;
    return got && got->final();
  }, 30.0);
  part.delete_reader(reader);
  return got;
}

TEST(MappingScenario, FourMappersMapTheOfficeAndTheSearchStartsOnTheFusedMap) {
  LaunchedMappingRun run;
  ASSERT_TRUE(run.launched()) << run.launch_error();
  ASSERT_TRUE(run.wait_for_log("map_publisher-0", "mapping over", kWallTimeoutS))
      << "mapping did not end; map_publisher log tail:\n"
      << testing_support::last_lines(run.log("map_publisher-0"), 15) << "\nmapper 0 log tail:\n"
      << testing_support::last_lines(run.log("robot_agent-0"), 15);

  // The map as map_publisher saved it when mapping ended, against the building's truth.
  const auto truth = load_map_server(kSource + "/config/buildings/office.yaml");
  ASSERT_TRUE(truth);
  const auto fused = load_map_server(run.dir() + "/record/map_publisher/map.yaml");
  ASSERT_TRUE(fused) << fused.error().message;
  const auto cc = world::most_open_point(*truth);
  ASSERT_TRUE(cc);
  const auto q = mapping::evaluate_map(*fused, *truth, *cc);
  ASSERT_TRUE(q) << q.error();
  std::cout << "fused office map: mapped_fraction " << q->mapped_fraction << ", wrong_fraction "
            << q->wrong_fraction << "\n";
  EXPECT_GE(q->mapped_fraction, kMinMappedFraction);
  EXPECT_LE(q->wrong_fraction, kMaxWrongFraction);
  // Every mapper's scans reached the map_publisher.
  const std::string publisher_log = run.log("map_publisher-0");
  EXPECT_NE(publisher_log.find("from " + std::to_string(kMappers) + " mappers"), std::string::npos)
      << testing_support::last_lines(publisher_log, 10);
  // Mapping ended because every mapper finished (its budget) with all its scans in, not
  // because the safety limit cut it while the mappers were still out of range.
  EXPECT_NE(publisher_log.find("mapping over (every mapper done)"), std::string::npos)
      << testing_support::last_lines(publisher_log, 10);
  // The persisted state is there for a restart.
  EXPECT_TRUE(std::filesystem::exists(run.dir() + "/record/map_publisher/fusion.state"));

  // The OccupancyGrid topic gives a late joiner the final map.
  const auto late = late_joiner_map(run.ds_port());
  ASSERT_TRUE(late.has_value()) << "no map on the OccupancyGrid topic for a late joiner";
  EXPECT_TRUE(late->final());
  EXPECT_EQ(late->width(), truth->width());
  EXPECT_GT(late->cells_z().size(), 0u);

  // Hand-over: the commander's mapping stage ends, spare builds its TG on the fused map and
  // places the search, the search stage starts.
  ASSERT_TRUE(run.wait_for_log("commander-0", "mapping stage over", 60.0))
      << testing_support::last_lines(run.log("commander-0"), 10);
  ASSERT_TRUE(run.wait_for_log("spare-0", "search placement for", 90.0))
      << testing_support::last_lines(run.log("spare-0"), 10);
  EXPECT_NE(run.log("spare-0").find("TG of"), std::string::npos);
  ASSERT_TRUE(run.wait_for_log("commander-0", "search stage at", 60.0))
      << testing_support::last_lines(run.log("commander-0"), 10);
  static const std::regex jobs(R"(search stage at [0-9.]+ s: (\d+) jobs for (\d+) robots)");
  std::smatch m;
  const std::string commander_log = run.log("commander-0");
  ASSERT_TRUE(std::regex_search(commander_log, m, jobs));
  EXPECT_GT(std::stoi(m[1]), 0);
  EXPECT_EQ(std::stoi(m[2]), kRobots);  // every robot counted: the mappers search too

  // When the map is final every mapper becomes an explorer (same process) and searches.
  for (int id = 0; id < kMappers; ++id) {
    const std::string name = "robot_agent-" + std::to_string(id);
    EXPECT_TRUE(run.wait_for_log(name, "switches from mapper to explorer", 30.0))
        << testing_support::last_lines(run.log(name), 10);
    // It plans on the map the team built (the OccupancyGrid topic), not the building's file.
    EXPECT_TRUE(run.wait_for_log(name, "planning on the final fused map", 30.0))
        << testing_support::last_lines(run.log(name), 10);
  }
  EXPECT_TRUE(run.wait_for_log("robot_agent-0", "mode working", 60.0))
      << testing_support::last_lines(run.log("robot_agent-0"), 10);
}

}  // namespace
}  // namespace centibots
