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
  EXPECT_FALSE(j.get<TeamJobList>().robots.has_value());
  // Not known: not written, so the reader sees what an older sender's message gives it.
  const nlohmann::json unknown = TeamJobList{1, {job(3, 0.0, 0.0)}, std::nullopt};
  EXPECT_FALSE(unknown.contains("robots"));
  EXPECT_FALSE(unknown.get<TeamJobList>().robots.has_value());
  // A count of none (no robot prefers the team) is a count, over the radio's msgpack too.
  const auto zero = nlohmann::json::from_msgpack(nlohmann::json::to_msgpack(TeamJobList{1, {}, 0})).get<TeamJobList>();
  EXPECT_EQ(zero.robots, std::optional<std::uint32_t>{0});
}

TEST(WiredMessages, ATeamJobListWithAGarbageCountIsMalformedAndSaysWhy) {
  // A type_error like nlohmann's own, so the radio drops the frame as malformed (Radio::
  // receive) and logs the message; get<std::uint32_t> alone took -3 for 4294967293.
  for (const char* bad : {"-3", "2.5", "\"many\"", "null", "4294967296", "[1]"}) {
    nlohmann::json j = TeamJobList{1, {job(3, 0.0, 0.0)}, 5};
    j["robots"] = nlohmann::json::parse(bad);
    try {
      (void)j.get<TeamJobList>();
      ADD_FAILURE() << bad << " was accepted";
    } catch (const nlohmann::json::type_error& e) {
      EXPECT_NE(std::string(e.what()).find("TeamJobList.robots"), std::string::npos) << e.what();
    }
  }
  nlohmann::json top = TeamJobList{1, {}, 5};
  top["robots"] = 4294967295U;
  EXPECT_EQ(top.get<TeamJobList>().robots, std::optional<std::uint32_t>{4294967295U});
  top["robots"] = 7;  // a signed JSON integer, as json(int) makes it
  EXPECT_EQ(top.get<TeamJobList>().robots, std::optional<std::uint32_t>{7});
}

}  // namespace
}  // namespace centibots::twin
