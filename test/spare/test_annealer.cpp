// Annealing: below random, no worse than greedy, reproducible, stoppable.
#include <gtest/gtest.h>

#include "centibots/spare/planner.hpp"
#include "test_helpers.hpp"

namespace centibots::spare {
namespace {

class Annealer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto p = Planner::create(test::office(4, 40.0, 26.0), SpareConfig{});
    ASSERT_TRUE(p) << p.error().message;
    planner_ = new Planner(std::move(p).value());
  }
  static void TearDownTestSuite() {
    delete planner_;
    planner_ = nullptr;
  }
  static PlaceRequest request(const std::string& mission) {
    PlaceRequest r;
    r.mission = mission;
    r.robots = 30;
    const TopoGraph& g = planner_->graph();
    r.command_center_m = g.vertex(0).position_m;
    r.ooi_m = g.vertex(g.vertex_count() - 1).position_m;
    return r;
  }
  static Planner* planner_;
};
Planner* Annealer::planner_ = nullptr;

TEST_F(Annealer, BelowRandomAndNoWorseThanGreedy) {
  for (const char* mission : {"search", "protect"}) {
    for (std::uint64_t seed : {1U, 2U, 3U}) {
      PlaceRequest r = request(mission);
      r.seed = seed;
      auto p = planner_->place(r);
      ASSERT_TRUE(p) << p.error().message;
      EXPECT_LT(p->cost, p->random_cost) << mission << " seed " << seed;
      EXPECT_LE(p->cost, p->greedy_cost) << mission << " seed " << seed;
    }
  }
}

// The guarantee comes from the polished greedy allocation competing at the end, so it holds
// for any seed, robot count and schedule, also a very short one.
TEST_F(Annealer, NeverWorseThanGreedyAcrossInstances) {
  for (const char* mission : {"search", "protect"}) {
    for (const int robots : {3, 12, 45}) {
      PlaceRequest r = request(mission);
      r.robots = robots;
      auto model = planner_->model_for(r);
      ASSERT_TRUE(model) << model.error().message;
      const double greedy = greedy_baseline(**model).cost;
      for (const int steps : {2, 60}) {
        AnnealOptions o = planner_->config().annealing;
        o.cooling_steps = steps;
        o.min_moves = 0;
        for (std::uint64_t seed : {11U, 12U}) {
          auto res = anneal(**model, o, seed);
          ASSERT_TRUE(res);
          EXPECT_LE(res->cost, greedy + 1e-9) << mission << " robots " << robots << " steps " << steps;
        }
      }
    }
  }
}

TEST_F(Annealer, GreedyStartIsNeverWorseThanGreedy) {
  PlaceRequest r = request("search");
  auto model = planner_->model_for(r);
  ASSERT_TRUE(model);
  AnnealOptions o = planner_->config().annealing;
  o.greedy_start = true;
  o.greedy_guard = false;
  auto res = anneal(**model, o, 5);
  ASSERT_TRUE(res);
  EXPECT_LE(res->cost, greedy_baseline(**model).cost + 1e-9);
}

TEST_F(Annealer, SameSeedSamePlacement) {
  PlaceRequest r = request("search");
  r.seed = 42;
  auto a = planner_->place(r);
  auto b = planner_->place(r);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->vertices, b->vertices);
  EXPECT_DOUBLE_EQ(a->cost, b->cost);
  // Also with the guard off (the placement is then the annealer's own).
  PlaceRequest q = request("search");
  q.seed = 42;
  auto model = planner_->model_for(q);
  ASSERT_TRUE(model);
  AnnealOptions o = planner_->config().annealing;
  o.greedy_guard = false;
  EXPECT_EQ(anneal(**model, o, 42)->placements, anneal(**model, o, 42)->placements);
  r.seed = 43;
  auto c = planner_->place(r);
  ASSERT_TRUE(c);
  EXPECT_NE(a->vertices, c->vertices);
}

TEST_F(Annealer, ReportedCostIsTheFullCost) {
  PlaceRequest r = request("protect");
  MissionFacts mf;
  auto model = planner_->model_for(r, &mf);
  ASSERT_TRUE(model);
  auto res = anneal(**model, planner_->config().annealing, 7);
  ASSERT_TRUE(res);
  EXPECT_NEAR(res->cost, (*model)->total(res->alloc), 1e-6);
  EXPECT_EQ(static_cast<int>(res->placements.size()),
            static_cast<int>(std::count(res->alloc.begin(), res->alloc.end(), 1)));
}

TEST_F(Annealer, BackboneJoinsOoiAndCommandCentre) {
  auto p = planner_->place(request("protect"));
  ASSERT_TRUE(p);
  ASSERT_FALSE(p->backbone.empty());
  EXPECT_EQ(p->backbone.front(), *p->ooi_vertex);
  for (std::size_t i = 0; i + 1 < p->backbone.size(); ++i) {
    const double d = planner_->distance_m(p->backbone[i], p->backbone[i + 1]);
    EXPECT_GT(d, 0.0);
  }
}

TEST_F(Annealer, CancelAndDeadline) {
  PlaceRequest r = request("search");
  r.stop.cancel = [] { return true; };
  auto cancelled = planner_->place(r);
  ASSERT_FALSE(cancelled);
  EXPECT_EQ(cancelled.error().kind, SpareError::Kind::kCancelled);
  r.stop.cancel = nullptr;
  r.stop.deadline = std::chrono::steady_clock::now();
  auto late = planner_->place(r);
  ASSERT_TRUE(late);
  EXPECT_TRUE(late->deadline_reached);
  EXPECT_FALSE(late->vertices.empty());
}

TEST_F(Annealer, BadRequestsAreTypedErrors) {
  PlaceRequest r = request("protect");
  r.ooi_m.reset();
  auto no_ooi = planner_->place(r);
  ASSERT_FALSE(no_ooi);
  EXPECT_EQ(no_ooi.error().kind, SpareError::Kind::kBadRequest);
  r = request("dance");
  auto unknown = planner_->place(r);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("dance"), std::string::npos);
}

}  // namespace
}  // namespace centibots::spare
