// The radio medium: links, multi-hop routes, partitions, walls, capacity, loss.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <random>

#include "centibots/world/radio_medium.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

RadioConfig small_radio() {
  RadioConfig c;
  c.range_m = 5.0;
  c.cell_size_m = 1.0;
  c.range_loss_per_wall_m = 2.5;
  c.max_walls = 1;
  c.latency_per_hop_s = 0.01;
  return c;
}

/// A 60 m x 4 m corridor, with a wall across it at x = 10.0 .. 10.1 m.
OccupancyGrid corridor(bool with_wall) {
  OccupancyGrid g = test::box_grid(600, 40, 0.1);
  if (with_wall) test::add_wall_x(g, 100, 0, 39);
  return g;
}

RadioFrame frame(NodeId from, std::optional<NodeId> to, std::size_t bytes = 100) {
  return RadioFrame{from, to, 1, std::vector<std::uint8_t>(bytes, 0xab), {}};
}

TEST(WorldRadio, ChainRelaysOverMultipleHops) {
  const WallMap walls(corridor(false));
  RadioMedium radio(walls, small_radio(), 1);
  for (NodeId id = 0; id < 4; ++id) radio.add_node(id, {1.0 + 4.0 * id, 2.0});  // 4 m apart
  radio.add_node(9, {40.0, 2.0});                                               // far away
  radio.update_connectivity(0.0);
  EXPECT_TRUE(radio.linked(0, 1));
  EXPECT_FALSE(radio.linked(0, 2));
  EXPECT_EQ(radio.route_hops(0, 3), 3);
  EXPECT_FALSE(radio.route_hops(0, 9).has_value());

  const SendOutcome out = radio.send(frame(0, 3), 0.0);
  EXPECT_FALSE(out.dropped.has_value());
  EXPECT_TRUE(radio.take_delivered(0.0).empty());  // latency: nothing arrives instantly
  const auto got = radio.take_delivered(1.0);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].receiver, 3U);
  EXPECT_EQ(got[0].hops, 3);
  EXPECT_GE(got[0].delivery_time_s, 3 * small_radio().latency_per_hop_s);
  EXPECT_EQ(radio.stats(1).frames_relayed, 1U);
  EXPECT_EQ(radio.stats(2).frames_relayed, 1U);
  EXPECT_EQ(radio.stats(3).frames_received, 1U);

  EXPECT_EQ(radio.send(frame(0, 9), 1.0).dropped, DropReason::kNoRoute);
  EXPECT_EQ(radio.total_stats().dropped_by(DropReason::kNoRoute), 1U);

  // Killing the middle relay partitions the chain at once.
  radio.set_alive(2, false);
  EXPECT_EQ(radio.send(frame(0, 3), 1.0).dropped, DropReason::kNoRoute);
}

TEST(WorldRadio, BroadcastFloodsTheComponentOrAHopLimit) {
  const WallMap walls(corridor(false));
  RadioMedium radio(walls, small_radio(), 1);
  for (NodeId id = 0; id < 5; ++id) radio.add_node(id, {1.0 + 4.0 * id, 2.0});
  radio.add_node(9, {50.0, 2.0});
  radio.update_connectivity(0.0);
  EXPECT_EQ(radio.send(frame(0, std::nullopt), 0.0).receivers, 4);
  RadioFrame near = frame(0, std::nullopt);
  near.max_hops = 1;
  EXPECT_EQ(radio.send(near, 0.0).receivers, 1);
  const auto got = radio.take_delivered(10.0);
  EXPECT_EQ(got.size(), 5U);
  for (const auto& d : got) EXPECT_NE(d.receiver, 9U);
}

TEST(WorldRadio, WallsShortenOrCutLinks) {
  const WallMap open(corridor(false));
  const WallMap walled(corridor(true));
  RadioMedium a(open, small_radio(), 1);
  RadioMedium b(walled, small_radio(), 1);
  for (RadioMedium* r : {&a, &b}) {
    r->add_node(0, {8.6, 2.0});   // radio cell centre 8.5
    r->add_node(1, {11.5, 2.0});  // radio cell centre 11.5: the wall lies between
    r->add_node(2, {9.5, 2.0});   // same side as node 0, 0.9 m away
    r->update_connectivity(0.0);
  }
  EXPECT_TRUE(a.linked(0, 1));   // 2.9 m < 5 m
  EXPECT_FALSE(b.linked(0, 1));  // 2.9 m > 5 - 2.5 m
  EXPECT_TRUE(b.linked(0, 2));
  RadioConfig strict = small_radio();
  strict.max_walls = 0;
  strict.range_loss_per_wall_m = 0.0;
  RadioMedium c(walled, strict, 1);
  c.add_node(0, {9.5, 2.0});
  c.add_node(1, {10.6, 2.0});  // 1.1 m, but through the wall
  c.update_connectivity(0.0);
  EXPECT_FALSE(c.linked(0, 1));
}

/// Links are exactly the pairs within range, and routes are BFS hop counts (open map).
void expect_links_and_routes_match_brute_force(RadioMedium& radio, const RadioConfig& cfg,
                                               const std::vector<Eigen::Vector2d>& p) {
  const std::size_t n = p.size();
  std::vector<std::vector<int>> adj(n);
  std::size_t link_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool expect = (p[i] - p[j]).norm() <= cfg.range_m;
      ASSERT_EQ(radio.linked(static_cast<NodeId>(i), static_cast<NodeId>(j)), expect);
      if (expect) {
        adj[i].push_back(static_cast<int>(j));
        adj[j].push_back(static_cast<int>(i));
        ++link_count;
      }
    }
  }
  EXPECT_EQ(radio.links().size(), link_count);
  // Every root: more trees than the 64 a rebuild once kept (the cache now holds them all).
  for (std::size_t root = 0; root < n; ++root) {
    std::vector<int> hops(n, -1);
    std::deque<int> q{static_cast<int>(root)};
    hops[root] = 0;
    while (!q.empty()) {
      const int v = q.front();
      q.pop_front();
      for (const int w : adj[static_cast<std::size_t>(v)]) {
        if (hops[static_cast<std::size_t>(w)] < 0) {
          hops[static_cast<std::size_t>(w)] = hops[static_cast<std::size_t>(v)] + 1;
          q.push_back(w);
        }
      }
    }
    for (std::size_t t = 0; t < n; ++t) {
      const auto h = radio.route_hops(static_cast<NodeId>(root), static_cast<NodeId>(t));
      ASSERT_EQ(h.value_or(-1), hops[t]) << root << " -> " << t;
    }
  }
}

RadioConfig open_radio() {
  RadioConfig cfg = small_radio();
  cfg.cell_size_m = 2.0;
  return cfg;
}

TEST(WorldRadio, LinksAndRoutesMatchBruteForceInTheOpen) {
  const WallMap walls(test::box_grid(300, 300, 0.1));  // 30 m x 30 m, no inner walls
  const RadioConfig cfg = open_radio();
  RadioMedium radio(walls, cfg, 1);
  Rng rng(9);
  std::uniform_real_distribution<double> u(0.2, 29.8);
  std::vector<Eigen::Vector2d> p;
  for (NodeId id = 0; id < 150; ++id) {
    p.emplace_back(u(rng), u(rng));
    radio.add_node(id, p.back());
  }
  radio.update_connectivity(0.0);
  expect_links_and_routes_match_brute_force(radio, cfg, p);
}

TEST(WorldRadio, LinksMatchBruteForceWhenFewCellsAreOccupied) {
  // Nodes in small clusters leave most cells in range empty, and clusters near the map's
  // edges and on rows above and below each other: the rebuild skips empty cells, not links.
  const WallMap walls(test::box_grid(400, 300, 0.1));  // 40 m x 30 m
  const RadioConfig cfg = open_radio();
  RadioMedium radio(walls, cfg, 1);
  Rng rng(4);
  std::uniform_real_distribution<double> centre_x(0.5, 39.5);
  std::uniform_real_distribution<double> centre_y(0.5, 29.5);
  std::uniform_real_distribution<double> spread(-0.4, 0.4);
  std::vector<Eigen::Vector2d> p;
  for (int cluster = 0; cluster < 25; ++cluster) {
    const Eigen::Vector2d c(centre_x(rng), centre_y(rng));
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d q(std::clamp(c.x() + spread(rng), 0.2, 39.8),
                              std::clamp(c.y() + spread(rng), 0.2, 29.8));
      radio.add_node(static_cast<NodeId>(p.size()), q);
      p.push_back(q);
    }
  }
  radio.update_connectivity(0.0);
  expect_links_and_routes_match_brute_force(radio, cfg, p);
}

TEST(WorldRadio, ComponentsAreTheConnectedPartsOfTheLinkGraph) {
  // Components are computed per radio cell; they must be exactly the connected parts of
  // the node-level link graph, numbered in order of each part's lowest node, with walls
  // cutting the map into several parts and dead nodes left out.
  OccupancyGrid g = test::box_grid(400, 300, 0.1);  // 40 m x 30 m
  test::add_wall_x(g, 130, 0, 299);                   // a thick wall across the map
  test::add_wall_x(g, 131, 0, 299);
  test::add_wall_x(g, 260, 0, 200);                   // ... and one with a gap
  const WallMap walls(g);
  RadioConfig cfg = small_radio();
  cfg.range_m = 3.0;
  cfg.max_walls = 0;  // walls cut links
  Connectivity graph(walls, cfg);
  Rng rng(6);
  std::uniform_real_distribution<double> ux(0.2, 39.8);
  std::uniform_real_distribution<double> uy(0.2, 29.8);
  for (int round = 0; round < 3; ++round) {
    std::vector<Eigen::Vector2d> p;
    std::vector<std::uint8_t> alive;
    for (int i = 0; i < 300; ++i) {
      p.emplace_back(ux(rng), uy(rng));
      alive.push_back(i % 17 == 3 ? 0 : 1);
    }
    graph.rebuild(p, alive);
    const int n = static_cast<int>(p.size());
    std::vector<int> expect(static_cast<std::size_t>(n), -1);
    int parts = 0;
    for (int s = 0; s < n; ++s) {
      if (!alive[static_cast<std::size_t>(s)] || expect[static_cast<std::size_t>(s)] >= 0) continue;
      std::deque<int> q{s};
      expect[static_cast<std::size_t>(s)] = parts;
      while (!q.empty()) {
        const int v = q.front();
        q.pop_front();
        for (int w = 0; w < n; ++w) {
          if (expect[static_cast<std::size_t>(w)] < 0 && graph.linked(v, w)) {
            expect[static_cast<std::size_t>(w)] = parts;
            q.push_back(w);
          }
        }
      }
      ++parts;
    }
    EXPECT_GE(parts, 2);  // the walls split the team
    EXPECT_EQ(graph.component_count(), parts);
    for (int i = 0; i < n; ++i) ASSERT_EQ(graph.component(i), expect[static_cast<std::size_t>(i)]) << i;
  }
}

TEST(WorldRadio, InReachOfTwoPlacesIsTheLinkOfNodesStandingThere) {
  // The dispatcher's link model asks about places where no node stands: the answer must be
  // the link the graph would have between nodes there, walls and all.
  OccupancyGrid g = test::box_grid(400, 300, 0.1);  // 40 m x 30 m
  test::add_wall_x(g, 130, 0, 220);                   // walls with gaps
  test::add_wall_x(g, 260, 80, 299);
  const WallMap walls(g);
  const RadioConfig cfg = open_radio();  // 5 m, 2.5 m lost per wall
  Connectivity graph(walls, cfg);
  Connectivity places(walls, cfg);
  Rng rng(11);
  std::uniform_real_distribution<double> ux(0.2, 39.8);
  std::uniform_real_distribution<double> uy(0.2, 29.8);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < 200; ++i) p.emplace_back(ux(rng), uy(rng));
  graph.rebuild(p, std::vector<std::uint8_t>(p.size(), 1));
  int linked = 0;
  int cut_by_walls = 0;
  for (int a = 0; a < 200; ++a) {
    for (int b = a + 1; b < 200; ++b) {
      const bool link = graph.linked(a, b);
      ASSERT_EQ(places.in_reach(p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)]), link) << a << " " << b;
      ASSERT_EQ(places.in_reach(p[static_cast<std::size_t>(b)], p[static_cast<std::size_t>(a)]), link);
      linked += link ? 1 : 0;
      cut_by_walls += !link && (p[static_cast<std::size_t>(a)] - p[static_cast<std::size_t>(b)]).norm() <= cfg.range_m ? 1 : 0;
    }
  }
  EXPECT_GT(linked, 0);
  EXPECT_GT(cut_by_walls, 0);  // the walls did cut some links in range
}

TEST(WorldRadio, AFloodSaturatesTheChannelAndDrops) {
  const WallMap walls(corridor(false));
  RadioConfig cfg = small_radio();
  cfg.capacity_bytes_per_s = 10000.0;
  cfg.max_queue_delay_s = 0.5;
  RadioMedium radio(walls, cfg, 1);
  radio.add_node(0, {1.0, 2.0});
  radio.add_node(1, {3.0, 2.0});
  radio.add_node(5, {40.0, 2.0});  // another collision domain
  radio.add_node(6, {42.0, 2.0});
  radio.update_connectivity(0.0);
  int accepted = 0;
  int full = 0;
  for (int k = 0; k < 100; ++k) {
    const SendOutcome o = radio.send(frame(0, 1, 1000), 0.0);
    if (!o.dropped) ++accepted;
    if (o.dropped == DropReason::kChannelFull) ++full;
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(full, 0);
  EXPECT_EQ(accepted + full, 100);
  // The other domain is not affected by the flood.
  EXPECT_FALSE(radio.send(frame(5, 6, 1000), 0.0).dropped.has_value());
  const auto got = radio.take_delivered(5.0);
  EXPECT_EQ(static_cast<int>(got.size()), accepted + 1);
  for (std::size_t i = 1; i < got.size(); ++i) {
    EXPECT_GE(got[i].delivery_time_s, got[i - 1].delivery_time_s);
  }
  // Once the queue has drained the channel accepts again.
  EXPECT_FALSE(radio.send(frame(0, 1, 1000), 5.0).dropped.has_value());
  EXPECT_EQ(radio.stats(0).dropped_by(DropReason::kChannelFull), static_cast<std::uint64_t>(full));
}

TEST(WorldRadio, PerHopLossCompoundsOverHops) {
  const WallMap walls(corridor(false));
  RadioConfig cfg = small_radio();
  cfg.loss_probability_per_hop = 0.3;
  cfg.capacity_bytes_per_s = 1e9;
  RadioMedium radio(walls, cfg, 1);
  for (NodeId id = 0; id < 4; ++id) radio.add_node(id, {1.0 + 4.0 * id, 2.0});
  radio.update_connectivity(0.0);
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    radio.send(frame(0, 1, 10), 0.0);
    radio.send(frame(0, 3, 10), 0.0);
  }
  int one_hop = 0;
  int three_hops = 0;
  for (const auto& d : radio.take_delivered(100.0)) (d.receiver == 1 ? one_hop : three_hops)++;
  EXPECT_NEAR(one_hop / static_cast<double>(n), 0.7, 0.03);
  EXPECT_NEAR(three_hops / static_cast<double>(n), 0.343, 0.03);
  EXPECT_EQ(radio.stats(0).dropped_by(DropReason::kLoss),
            static_cast<std::uint64_t>(2 * n - one_hop - three_hops));
}

TEST(WorldRadio, BaseStationAtTheCommandCenter) {
  WorldConfig c = test::quiet_config();
  c.command_center_x_m = 2.0;
  c.command_center_y_m = 2.0;
  c.base_stations = {{500, 0.0, 0.0}, {501, 0.5, 0.0}};
  auto w = test::make_world(test::box_grid(1000, 100), c);
  ASSERT_TRUE(w->add_robot(1, amigobot(), {5.0, 2.0, 0.0}));
  ASSERT_TRUE(w->add_robot(2, amigobot(), {45.0, 2.0, 0.0}));
  w->step();
  EXPECT_TRUE(w->radio().linked(1, 500));
  EXPECT_TRUE(w->radio().linked(500, 501));
  EXPECT_FALSE(w->send(frame(1, 500)).dropped.has_value());
  EXPECT_EQ(w->send(frame(2, 501)).dropped, DropReason::kNoRoute);
  w->step();
  const auto got = w->take_delivered();
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].receiver, 500U);
  EXPECT_EQ(w->add_robot(500, amigobot(), {8.0, 2.0, 0.0}).error().kind,
            WorldError::Kind::kDuplicateId);
}

}  // namespace
}  // namespace centibots::world
