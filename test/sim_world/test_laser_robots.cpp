// The laser sees other robots: beams stop at the nearest of a wall or another robot's disc.
// Checked against brute force (every beam against every disc, no angular culling, no hash).
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "centibots/world/sensors.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Brute force: where the ray from o along angle a first touches the disc (closest-approach
/// form, independent of the library's quadratic), 0 from inside, +inf when it misses.
double brute_disc(const Eigen::Vector2d& o, double a, const LaserDisc& d) {
  const Eigen::Vector2d dir(std::cos(a), std::sin(a));
  const Eigen::Vector2d to = d.center_m - o;
  if (to.norm() <= d.radius_m) return 0.0;
  const double along = to.dot(dir);
  const double miss2 = to.squaredNorm() - along * along;
  if (along <= 0.0 || miss2 > d.radius_m * d.radius_m) return kInf;
  return along - std::sqrt(d.radius_m * d.radius_m - miss2);
}

/// The whole scan by brute force: walls (WallMap::cast_ray, itself checked against brute
/// force in test_raycast) and every disc for every beam.
std::vector<double> brute_scan(const WallMap& walls, const LaserScan& scan,
                               const std::vector<LaserDisc>& discs) {
  std::vector<double> out;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = scan.pose.yaw_rad + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    double r = walls.cast_ray(scan.pose.position(), a, scan.max_range_m);
    for (const auto& d : discs) r = std::min(r, brute_disc(scan.pose.position(), a, d));
    out.push_back(std::min(r, scan.max_range_m));
  }
  return out;
}

OccupancyGrid sparse_grid(Rng& rng) {
  OccupancyGrid g = test::box_grid(120, 100, 0.1);  // 12 m x 10 m
  std::bernoulli_distribution wall(0.01);
  for (std::size_t i = 0; i < g.cell_count(); ++i) {
    if (wall(rng)) g.data()[i] = OccupancyGrid::kOccupied;
  }
  return g;
}

TEST(WorldLaserRobots, SimulateLaserMatchesBruteForceWithDiscs) {
  Rng rng(3);
  std::uniform_real_distribution<double> ux(0.5, 11.5);
  std::uniform_real_distribution<double> uy(0.5, 9.5);
  std::uniform_real_distribution<double> ua(-M_PI, M_PI);
  std::uniform_real_distribution<double> ur(0.05, 0.4);
  int disc_hits = 0;
  for (int map = 0; map < 3; ++map) {
    const OccupancyGrid g = sparse_grid(rng);
    const WallMap walls(g);
    // Full circles, partial fans of both parities, a single beam.
    for (const auto& [beams, fov] : std::vector<std::pair<int, double>>{
             {360, 2.0 * M_PI}, {181, M_PI}, {90, 1.5}, {7, 5.5}, {1, M_PI}}) {
      for (int k = 0; k < 40; ++k) {
        LaserConfig c;
        c.enabled = true;
        c.beam_count = beams;
        c.fov_rad = fov;
        c.max_range_m = 6.0;
        c.range_noise_sigma_m = 0.0;
        const Pose2d pose{ux(rng), uy(rng), ua(rng)};
        if (walls.blocked_at(pose.position())) continue;
        std::vector<LaserDisc> discs;
        for (int j = 0; j < 25; ++j) {
          LaserDisc d{{ux(rng), uy(rng)}, ur(rng)};
          if ((d.center_m - pose.position()).norm() > d.radius_m) discs.push_back(d);
        }
        const LaserScan scan = simulate_laser(walls, pose, c, rng, 0.0, discs);
        const auto expect = brute_scan(walls, scan, discs);
        const auto walls_only = brute_scan(walls, scan, {});
        ASSERT_EQ(scan.ranges_m.size(), expect.size());
        for (std::size_t i = 0; i < expect.size(); ++i) {
          EXPECT_NEAR(scan.ranges_m[i], expect[i], 1e-5) << "beams " << beams << " beam " << i;
          disc_hits += expect[i] < walls_only[i] ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(disc_hits, 0);  // the discs did shadow walls
}

TEST(WorldLaserRobots, RayDiscEdgeCases) {
  const LaserDisc d{{2.0, 0.0}, 0.5};
  EXPECT_NEAR(ray_disc({0.0, 0.0}, {1.0, 0.0}, d), 1.5, 1e-12);
  EXPECT_EQ(ray_disc({0.0, 0.0}, {-1.0, 0.0}, d), kInf);  // behind
  EXPECT_EQ(ray_disc({0.0, 0.6}, {1.0, 0.0}, d), kInf);   // passes beside
  EXPECT_EQ(ray_disc({2.1, 0.0}, {1.0, 0.0}, d), 0.0);    // from inside
}

/// A world with one laser robot among many others: its scans equal brute force over every
/// robot in the snapshot (so the spatial-hash query missed no one in range).
TEST(WorldLaserRobots, WorldScansSeeEveryRobotInRange) {
  for (const bool congestion : {true, false}) {
    WorldConfig cfg = test::quiet_config();
    cfg.congestion = congestion;
    auto w = test::make_world(test::box_grid(400, 300, 0.05), cfg);  // 20 m x 15 m
    RobotTypeConfig mapper = pioneer2();
    mapper.laser.range_noise_sigma_m = 0.0;
    mapper.laser.beam_count = 360;
    mapper.laser.fov_rad = 2.0 * M_PI;
    mapper.laser.rate_hz = 10.0;  // a scan every tick at 10 Hz physics
    ASSERT_TRUE(w->add_robot(0, mapper, {10.0, 7.5, 0.3}));
    Rng rng(9);
    std::vector<double> radius{mapper.radius_m};
    for (RobotId id = 1; id <= 80; ++id) {
      auto p = w->sample_free_pose(amigobot().radius_m, rng);
      ASSERT_TRUE(p.has_value());
      ASSERT_TRUE(w->add_robot(id, amigobot(), *p));
      radius.push_back(amigobot().radius_m);
      w->set_velocity(id, {0.3, 0.2 * (id % 3)});
    }
    w->set_velocity(0, {0.2, 0.1});
    int robot_hits = 0;
    for (int tick = 0; tick < 20; ++tick) {
      w->step();
      const LaserScan* scan = w->latest_laser(0);
      ASSERT_NE(scan, nullptr);
      ASSERT_EQ(scan->stamp_s, w->time_s());
      std::vector<LaserDisc> discs;
      if (congestion) {
        for (const auto& r : w->snapshot().robots) {
          if (r.id != 0) discs.push_back({r.pose.position(), radius[r.id]});
        }
      }
      const auto expect = brute_scan(w->walls(), *scan, discs);
      const auto walls_only = brute_scan(w->walls(), *scan, {});
      for (std::size_t i = 0; i < expect.size(); ++i) {
        EXPECT_NEAR(scan->ranges_m[i], expect[i], 1e-5) << "tick " << tick << " beam " << i;
        robot_hits += expect[i] < walls_only[i] ? 1 : 0;
      }
    }
    // With congestion the team is solid and shadows the walls; without, it is transparent.
    if (congestion) {
      EXPECT_GT(robot_hits, 0);
    } else {
      EXPECT_EQ(robot_hits, 0);
    }
  }
}

}  // namespace
}  // namespace centibots::world
