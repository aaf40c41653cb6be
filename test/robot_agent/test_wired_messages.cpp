// The wired (infrastructure) messages between commander, dispatchers and services as JSON:
// what goes out comes back, and a field an older sender does not write has its default.
#include <gtest/gtest.h>

#include "centibots/twin/wired_messages.hpp"

namespace centibots::twin {
namespace {

dispatch::Job job(dispatch::JobId id, double x_m, double y_m) {
  dispatch::Job j;
  j.id = id;
  j.position_m = {x_m, y_m};
  j.team = 2;
  return j;
}

TEST(WiredMessages, ATeamJobListKeepsItsJobsAndItsExpectedRobots) {
  const TeamJobList sent{2, {job(7, 1.5, -2.0), job(9, 10.0, 4.25)}, 34};
  const TeamJobList back = nlohmann::json(sent).get<TeamJobList>();
  EXPECT_EQ(back.team, 2U);
  EXPECT_EQ(back.robots, 34U);
  ASSERT_EQ(back.jobs.size(), 2U);
  EXPECT_EQ(back.jobs[1].id, 9U);
  EXPECT_DOUBLE_EQ(back.jobs[1].position_m.y_m, 4.25);
}

TEST(WiredMessages, ATeamJobListWithoutACountExpectsNobodyInParticular) {
  nlohmann::json j = TeamJobList{1, {job(3, 0.0, 0.0)}, 5};
  j.erase("robots");
  EXPECT_EQ(j.get<TeamJobList>().robots, 0U);
}

}  // namespace
}  // namespace centibots::twin
