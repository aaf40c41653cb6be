// The mapper's acknowledged uplink (issue 6: "store-and-forward of scans through a radio
// outage"): a lossy link between ScanUplink and a FusionCore that acks what it fused.
#include <gtest/gtest.h>

#include <algorithm>

#include "centibots/mapping/fusion_core.hpp"
#include "centibots/mapping/scan_uplink.hpp"
#include "test_scans.hpp"

namespace centibots::mapping {
namespace {

LogOddsMap blank() { return LogOddsMap(60, 60, 0.1, Eigen::Vector2d(-1.0, -1.0)); }

/// One step of the link: what the uplink sends reaches the core only while `up`; the acks
/// come back only while `up` too.
void exchange(ScanUplink& uplink, FusionCore& core, bool up, double t, std::vector<std::uint32_t>& arrived) {
  ScanAck ack;
  for (const ScanMessage& s : uplink.to_send(t)) {
    if (!up) continue;
    ASSERT_TRUE(core.on_scan(s, t));
    arrived.push_back(s.sequence);
    ack.sequences.push_back(s.sequence);
  }
  if (up) uplink.on_ack(ack.sequences);
}

TEST(ScanUplink, OutageLosesNothingAndTheLinkIsProbedNotFlooded) {
  ScanUplinkParams p;
  p.window = 4;
  p.ack_timeout_s = 1.0;
  ScanUplink uplink(p);
  FusionCore core(blank());
  std::vector<std::uint32_t> arrived;
  std::uint32_t seq = 0;
  double t = 0.0;
  std::uint64_t sent_in_outage = 0;
  for (int step = 0; step < 120; ++step, t += 0.1) {
    const bool up = step < 20 || step >= 80;  // a 6 s outage in the middle
    uplink.push(testing::box_scan(3, seq, 1.0 + 0.01 * seq, 2.0, 4.0, 32));
    ++seq;
    const auto before = uplink.stats().transmitted;
    exchange(uplink, core, up, t, arrived);
    if (!up) sent_in_outage += uplink.stats().transmitted - before;
    if (step == 79) {
      EXPECT_FALSE(uplink.link_up());
      EXPECT_GT(uplink.queued(), 40u);  // the outage's scans are kept
    }
  }
  for (int step = 0; step < 100 && !uplink.idle(); ++step, t += 0.1) exchange(uplink, core, true, t, arrived);
  EXPECT_TRUE(uplink.idle());
  EXPECT_TRUE(uplink.link_up());
  // Every scan fused exactly once, whatever was sent twice.
  EXPECT_EQ(core.map().fused_count(), seq);
  EXPECT_EQ(core.mappers().at(3).scans_fused, seq);
  std::sort(arrived.begin(), arrived.end());
  EXPECT_EQ(std::unique(arrived.begin(), arrived.end()), arrived.end());
  // During the outage: one probe per timeout after the first window, not one frame per scan.
  EXPECT_LT(sent_in_outage, 60u / 4u);
  EXPECT_EQ(uplink.stats().acked, seq);
}

TEST(ScanUplink, LateAckOfARetransmittedScanIsHarmless) {
  ScanUplinkParams p;
  p.window = 2;
  p.ack_timeout_s = 1.0;
  ScanUplink uplink(p);
  uplink.push(testing::box_scan(1, 0, 2.0, 2.0, 4.0, 8));
  uplink.push(testing::box_scan(1, 1, 2.0, 2.0, 4.0, 8));
  ASSERT_EQ(uplink.to_send(0.0).size(), 2u);
  const auto again = uplink.to_send(1.5);  // both timed out: probe with the first
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again.front().sequence, 0u);
  uplink.on_ack({0, 1});  // the original copies' acks arrive now
  EXPECT_TRUE(uplink.link_up());
  const auto rest = uplink.to_send(1.6);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest.front().sequence, 1u);
  uplink.on_ack({1});
  EXPECT_TRUE(uplink.idle());
  EXPECT_GE(uplink.stats().retransmitted, 1u);
}

}  // namespace
}  // namespace centibots::mapping
