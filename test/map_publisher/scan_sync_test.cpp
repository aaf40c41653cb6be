// Scan sharing by digest exchange (issue 6): three stores (two mappers and the publisher)
// that meet only in pairs end up with every scan, a long backlog does not starve another
// robot's scans, and batches fit in a radio frame.
#include <gtest/gtest.h>

#include "centibots/common/radio.hpp"
#include "centibots/mapping/scan_sync.hpp"
#include "test_scans.hpp"

namespace centibots::mapping {
namespace {

using testing::box_scan;

/// One round: `a` hears `b`'s digest and answers with what `b` lacks (at most `max`).
std::size_t pull(const ScanStore& from, ScanStore& to, std::size_t max) {
  const auto scans = from.missing(to.digest(), max);
  for (const auto& s : scans) to.add(s);
  return scans.size();
}

TEST(ScanStore, DigestIsThePrefixAndAGapIsFilledLater) {
  ScanStore s;
  EXPECT_TRUE(s.add(box_scan(3, 0, 1, 1, 4)));
  EXPECT_TRUE(s.add(box_scan(3, 2, 1, 1, 4)));
  EXPECT_FALSE(s.add(box_scan(3, 2, 1, 1, 4)));  // held already
  EXPECT_EQ(s.prefix(3), 1u);
  EXPECT_EQ(s.size(), 2u);
  EXPECT_TRUE(s.add(box_scan(3, 1, 1, 1, 4)));
  EXPECT_EQ(s.prefix(3), 3u);
  const auto d = s.digest();
  ASSERT_EQ(d.robots, std::vector<std::uint32_t>{3});
  ASSERT_EQ(d.have, std::vector<std::uint32_t>{3});
  EXPECT_FALSE(d.final);
}

TEST(ScanStore, MissingGivesWhatThePeerLacksInTurnsAndSkipsARobot) {
  ScanStore a;
  for (std::uint32_t i = 0; i < 50; ++i) a.add(box_scan(1, i, 1, 1, 4));  // a long backlog
  for (std::uint32_t i = 0; i < 3; ++i) a.add(box_scan(2, i, 1, 1, 4));
  ScanStore b;
  for (std::uint32_t i = 0; i < 10; ++i) b.add(box_scan(1, i, 1, 1, 4));
  const auto m = a.missing(b.digest(), 6);
  ASSERT_EQ(m.size(), 6u);
  // Robot 2's three scans are not starved behind robot 1's forty.
  std::size_t of2 = 0;
  for (const auto& s : m) {
    if (s.robot == 1) {
      EXPECT_GE(s.sequence, 10u);
    }
    of2 += s.robot == 2;
  }
  EXPECT_EQ(of2, 3u);
  EXPECT_EQ(m.front().robot, 1u);
  EXPECT_EQ(m.front().sequence, 10u);
  for (const auto& s : a.missing(b.digest(), 100, 1u)) EXPECT_EQ(s.robot, 2u);
  EXPECT_EQ(a.missing(a.digest(), 100).size(), 0u);
}

TEST(ScanStore, RunsBeyondAGapAreListedAndNotSentAgain) {
  ScanStore a, b;
  for (std::uint32_t i = 0; i < 30; ++i) a.add(box_scan(7, i, 1, 1, 4));
  // b lost scan 5 and scans 20..24 of a long answer: only those six come again.
  for (std::uint32_t i = 0; i < 30; ++i)
    if (i != 5 && (i < 20 || i > 24)) b.add(box_scan(7, i, 1, 1, 4));
  const auto d = b.digest();
  EXPECT_EQ(d.have, std::vector<std::uint32_t>{5});
  EXPECT_EQ(d.beyond, (std::vector<std::uint32_t>{7, 6, 20, 7, 25, 30}));
  const auto m = a.missing(d, 100);
  std::vector<std::uint32_t> seqs;
  for (const auto& s : m) seqs.push_back(s.sequence);
  EXPECT_EQ(seqs, (std::vector<std::uint32_t>{5, 20, 21, 22, 23, 24}));
  // A digest listing fewer runs than it has still says the prefix; the rest may come twice.
  EXPECT_EQ(b.digest(1).beyond.size(), 3u);
}

TEST(ScanStore, StoresThatMeetOnlyInPairsConverge) {
  // Mapper 0 and mapper 1 never meet; the publisher (p) meets each in turn, a few scans
  // at a time, as a mapper passing through radio range would.
  ScanStore m0, m1, p;
  for (std::uint32_t i = 0; i < 40; ++i) m0.add(box_scan(0, i, 1, 1, 4));
  for (std::uint32_t i = 0; i < 25; ++i) m1.add(box_scan(1, i, 2, 2, 4));
  for (int round = 0; round < 20; ++round) {
    pull(m0, p, 5);
    pull(p, m0, 5);
    pull(m1, p, 5);
    pull(p, m1, 5);
  }
  EXPECT_EQ(p.size(), 65u);
  EXPECT_EQ(m0.size(), 65u);
  EXPECT_EQ(m1.size(), 65u);
  EXPECT_EQ(m0.prefix(1), 25u);
  EXPECT_EQ(m1.prefix(0), 40u);
}

TEST(ScanStore, BatchesFitTheRadioFrameAndKeepEveryScan) {
  std::vector<ScanMessage> scans;
  for (std::uint32_t i = 0; i < 20; ++i) scans.push_back(box_scan(4, i, 1, 1, 4, 181));
  const std::size_t limit = radio::RadioLimits{}.max_body_bytes;
  const auto batches = pack_batches(scans, limit);
  ASSERT_GT(batches.size(), 1u);
  std::size_t n = 0;
  for (const auto& b : batches) {
    EXPECT_LE(nlohmann::json::to_msgpack(nlohmann::json(b)).size(), limit);
    n += b.scans.size();
  }
  EXPECT_EQ(n, scans.size());
  // Round trip as the radio does it.
  const auto back = nlohmann::json::from_msgpack(nlohmann::json::to_msgpack(nlohmann::json(batches[0]))).get<ScanBatch>();
  EXPECT_EQ(back.scans.front().ranges_mm, scans.front().ranges_mm);
  // A frame too small for any scan: nothing fits, nothing is sent half.
  EXPECT_TRUE(pack_batches(scans, 64).empty());
}

}  // namespace
}  // namespace centibots::mapping
