// Dispatcher and chooser configuration: defaults, the shipped example, and validation errors
// that name their key paths.
#include <gtest/gtest.h>

#include <fstream>

#include "centibots/dispatch/dispatcher_config.hpp"

namespace centibots::dispatch {
namespace {

bool has(const ConfigErrors& e, const std::string& text) {
  return e.to_string().find(text) != std::string::npos;
}

TEST(DispatchConfig, DefaultsAreValid) {
  ConfigErrors errors;
  validate(DispatcherConfig{}, "dispatcher", errors);
  validate(ChooserConfig{}, "chooser", errors);
  EXPECT_TRUE(errors.empty()) << errors.to_string();
}

TEST(DispatchConfig, ShippedExampleLoads) {
  const std::string file = std::string(CENTIBOTS_SOURCE_DIR) + "/config/dispatch/dispatcher.yaml";
  const auto c = load_dispatcher_config(file);
  ASSERT_TRUE(c) << c.error().to_string();
  EXPECT_EQ(c->strategy, StrategyKind::partition);
  EXPECT_EQ(c->mode, DispatchMode::managed);
  std::string error;
  const auto root = load_yaml_file(file, error);
  ASSERT_TRUE(root) << error;
  ConfigErrors errors;
  const ChooserConfig ch = read_chooser_config((*root)["chooser"], "chooser", errors);
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_DOUBLE_EQ(ch.answer_timeout_s, 3.0);
}

TEST(DispatchConfig, EveryBadFieldIsReportedWithItsKeyPath) {
  ConfigErrors errors;
  read_dispatcher_config(YAML::Load(R"({
      mode: bazaar, strategy: nearest, requeue_after_s: 0,
      auction: {timeout_s: -1, max_bid_jobs: 0},
      nearby: {radius_m: -2, max_jobs: -1, colour: red},
      partition: {max_iterations: -3, regions: 0, speed_mps: 0, job_cost_m: -1},
      protect: {replace_below_battery: 1.5, guard_silent_after_s: 0}})"),
                         "dispatcher", errors);
  const auto text = errors.to_string();
  EXPECT_TRUE(has(errors, "dispatcher.mode: must be one of managed|auction|auction_as_managed"))
      << text;
  EXPECT_TRUE(has(errors, "dispatcher.strategy: must be one of")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.requeue_after_s: must be > 0, got 0")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.auction.timeout_s: must be > 0, got -1")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.auction.max_bid_jobs: must be >= 1")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.nearby.radius_m: must be >= 0, got -2")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.nearby.max_jobs: must be >= 0, got -1")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.nearby.colour: unknown key")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.partition.max_iterations: must be >= 0")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.partition.regions: must be >= 1")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.partition.speed_mps: must be > 0")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.partition.job_cost_m: must be >= 0")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.protect.replace_below_battery: must be in [0, 1]")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.protect.guard_silent_after_s: must be > 0")) << text;
}

TEST(DispatchConfig, TheOutOfReachRecheckIsReadAndMayNotBeShorterThanTheSilence) {
  ConfigErrors errors;
  const auto c = read_dispatcher_config(
      YAML::Load("{protect: {guard_silent_after_s: 60, out_of_reach_recheck_s: 900}}"), "dispatcher", errors);
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_DOUBLE_EQ(c.protect.out_of_reach_recheck_s, 900.0);
  read_dispatcher_config(YAML::Load("{protect: {guard_silent_after_s: 60, out_of_reach_recheck_s: 30}}"),
                         "dispatcher", errors);
  EXPECT_TRUE(has(errors, "dispatcher.protect.out_of_reach_recheck_s: must be >= protect.guard_silent_after_s"))
      << errors.to_string();
}

TEST(DispatchConfig, TypeErrorsAndChooserErrorsNameTheirKeys) {
  ConfigErrors errors;
  read_dispatcher_config(YAML::Load("{requeue_after_s: soon, start: {x_m: far}}"), "dispatcher",
                         errors);
  read_chooser_config(YAML::Load("{answer_timeout_s: -1, retry_empty_after_s: 0}"), "chooser",
                      errors);
  const auto text = errors.to_string();
  EXPECT_TRUE(has(errors, "dispatcher.requeue_after_s: expected a number, got 'soon'")) << text;
  EXPECT_TRUE(has(errors, "dispatcher.start.x_m: expected a number")) << text;
  EXPECT_TRUE(has(errors, "chooser.answer_timeout_s: must be > 0, got -1")) << text;
  EXPECT_TRUE(has(errors, "chooser.retry_empty_after_s: must be > 0, got 0")) << text;
}

TEST(DispatchConfig, FileErrorsNameTheFile) {
  const auto missing = load_dispatcher_config("/nonexistent/dispatch.yaml");
  ASSERT_FALSE(missing);
  EXPECT_TRUE(has(missing.error(), "/nonexistent/dispatch.yaml")) << missing.error().to_string();

  const std::string bad = ::testing::TempDir() + "/bad_dispatch.yaml";
  std::ofstream(bad) << "dispatcher: {auction: {timeout_s: 0}}\n";
  const auto c = load_dispatcher_config(bad);
  ASSERT_FALSE(c);
  EXPECT_TRUE(has(c.error(), bad + ": dispatcher.auction.timeout_s: must be > 0"))
      << c.error().to_string();
}

}  // namespace
}  // namespace centibots::dispatch
