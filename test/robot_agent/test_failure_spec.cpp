// mission.failures (issue 7): every bad field is reported with its key path; good specs read
// into the typed struct; victims are chosen reproducibly, the same for twin and processes.
#include <gtest/gtest.h>

#include "centibots/twin/failure_spec.hpp"
#include "centibots/twin/commander.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/twin/twin.hpp"

namespace centibots::twin {
namespace {

/// The errors of reading `yaml` (a whole document with a mission section).
ConfigErrors errors_of(const std::string& yaml) {
  ConfigErrors errors;
  read_mission_config(YAML::Load(yaml), errors);
  return errors;
}

/// True when one error names exactly `path` and its message contains `words`.
bool has_error(const ConfigErrors& errors, const std::string& path, const std::string& words = "") {
  for (const auto& e : errors.all())
    if (e.path == path && e.message.find(words) != std::string::npos) return true;
  return false;
}

std::string failures(const std::string& items) { return "mission:\n  failures:\n" + items; }

TEST(FailureSpec, ReadsEveryKind) {
  ConfigErrors errors;
  const auto c = read_mission_config(YAML::Load(failures(
                                         "    - {at_s: 120, kill: {role: robot_agent, fraction: 0.2, seed: 3}}\n"
                                         "    - {at_s: 200, kill: {role: dispatcher, id: 1}}\n"
                                         "    - {at_s: 60, drain_battery: {ids: [4, 5], to: 0.1}}\n"
                                         "    - {at_s: 90, radio_blackout: {x_m: 10, y_m: 5, radius_m: 4, for_s: 30}}\n")),
                                     errors);
  ASSERT_TRUE(errors.empty()) << errors.to_string();
  ASSERT_EQ(c.failures.size(), 4U);
  EXPECT_EQ(c.failures[0].at_s, 120.0);
  ASSERT_TRUE(c.failures[0].kill.has_value());
  EXPECT_EQ(c.failures[0].kill->role, "robot_agent");
  EXPECT_EQ(c.failures[0].kill->victims.fraction, 0.2);
  EXPECT_EQ(c.failures[0].kill->victims.seed, 3U);
  ASSERT_TRUE(c.failures[1].kill.has_value());
  EXPECT_EQ(c.failures[1].kill->victims.ids, std::vector<int>{1});
  ASSERT_TRUE(c.failures[2].drain_battery.has_value());
  EXPECT_EQ(c.failures[2].drain_battery->victims.ids, (std::vector<int>{4, 5}));
  EXPECT_EQ(c.failures[2].drain_battery->to, 0.1);
  ASSERT_TRUE(c.failures[3].radio_blackout.has_value());
  EXPECT_EQ(c.failures[3].radio_blackout->radius_m, 4.0);
  EXPECT_EQ(c.failures[3].radio_blackout->for_s, 30.0);
}

TEST(FailureSpec, NoFailuresByDefault) {
  ConfigErrors errors;
  EXPECT_TRUE(read_mission_config(YAML::Load("mission: {dispatchers: 2}"), errors).failures.empty());
  EXPECT_TRUE(errors.empty());
}

TEST(MissionConfig, MakeWayClearanceIsReadAndValidated) {
  ConfigErrors ok;
  EXPECT_DOUBLE_EQ(read_mission_config(YAML::Load("mission: {make_way_clearance_m: 0}"), ok).make_way_clearance_m, 0.0);
  EXPECT_TRUE(ok.empty()) << ok.to_string();
  for (const char* bad : {"-0.5", "9", "wide"})
    EXPECT_TRUE(has_error(errors_of(std::string("mission: {make_way_clearance_m: ") + bad + "}"),
                          "mission.make_way_clearance_m"))
        << bad;
}

TEST(MissionConfig, LinkRegainIsReadAndValidated) {
  ConfigErrors ok;
  EXPECT_DOUBLE_EQ(read_mission_config(YAML::Load("mission: {}"), ok).link_regain_after_s, 0.0);
  EXPECT_DOUBLE_EQ(read_mission_config(YAML::Load("mission: {link_regain_after_s: 13}"), ok).link_regain_after_s, 13.0);
  EXPECT_TRUE(ok.empty()) << ok.to_string();
  for (const char* bad : {"-1", "soon"})
    EXPECT_TRUE(has_error(errors_of(std::string("mission: {link_regain_after_s: ") + bad + "}"),
                          "mission.link_regain_after_s"))
        << bad;
}

TEST(MissionConfig, LinkPostHoldIsReadAndValidated) {
  ConfigErrors ok;
  EXPECT_DOUBLE_EQ(read_mission_config(YAML::Load("mission: {}"), ok).link_post_hold_s, 40.0);
  EXPECT_DOUBLE_EQ(read_mission_config(YAML::Load("mission: {link_post_hold_s: 0}"), ok).link_post_hold_s, 0.0);
  EXPECT_TRUE(ok.empty()) << ok.to_string();
  for (const char* bad : {"-1", "long"})
    EXPECT_TRUE(has_error(errors_of(std::string("mission: {link_post_hold_s: ") + bad + "}"),
                          "mission.link_post_hold_s"))
        << bad;
}

TEST(MissionConfig, GuardFractionHasOneDefaultForTheMissionTheCommanderAndTheTwin) {
  ConfigErrors ok;
  EXPECT_DOUBLE_EQ(read_mission_config(YAML::Load("mission: {}"), ok).guard_fraction, kDefaultGuardFraction);
  EXPECT_DOUBLE_EQ(CommanderConfig{}.guard_fraction, kDefaultGuardFraction);
  EXPECT_DOUBLE_EQ(TwinConfig{}.guard_fraction, kDefaultGuardFraction);
  EXPECT_GT(kDefaultGuardFraction, 0.0);
  EXPECT_LT(kDefaultGuardFraction, 1.0) << "some idle robots must remain to replace dying guards";
  EXPECT_DOUBLE_EQ(read_mission_config(YAML::Load("mission: {guard_fraction: 0.5}"), ok).guard_fraction, 0.5);
  EXPECT_TRUE(ok.empty()) << ok.to_string();
  for (const char* bad : {"0", "1.5", "most"})
    EXPECT_TRUE(has_error(errors_of(std::string("mission: {guard_fraction: ") + bad + "}"), "mission.guard_fraction"))
        << bad;
}

struct BadCase {
  std::string item;   ///< one list entry
  std::string path;   ///< the key path the error must name
  std::string words;  ///< part of the message
};

class BadField : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadField, NamesItsKeyPath) {
  const auto& p = GetParam();
  // The bad entry is the third, so the index in the path is checked too.
  const auto errors = errors_of(failures("    - {at_s: 1, kill: {id: 0}}\n    - {at_s: 2, kill: {id: 1}}\n    - " +
                                         p.item + "\n"));
  EXPECT_TRUE(has_error(errors, p.path, p.words)) << "got:\n" << errors.to_string();
}

INSTANTIATE_TEST_SUITE_P(
    FailureSpec, BadField,
    ::testing::Values(
        BadCase{"{kill: {id: 3}}", "mission.failures[2].at_s", "required"},
        BadCase{"{at_s: -1, kill: {id: 3}}", "mission.failures[2].at_s", "must be >= 0"},
        BadCase{"{at_s: soon, kill: {id: 3}}", "mission.failures[2].at_s", "expected a number"},
        BadCase{"{at_s: 5}", "mission.failures[2]", "exactly one of kill"},
        BadCase{"{at_s: 5, kill: {id: 1}, drain_battery: {id: 1, to: 0}}", "mission.failures[2]", "exactly one of kill"},
        BadCase{"{at_s: 5, explode: true, kill: {id: 1}}", "mission.failures[2].explode", ""},
        BadCase{"{at_s: 5, kill: {fraction: 1.5}}", "mission.failures[2].kill.fraction", "must be in (0, 1]"},
        BadCase{"{at_s: 5, kill: {fraction: 0}}", "mission.failures[2].kill.fraction", "must be in (0, 1]"},
        BadCase{"{at_s: 5, kill: {fraction: half}}", "mission.failures[2].kill.fraction", "expected a number"},
        BadCase{"{at_s: 5, kill: {role: toaster, id: 1}}", "mission.failures[2].kill.role", "must be one of"},
        BadCase{"{at_s: 5, kill: {role: dispatcher}}", "mission.failures[2].kill", "exactly one of id, ids or fraction"},
        BadCase{"{at_s: 5, kill: {id: 1, fraction: 0.5}}", "mission.failures[2].kill", "exactly one of id, ids"},
        BadCase{"{at_s: 5, kill: {id: 1, ids: [2]}}", "mission.failures[2].kill.id", "not both"},
        BadCase{"{at_s: 5, kill: {ids: []}}", "mission.failures[2].kill.ids", "must not be empty"},
        BadCase{"{at_s: 5, kill: {ids: [1, -2]}}", "mission.failures[2].kill.ids[1]", "must be >= 0"},
        BadCase{"{at_s: 5, kill: {id: -1}}", "mission.failures[2].kill.ids[0]", "must be >= 0"},
        BadCase{"{at_s: 5, kill: {ids: [a]}}", "mission.failures[2].kill.ids", "expected"},
        BadCase{"{at_s: 5, kill: {id: 1, seed: 4}}", "mission.failures[2].kill.seed", "only with fraction"},
        BadCase{"{at_s: 5, kill: {fraction: 0.5, seed: x}}", "mission.failures[2].kill.seed", "expected an integer"},
        BadCase{"{at_s: 5, kill: {id: 1, colour: red}}", "mission.failures[2].kill.colour", ""},
        BadCase{"{at_s: 5, drain_battery: {ids: [1]}}", "mission.failures[2].drain_battery.to", "required"},
        BadCase{"{at_s: 5, drain_battery: {ids: [1], to: 1.0}}", "mission.failures[2].drain_battery.to", "[0, 1)"},
        BadCase{"{at_s: 5, drain_battery: {ids: [1], to: -0.1}}", "mission.failures[2].drain_battery.to", "[0, 1)"},
        BadCase{"{at_s: 5, drain_battery: {fraction: 2, to: 0.1}}", "mission.failures[2].drain_battery.fraction",
                "must be in (0, 1]"},
        BadCase{"{at_s: 5, drain_battery: {to: 0.1}}", "mission.failures[2].drain_battery", "exactly one of id"},
        BadCase{"{at_s: 5, radio_blackout: {y_m: 1, radius_m: 2, for_s: 3}}", "mission.failures[2].radio_blackout.x_m",
                "required"},
        BadCase{"{at_s: 5, radio_blackout: {x_m: 1, radius_m: 2, for_s: 3}}", "mission.failures[2].radio_blackout.y_m",
                "required"},
        BadCase{"{at_s: 5, radio_blackout: {x_m: 1, y_m: 1, radius_m: 0, for_s: 3}}",
                "mission.failures[2].radio_blackout.radius_m", "must be > 0"},
        BadCase{"{at_s: 5, radio_blackout: {x_m: 1, y_m: 1, for_s: 3}}", "mission.failures[2].radio_blackout.radius_m",
                "required"},
        BadCase{"{at_s: 5, radio_blackout: {x_m: 1, y_m: 1, radius_m: 2, for_s: -3}}",
                "mission.failures[2].radio_blackout.for_s", "must be > 0"},
        BadCase{"{at_s: 5, radio_blackout: {x_m: 1, y_m: 1, radius_m: 2}}", "mission.failures[2].radio_blackout.for_s",
                "required"}));

TEST(FailureSpec, NotAListIsAnError) {
  EXPECT_TRUE(has_error(errors_of("mission:\n  failures: {at_s: 3}\n"), "mission.failures", "must be a list"));
}

TEST(FailureSpec, EveryErrorIsReportedAtOnce) {
  const auto errors = errors_of(failures("    - {at_s: -1, kill: {fraction: 3}}\n    - {at_s: 2, radio_blackout: {x_m: 0, y_m: 0, radius_m: -1, for_s: 0}}\n"));
  EXPECT_TRUE(has_error(errors, "mission.failures[0].at_s"));
  EXPECT_TRUE(has_error(errors, "mission.failures[0].kill.fraction"));
  EXPECT_TRUE(has_error(errors, "mission.failures[1].radio_blackout.radius_m"));
  EXPECT_TRUE(has_error(errors, "mission.failures[1].radio_blackout.for_s"));
}

std::vector<int> range(int n) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

TEST(ChooseVictims, FractionIsReproducibleRoundedAndAmongTheCandidates) {
  VictimSpec v;
  v.fraction = 0.25;
  const auto a = choose_victims(v, range(20), 7, 0);
  EXPECT_EQ(a, choose_victims(v, range(20), 7, 0));
  EXPECT_EQ(a.size(), 5U);
  for (int id : a) EXPECT_TRUE(id >= 0 && id < 20);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  // The candidates' order does not matter (pids.tsv and the twin list them differently).
  auto shuffled = range(20);
  std::reverse(shuffled.begin(), shuffled.end());
  EXPECT_EQ(a, choose_victims(v, shuffled, 7, 0));
}

TEST(ChooseVictims, AtLeastOneAndAtMostAll) {
  VictimSpec v;
  v.fraction = 0.01;
  EXPECT_EQ(choose_victims(v, range(10), 1, 0).size(), 1U);
  v.fraction = 1.0;
  EXPECT_EQ(choose_victims(v, range(10), 1, 0), range(10));
  EXPECT_TRUE(choose_victims(v, {}, 1, 0).empty());
}

TEST(ChooseVictims, ExplicitSeedOverridesTheMasterSeedAndEntriesDiffer) {
  VictimSpec v;
  v.fraction = 0.3;
  v.seed = 42;
  EXPECT_EQ(choose_victims(v, range(30), 1, 0), choose_victims(v, range(30), 2, 5));
  v.seed.reset();
  bool differs = false;
  for (std::uint64_t master = 1; master < 6 && !differs; ++master)
    differs = choose_victims(v, range(30), master, 0) != choose_victims(v, range(30), master, 1);
  EXPECT_TRUE(differs);
}

TEST(ChooseVictims, ExplicitIdsOutsideTheRoleAreDropped) {
  VictimSpec v;
  v.ids = std::vector<int>{3, 12, 3};
  EXPECT_EQ(choose_victims(v, range(10), 1, 0), std::vector<int>{3});
}

}  // namespace
}  // namespace centibots::twin
