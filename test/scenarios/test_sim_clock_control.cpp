// Scenario (issue 4, clock): sim_world as a process, paused, re-paced and resumed with
// centibots_sim_control. While paused the published sim time and tick stand still across
// wall time, and so does a follower's clock; after resume both advance. Only ordering and
// equality are asserted; every wait is a generous bounded poll.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "centibots/common/map_io.hpp"
#include "centibots/services/dds_clock.hpp"
#include "centibots/services/participant.hpp"
#include "dds_test_support.hpp"
#include "launched_run.hpp"
#include "process_test_support.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::run_command;
using testing_support::slurp;

using testing_support::kBin;

using testing_support::Spawned;

TEST(SimClockControlScenario, PauseHoldsTimeResumeAdvancesItAndTheFactorChanges) {
  const std::string dir = testing_support::temp_path("sim_clock_control");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  OccupancyGrid grid(100, 100, 0.2, Eigen::Vector2d(0, 0), OccupancyGrid::kFree);  // 20 m square
  for (int i = 0; i < 100; ++i) {
    grid.set({i, 0}, OccupancyGrid::kOccupied);
    grid.set({i, 99}, OccupancyGrid::kOccupied);
    grid.set({0, i}, OccupancyGrid::kOccupied);
    grid.set({99, i}, OccupancyGrid::kOccupied);
  }
  ASSERT_TRUE(save_map_server(grid, dir + "/room.yaml").has_value());
  std::ofstream(dir + "/clock.yaml") << "sim_world:\n  map: " << dir << "/room.yaml\n  real_time_factor: 2\n"
                                     << "  world:\n    command_center_x_m: 10\n    command_center_y_m: 10\n";

  const int domain = testing_support::private_domain();
  const std::string dds = " --domain " + std::to_string(domain);
  const auto control = [&](const std::string& args) {
    return run_command(kBin + "/centibots_sim_control" + dds + " " + args);
  };

  // Bad requests are refused before anything is sent; with no sim_world nothing confirms.
  EXPECT_EQ(control("jump").status, 2);
  EXPECT_EQ(control("rtf -3").status, 2);
  EXPECT_EQ(control("rtf fast").status, 2);
  EXPECT_EQ(control("--timeout 1 pause").status, 1);

  Spawned procs;
  procs.domain = domain;
  procs.spawn(kBin + "/sim_world" + dds + " --seed 3 --config " + dir + "/clock.yaml", dir + "/sim_world.log");
  const auto sw_log = [&] { return slurp(dir + "/sim_world.log"); };

  auto participant = Participant::create(testing_support::private_dds_config(), "clock-observer");
  ASSERT_TRUE(participant.has_value()) << participant.error();
  SimClockWatcher watcher(**participant);
  ProcessClock follower_clock(**participant, ClockSource::kSim);
  auto& follower = dynamic_cast<SimClockFollower&>(follower_clock.clock());
  const auto latest = [&] { return watcher.latest().value_or(SimClockSample{}); };
  // Waits for `n` more samples after this call, then returns the newest.
  const auto after_samples = [&](std::uint64_t n) {
    const std::uint64_t start = watcher.samples_received();
    EXPECT_TRUE(eventually([&] { return watcher.samples_received() >= start + n; }, 60.0));
    return latest();
  };

  ASSERT_TRUE(eventually([&] { return latest().sim_time_s > 0.0 && !latest().paused; }, 60.0)) << sw_log();
  EXPECT_EQ(latest().target_factor, 2.0);

  // Pause: the clock stands still across several samples (about a wall second apart).
  const auto paused = control("pause");
  ASSERT_EQ(paused.status, 0) << paused.err << sw_log();
  ASSERT_TRUE(eventually([&] { return latest().paused && follower.paused(); }, 30.0));
  const SimClockSample p1 = latest();
  const double f1 = follower.now_s();
  const SimClockSample p2 = after_samples(4);
  EXPECT_TRUE(p2.paused);
  EXPECT_EQ(p2.sim_time_s, p1.sim_time_s);
  EXPECT_EQ(p2.tick, p1.tick);
  EXPECT_EQ(follower.now_s(), f1);  // the follower does not extrapolate while paused
  EXPECT_GE(f1, p1.sim_time_s);     // nor did it go backward to meet the pause

  // A new factor while paused: taken, and still paused.
  const auto rtf = control("rtf 5");
  ASSERT_EQ(rtf.status, 0) << rtf.err << sw_log();
  const SimClockSample p3 = after_samples(2);
  EXPECT_EQ(p3.target_factor, 5.0);
  EXPECT_TRUE(p3.paused);
  EXPECT_EQ(p3.sim_time_s, p1.sim_time_s);
  EXPECT_EQ(follower.now_s(), f1);
  // Pausing twice is harmless.
  EXPECT_EQ(control("pause").status, 0);

  // Resume: time moves on from where it stopped, for the publisher and the follower.
  const auto resumed = control("resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err << sw_log();
  ASSERT_TRUE(eventually([&] { return !latest().paused && latest().sim_time_s > p1.sim_time_s; }, 30.0));
  EXPECT_GT(latest().tick, p1.tick);
  EXPECT_EQ(latest().target_factor, 5.0);
  ASSERT_TRUE(eventually([&] { return follower.now_s() > f1; }, 30.0));

  // As fast as possible, then back to a factor, while running.
  ASSERT_EQ(control("rtf max").status, 0) << sw_log();
  ASSERT_TRUE(eventually([&] { return latest().target_factor < 0.0; }, 30.0));
  const double t_max = latest().sim_time_s;
  ASSERT_TRUE(eventually([&] { return latest().sim_time_s > t_max; }, 30.0));
  ASSERT_EQ(control("rtf 1.5").status, 0) << sw_log();
  EXPECT_TRUE(eventually([&] { return latest().target_factor == 1.5; }, 30.0));

  const std::string log = sw_log();
  EXPECT_NE(log.find("clock paused at sim"), std::string::npos) << log;
  EXPECT_NE(log.find("clock resumed at sim"), std::string::npos) << log;
}

}  // namespace
}  // namespace centibots
