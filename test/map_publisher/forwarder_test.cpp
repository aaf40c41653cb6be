#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "centibots/mapping/log_odds_map.hpp"
#include "centibots/mapping/scan_forwarder.hpp"
#include "test_scans.hpp"

namespace centibots::mapping {
namespace {

TEST(ScanForwarder, OutageKeepsScansAndForwardsThemInOrderOnce) {
  ScanForwarder fwd;
  LogOddsMap publisher(60, 60, 0.1, Eigen::Vector2d(-1.0, -1.0));
  std::vector<std::uint32_t> received;
  std::uint32_t seq = 0;
  // Link up, outage, link up again; a scan is taken every step.
  const std::vector<bool> link = {true, true, false, false, false, false, true, true};
  for (bool up : link) {
    fwd.push(testing::box_scan(5, seq, 1.0 + 0.2 * seq, 2.0, 4.0));
    ++seq;
    for (const ScanMessage& s : fwd.take_ready(up)) {
      received.push_back(s.sequence);
      const bool fused = static_cast<bool>(publisher.fuse(s));
      EXPECT_TRUE(fused);
    }
    if (!up) {
      EXPECT_GT(fwd.queued(), 0u);
    }
  }
  std::vector<std::uint32_t> expected(seq);
  for (std::uint32_t i = 0; i < seq; ++i) expected[i] = i;
  EXPECT_EQ(received, expected);  // everything, in order, exactly once
  EXPECT_EQ(fwd.queued(), 0u);
  EXPECT_EQ(publisher.fused_count(), seq);
  EXPECT_TRUE(fwd.take_ready(true).empty());
}

TEST(ScanForwarder, FailedSendIsRequeuedInFront) {
  ScanForwarder fwd;
  for (std::uint32_t i = 0; i < 4; ++i) fwd.push(testing::box_scan(1, i, 2.0, 2.0, 4.0, 8));
  auto batch = fwd.take_ready(true, 2);
  ASSERT_EQ(batch.size(), 2u);
  fwd.requeue_front(std::move(batch));  // the radio refused them
  const auto all = fwd.take_ready(true);
  ASSERT_EQ(all.size(), 4u);
  for (std::uint32_t i = 0; i < 4; ++i) EXPECT_EQ(all[i].sequence, i);
}

TEST(ScanForwarder, CapacityDropsOldestAndCounts) {
  ScanForwarder fwd(3);
  for (std::uint32_t i = 0; i < 5; ++i) fwd.push(testing::box_scan(1, i, 2.0, 2.0, 4.0, 8));
  EXPECT_EQ(fwd.dropped(), 2u);
  const auto all = fwd.take_ready(true);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all.front().sequence, 2u);
}

TEST(ScanMessage, JsonRoundTrip) {
  const ScanMessage s = testing::box_scan(7, 3, 1.0, 2.0, 4.0, 16);
  const nlohmann::json j = s;
  const auto back = j.get<ScanMessage>();
  EXPECT_EQ(back.id(), s.id());
  EXPECT_EQ(back.ranges_mm, s.ranges_mm);
  EXPECT_DOUBLE_EQ(back.x_m, s.x_m);
  EXPECT_GE(ScanMessage::kKind, 300);
  EXPECT_LT(ScanMessage::kKind, 400);
  EXPECT_NE(ScanMessage::kKind, FrontierClaim::kKind);
}

}  // namespace
}  // namespace centibots::mapping
