// Scenario (issue 4): sim_world and 20 robot processes that drive scripted paths.
//  - robots 0..9 stand in a chain 15 m apart (radio range 20 m): robot 0's pings reach
//    robot 9, 135 m away, relayed hop by hop;
//  - robots 10..19 stand in a group 45 m beyond the chain's end: their pings to robot 0
//    find no route and are dropped;
//  - robot 5 is SIGKILLed: sim_world stops its body and its radio dies, the chain breaks and
//    robot 9 hears robot 0 no more.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <centibots_idl/Body.h>
#include <centibots_idl/BodyPubSubTypes.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>

#include "centibots/common/map_io.hpp"
#include "centibots/services/participant.hpp"
#include "centibots/services/topic_names.hpp"
#include "dds_test_support.hpp"
#include "launched_run.hpp"
#include "process_test_support.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::slurp;

using testing_support::kBin;

using testing_support::Spawned;

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

TEST(SimWorldRadioScenario, ChainRelaysOutOfRangeDropsAndAKilledRobotBreaksTheChain) {
  const std::string dir = testing_support::temp_path("simworld_scenario");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // An open hall 220 m x 20 m with walls around it, 0.2 m cells.
  OccupancyGrid grid(1100, 100, 0.2, Eigen::Vector2d(0, 0), OccupancyGrid::kFree);
  for (int x = 0; x < grid.width(); ++x) {
    grid.set({x, 0}, OccupancyGrid::kOccupied);
    grid.set({x, grid.height() - 1}, OccupancyGrid::kOccupied);
  }
  for (int y = 0; y < grid.height(); ++y) {
    grid.set({0, y}, OccupancyGrid::kOccupied);
    grid.set({grid.width() - 1, y}, OccupancyGrid::kOccupied);
  }
  ASSERT_TRUE(save_map_server(grid, dir + "/hall.yaml").has_value());

  std::ofstream cfg(dir + "/scenario.yaml");
  cfg << "sim_world:\n  map: " << dir << "/hall.yaml\n  real_time_factor: 4\n  stats_log_period_s: 2\n"
      << "  world:\n    command_center_x_m: 5\n    command_center_y_m: 10\n"
      << "    radio: {range_m: 20, connectivity_period_s: 0.5}\n  start_poses:\n";
  for (int i = 0; i < 10; ++i) cfg << "    - {robot_id: " << i << ", x_m: " << 10 + 15 * i << ", y_m: 10}\n";
  for (int i = 10; i < 20; ++i) {
    cfg << "    - {robot_id: " << i << ", x_m: " << 190 + 2 * (i % 5) << ", y_m: " << (i < 15 ? 7 : 13) << "}\n";
  }
  cfg << "robot_agent:\n  script:\n    waypoints_m: [[1, 0], [1, 1], [0, 1], [0, 0]]\n    ping_period_s: 1\n";
  cfg.close();

  const int domain = testing_support::private_domain();
  const std::string common = " --domain " + std::to_string(domain) + " --seed 11 --config " + dir + "/scenario.yaml";
  Spawned procs;
  procs.domain = domain;
  procs.spawn(kBin + "/sim_world" + common, dir + "/sim_world.log");
  std::vector<pid_t> robot_pid(20);
  for (int i = 0; i < 20; ++i) {
    std::string targets = i == 0 ? "[9]" : (i >= 10 ? "[0]" : "[]");
    robot_pid[i] = procs.spawn(kBin + "/robot_agent --id " + std::to_string(i) + common +
                                   " --set robot_agent.script.ping_targets=" + targets,
                               dir + "/robot-" + std::to_string(i) + ".log");
  }
  const auto log = [&](int i) { return slurp(dir + "/robot-" + std::to_string(i) + ".log"); };

  // Relay over the chain: robot 9 hears robot 0 across 9 hops.
  ASSERT_TRUE(eventually([&] { return count(log(9), " from 0 received") >= 3; }, 120.0))
      << log(9) << "\n--- robot 0 ---\n" << log(0) << "\n--- sim_world, last lines ---\n"
      << testing_support::last_lines(slurp(dir + "/sim_world.log"), 40);
  // Out of range: the group's pings to robot 0 find no route.
  ASSERT_TRUE(eventually([&] {
    const auto sw = slurp(dir + "/sim_world.log");
    static const std::regex no_route(R"(no route (\d+))");
    std::string last;
    for (std::sregex_iterator it(sw.begin(), sw.end(), no_route), end; it != end; ++it) last = (*it)[1];
    return !last.empty() && std::stoi(last) >= 10;
  }, 60.0)) << slurp(dir + "/sim_world.log");
  EXPECT_EQ(count(log(0), " from 1"), 0U);  // robot 0 never hears the group (ids 10..19)
  for (int i = 10; i < 20; ++i) EXPECT_EQ(count(log(0), " from " + std::to_string(i) + " "), 0U);

  // Kill robot 5 in the middle of the chain.
  kill(robot_pid[5], SIGKILL);
  ASSERT_TRUE(eventually([&] {
    return slurp(dir + "/sim_world.log").find("robot 5 left the registry: body stopped, radio dead") != std::string::npos;
  }, 60.0));
  // Its body stays where it died, dead, in the ground truth.
  auto participant = Participant::create(testing_support::private_dds_config(), "observer");
  ASSERT_TRUE(participant.has_value()) << participant.error();
  auto* topic = (*participant)->topic<msg::GroundTruthMsgPubSubType>(topics::kGroundTruth);
  auto* reader = (*participant)->make_reader(topic, "ground_truth_reader");
  std::vector<msg::RobotTruth> seen5;
  ASSERT_TRUE(eventually([&] {
    msg::GroundTruthMsg m;
    dds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      for (const auto& r : m.robots()) {
        if (r.robot_id() == 5) seen5.push_back(r);
      }
    }
    return seen5.size() >= 3;
  }, 60.0));
  for (const auto& r : seen5) EXPECT_FALSE(r.alive());
  EXPECT_NEAR(seen5.front().x_m(), seen5.back().x_m(), 1e-9);
  EXPECT_NEAR(seen5.front().y_m(), seen5.back().y_m(), 1e-9);

  // The chain is broken: robot 9's count of pings from 0 stops growing.
  std::this_thread::sleep_for(std::chrono::seconds(2));  // frames in flight arrive
  const auto before = count(log(9), " from 0 received");
  std::this_thread::sleep_for(std::chrono::seconds(3));  // 12 sim seconds at 4x
  EXPECT_EQ(count(log(9), " from 0 received"), before);
  // ... while robot 4, on robot 0's side of the break, is still in the mesh: the robots keep
  // driving their scripted squares.
  EXPECT_NE(slurp(dir + "/sim_world.log").find("20 bodies"), std::string::npos);
}

}  // namespace
}  // namespace centibots
