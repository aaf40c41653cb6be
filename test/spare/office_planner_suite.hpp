#pragma once
// A gtest suite that shares one SPARE planner among its tests (building the TG is the slow
// part): the generated office with seed 4, 40 x 26 m. The annealer's and the descents' tests
// derive from it.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "centibots/spare/planner.hpp"
#include "test_helpers.hpp"

namespace centibots::spare::test {

class OfficePlannerSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto p = Planner::create(office(4, 40.0, 26.0), SpareConfig{});
    ASSERT_TRUE(p) << p.error().message;
    planner_ = new Planner(std::move(p).value());
  }
  static void TearDownTestSuite() {
    delete planner_;
    planner_ = nullptr;
  }
  /// A request for `mission` with 30 robots, the command center at the first vertex and the
  /// OOI at the last.
  static PlaceRequest request(const std::string& mission) {
    PlaceRequest r;
    r.mission = mission;
    r.robots = 30;
    const TopoGraph& g = planner_->graph();
    r.command_center_m = g.vertex(0).position_m;
    r.ooi_m = g.vertex(g.vertex_count() - 1).position_m;
    return r;
  }
  /// The cost model of request(mission) for `robots` robots (a failed request fails the test).
  static std::shared_ptr<const CostModel> model_of(const std::string& mission, int robots) {
    PlaceRequest r = request(mission);
    r.robots = robots;
    auto model = planner_->model_for(r);
    EXPECT_TRUE(model) << mission;
    return model ? *model : nullptr;
  }
  static inline Planner* planner_ = nullptr;
};

}  // namespace centibots::spare::test
