// WorldRadioHub: the twin's radios over the world's medium. A broadcast floods the mesh; a
// broadcast to the neighbours (kNeighbours) reaches only the robots in direct range.
#include <gtest/gtest.h>

#include <set>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/twin/world_radio.hpp"
#include "centibots/world/robot_type.hpp"

namespace centibots::twin {
namespace {

/// A 40 m by 2 m corridor, no walls inside; robots 4 m apart with a 5 m radio range.
std::unique_ptr<world::World> corridor_world() {
  OccupancyGrid g(400, 20, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  for (int x = 0; x < 400; ++x) {
    g.set({x, 0}, OccupancyGrid::kOccupied);
    g.set({x, 19}, OccupancyGrid::kOccupied);
  }
  world::WorldConfig c;
  c.ooi.enabled = false;
  c.radio.range_m = 5.0;
  c.radio.cell_size_m = 2.0;
  c.command_center_x_m = 38.0;  // the base station at the far end, out of their range
  c.command_center_y_m = 1.0;
  auto w = world::World::create({std::move(g), std::move(c), 1});
  if (!w) throw std::runtime_error(w.error().message);
  return std::move(w).value();
}

TEST(WorldRadioHub, ANeighbourBroadcastIsRelayedByNobody) {
  auto w = corridor_world();
  for (int id = 0; id < 4; ++id) ASSERT_TRUE(w->add_robot(id, world::amigobot(), {2.0 + 4.0 * id, 1.0, 0.0}));
  w->step_for(2.0);  // the connectivity graph is built
  WorldRadioHub hub(*w, w->config().base_stations.front().id);
  std::vector<std::unique_ptr<radio::Transport>> radios;
  std::map<int, std::set<std::uint32_t>> heard;  // robot -> sequence numbers
  for (int id = 0; id < 4; ++id) {
    radios.push_back(hub.attach(id));
    radios.back()->set_receiver([&heard, id](const radio::Frame& f) { heard[id].insert(f.sequence_number); });
  }
  radio::Frame flood;
  flood.source = 0;
  flood.destination = radio::kBroadcast;
  flood.sequence_number = 1;
  radio::Frame near = flood;
  near.destination = radio::kNeighbours;
  near.sequence_number = 2;
  ASSERT_TRUE(radios[0]->transmit(flood));
  ASSERT_TRUE(radios[0]->transmit(near));
  w->step_for(2.0);
  hub.pump();
  EXPECT_EQ(heard[1], (std::set<std::uint32_t>{1, 2}));  // 4 m away: both
  EXPECT_EQ(heard[2], (std::set<std::uint32_t>{1}));     // two hops: the flood only
  EXPECT_EQ(heard[3], (std::set<std::uint32_t>{1}));
  EXPECT_TRUE(heard[0].empty());  // not to itself
}

}  // namespace
}  // namespace centibots::twin
