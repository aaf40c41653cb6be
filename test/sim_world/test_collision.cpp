// Robots never overlap walls or (with congestion) each other.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "centibots/world/spatial_hash.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

TEST(WorldCollision, DiscAgainstWallsMatchesBruteForce) {
  OccupancyGrid g = test::box_grid(120, 90);
  test::add_wall_x(g, 60, 0, 50);
  g.set({30, 30}, OccupancyGrid::kOccupied);
  g.set({31, 70}, OccupancyGrid::kUnknown);  // unknown blocks too
  const WallMap walls(g);
  Rng rng(5);
  std::uniform_real_distribution<double> ux(-0.2, 6.2);
  std::uniform_real_distribution<double> uy(-0.2, 4.7);
  std::uniform_real_distribution<double> ur(0.02, 0.4);
  int overlaps = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const double r = ur(rng);
    const bool fast = walls.disc_overlaps_wall(p, r);
    ASSERT_EQ(fast, test::disc_hits_any_cell(g, p, r)) << p.transpose() << " r=" << r;
    overlaps += fast ? 1 : 0;
  }
  EXPECT_GT(overlaps, 0);
  EXPECT_LT(overlaps, 20000);
}

TEST(WorldCollision, SpatialHashQueryIsASupersetOfTheNeighbours) {
  SpatialHash hash({0.0, 0.0}, {10.0, 10.0}, 0.5);
  Rng rng(3);
  std::uniform_real_distribution<double> u(-1.0, 11.0);  // some outside the map
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 300; ++i) {
    pts.emplace_back(u(rng), u(rng));
    hash.insert(i, pts.back());
  }
  for (int i = 0; i < 300; i += 3) {  // move a third, remove a few
    pts[static_cast<std::size_t>(i)] = {u(rng), u(rng)};
    hash.move(i, pts[static_cast<std::size_t>(i)]);
  }
  hash.remove(299);
  for (int q = 0; q < 100; ++q) {
    const Eigen::Vector2d p(u(rng), u(rng));
    std::vector<int> seen;
    hash.for_each_near(p, 0.7, [&](int item) { seen.push_back(item); });
    for (int i = 0; i < 299; ++i) {
      if ((pts[static_cast<std::size_t>(i)] - p).norm() <= 0.7) {
        EXPECT_NE(std::find(seen.begin(), seen.end(), i), seen.end());
      }
    }
    EXPECT_EQ(std::find(seen.begin(), seen.end(), 299), seen.end());
  }
}

TEST(WorldCollision, SpatialHashFindNearIsTheFirstNeighbourInQueryOrder) {
  // find_near is the collision check's query: it must return the first item for which the
  // predicate holds, in for_each_near's order (which robot a bump reports depends on it),
  // and -1 exactly when no item within the radius satisfies it (brute force over all).
  SpatialHash hash({-2.0, 1.0}, {7.3, 5.9}, 0.5);  // bucket edges off the integers
  Rng rng(8);
  std::uniform_real_distribution<double> ux(-3.0, 6.0);  // some outside the map
  std::uniform_real_distribution<double> uy(0.0, 8.0);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 400; ++i) {
    pts.emplace_back(ux(rng), uy(rng));
    hash.insert(i, pts.back());
  }
  for (int i = 0; i < 400; i += 4) {
    pts[static_cast<std::size_t>(i)] = {ux(rng), uy(rng)};
    hash.move(i, pts[static_cast<std::size_t>(i)]);
  }
  int found = 0;
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const double r = 0.05 + 0.5 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    const auto within = [&](int i) { return (pts[static_cast<std::size_t>(i)] - p).norm() < r; };
    const auto odd_within = [&](int i) { return i % 2 == 1 && within(i); };
    for (const auto& pred : {std::function<bool(int)>(within), std::function<bool(int)>(odd_within)}) {
      int first = -1;
      hash.for_each_near(p, r, [&](int i) {
        if (first < 0 && pred(i)) first = i;
      });
      ASSERT_EQ(hash.find_near(p, r, pred), first);
      bool any = false;
      for (int i = 0; i < 400; ++i) any = any || pred(i);
      ASSERT_EQ(first >= 0, any) << p.transpose() << " r=" << r;
      found += any ? 1 : 0;
    }
  }
  EXPECT_GT(found, 100);
  EXPECT_LT(found, 4000);
}

/// Two crowds cross a room through a doorway, driving at each other.
struct Crowd {
  std::unique_ptr<World> world;
  std::vector<double> radius;
};

Crowd make_crowd(bool congestion) {
  OccupancyGrid g = test::box_grid(160, 100);  // 8 m x 5 m
  test::add_wall_x(g, 80, 0, 40);              // a wall with a 1 m door at y in [2.05, 3.05]
  test::add_wall_x(g, 80, 61, 99);
  WorldConfig c = test::quiet_config();
  c.congestion = congestion;
  Crowd crowd{test::make_world(g, c), {}};
  Rng rng(11);
  for (RobotId id = 0; id < 40; ++id) {
    const RobotTypeConfig type = id % 5 == 0 ? pioneer2() : amigobot();
    const Eigen::Vector2d side =
        id % 2 == 0 ? Eigen::Vector2d(1.5, 2.5) : Eigen::Vector2d(6.5, 2.5);
    const auto pose = crowd.world->sample_free_pose(type.radius_m, rng, side, 1.4);
    EXPECT_TRUE(pose);
    EXPECT_TRUE(crowd.world->add_robot(id, type, *pose));
    crowd.radius.push_back(type.radius_m);
    const Eigen::Vector2d goal =
        id % 2 == 0 ? Eigen::Vector2d(6.5, 2.5) : Eigen::Vector2d(1.5, 2.5);
    crowd.world->set_waypoints(id, {{4.0, 2.55}, goal});
  }
  return crowd;
}

TEST(WorldCollision, CrowdDrivingAtEachOtherNeverOverlaps) {
  Crowd crowd = make_crowd(true);
  World& w = *crowd.world;
  int bumps = 0;
  for (int k = 0; k < 400; ++k) {
    w.step();
    ASSERT_TRUE(test::no_robot_overlap(w, crowd.radius)) << "tick " << k;
    for (const auto& s : w.snapshot().robots) {
      ASSERT_FALSE(
          test::disc_hits_any_cell(w.walls().grid(), s.pose.position(), crowd.radius[s.id] - 1e-9))
          << "robot " << s.id << " tick " << k;
      bumps += s.bumped_robot ? 1 : 0;
    }
  }
  EXPECT_GT(bumps, 0);  // they did meet: the jam is real
}

TEST(WorldCollision, TransparentRobotsPassThroughEachOtherButNotWalls) {
  Crowd crowd = make_crowd(false);
  World& w = *crowd.world;
  bool overlapped = false;
  for (int k = 0; k < 400; ++k) {
    w.step();
    overlapped = overlapped || !test::no_robot_overlap(w, crowd.radius);
    for (const auto& s : w.snapshot().robots) {
      ASSERT_FALSE(
          test::disc_hits_any_cell(w.walls().grid(), s.pose.position(), crowd.radius[s.id] - 1e-9));
      ASSERT_FALSE(s.bumped_robot.has_value());
    }
  }
  EXPECT_TRUE(overlapped);
}

TEST(WorldCollision, AddRobotRejectsOverlaps) {
  auto w = test::make_world(test::box_grid(100, 100));
  ASSERT_TRUE(w->add_robot(1, amigobot(), {2.0, 2.0, 0.0}));
  const auto on_robot = w->add_robot(2, amigobot(), {2.1, 2.0, 0.0});
  ASSERT_FALSE(on_robot);
  EXPECT_EQ(on_robot.error().kind, WorldError::Kind::kBadPose);
  const auto on_wall = w->add_robot(3, amigobot(), {0.1, 2.0, 0.0});
  ASSERT_FALSE(on_wall);
  EXPECT_EQ(on_wall.error().kind, WorldError::Kind::kBadPose);
  EXPECT_EQ(w->add_robot(1, amigobot(), {3.0, 3.0, 0.0}).error().kind,
            WorldError::Kind::kDuplicateId);
}

TEST(WorldCollision, SmallAndLargeRobotIdsAreFoundAndTakenOnce) {
  // Ids below 2^16 are looked up in an array, larger ones in a map: both must find their
  // robot, reject a second robot with the same id and know nothing of ids never added.
  auto w = test::make_world(test::box_grid(200, 100));
  const std::vector<RobotId> ids{0, 7, 65535, 65536, 4000000000u};
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Pose2d pose{1.0 + 1.5 * static_cast<double>(k), 2.0, 0.0};
    ASSERT_TRUE(w->add_robot(ids[k], amigobot(), pose)) << ids[k];
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto s = w->robot(ids[k]);
    ASSERT_TRUE(s) << ids[k];
    EXPECT_EQ(s->id, ids[k]);
    EXPECT_DOUBLE_EQ(s->pose.x_m, 1.0 + 1.5 * static_cast<double>(k));
    EXPECT_EQ(w->add_robot(ids[k], amigobot(), {4.0, 4.0, 0.0}).error().kind,
              WorldError::Kind::kDuplicateId);
    EXPECT_TRUE(w->set_velocity(ids[k], {0.1, 0.0}));
  }
  for (const RobotId unknown : {1u, 6u, 65534u, 65537u, 4000000001u}) {
    EXPECT_FALSE(w->robot(unknown)) << unknown;
    EXPECT_FALSE(w->set_velocity(unknown, {0.1, 0.0})) << unknown;
  }
  EXPECT_EQ(w->robot_ids(), ids);
}

TEST(WorldCollision, DrivingIntoAWallStopsAtTheWallWithTheBumper) {
  auto w = test::make_world(test::box_grid(100, 100));
  ASSERT_TRUE(w->add_robot(1, amigobot(), {2.5, 2.5, 0.0}));
  w->set_velocity(1, {0.75, 0.0});
  w->step_for(10.0);
  const auto s = *w->robot(1);
  EXPECT_TRUE(s.bumped);
  EXPECT_TRUE(s.bumped_wall);
  // Stopped against the east wall (inner face at x = 4.95), within the bisection tolerance.
  EXPECT_LE(s.pose.x_m + amigobot().radius_m, 4.95 + 1e-9);
  EXPECT_GT(s.pose.x_m + amigobot().radius_m, 4.95 - 0.01);
}

}  // namespace
}  // namespace centibots::world
