// The same seed and inputs give the same world; another seed gives another one.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace centibots::world {
namespace {

std::vector<Pose2d> run(std::uint64_t seed) {
  OccupancyGrid g = test::box_grid(200, 160);
  test::add_wall_x(g, 100, 0, 100);
  WorldConfig c;  // random OOI and intruders on
  c.intruders.count = 2;
  c.radio.loss_probability_per_hop = 0.2;
  auto w = test::make_world(g, c, seed);
  RobotTypeConfig noisy = amigobot();
  noisy.odometry.distance_sigma_per_m = 0.05;
  noisy.odometry.yaw_sigma_per_rad = 0.05;
  Rng place = make_rng(seed, "test.place");
  for (RobotId id = 0; id < 20; ++id) {
    const RobotTypeConfig type = id == 0 ? pioneer2() : noisy;
    const auto pose = w->sample_free_pose(type.radius_m, place);
    EXPECT_TRUE(pose);
    EXPECT_TRUE(w->add_robot(id, type, *pose));
  }
  for (int k = 0; k < 200; ++k) {
    if (k % 20 == 0) {
      for (RobotId id = 0; id < 20; ++id) {
        const auto goal = w->sample_free_pose(0.2, place);
        w->set_waypoints(id, {goal->position()});
        w->send(RadioFrame{id, (id + 1) % 20, 3, std::vector<std::uint8_t>(50, 1), {}});
      }
    }
    w->step();
  }
  std::vector<Pose2d> out;
  for (const auto& s : w->snapshot().robots) {
    out.push_back(s.pose);
    out.push_back(s.odometry_pose);
  }
  for (const auto& t : w->targets()) out.push_back({t.position_m.x(), t.position_m.y(), 0.0});
  const auto scan = w->latest_laser(0);
  EXPECT_NE(scan, nullptr);
  out.push_back({scan->ranges_m[10], scan->ranges_m[90], 0.0});
  out.push_back({static_cast<double>(w->take_delivered().size()),
                 static_cast<double>(w->radio().total_stats().dropped_total()), 0.0});
  return out;
}

TEST(WorldDeterminism, SameSeedSameTrajectory) {
  const auto a = run(17);
  const auto b = run(17);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x_m, b[i].x_m) << i;
    EXPECT_EQ(a[i].y_m, b[i].y_m) << i;
    EXPECT_EQ(a[i].yaw_rad, b[i].yaw_rad) << i;
  }
  const auto c = run(18);
  bool differs = false;
  for (std::size_t i = 0; i < a.size() && i < c.size(); ++i) {
    differs = differs || a[i].x_m != c[i].x_m;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace centibots::world
