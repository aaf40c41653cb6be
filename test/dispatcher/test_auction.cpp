// Auction mode (paper 4): rounds close when every bidder answered or at the timeout; late
// bids are rejected with a reason; allocation follows the bidders' preference order.
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;
using testing::of_type;

DispatcherConfig auction_config() {
  DispatcherConfig c;
  c.mode = DispatchMode::auction;
  c.strategy = StrategyKind::closest;
  c.auction.timeout_s = 2.0;
  c.nearby.enabled = false;
  return c;
}

Dispatcher make_dispatcher() {
  Dispatcher d(auction_config(), testing::euclid());
  d.add_jobs({job_at(1, 1, 0), job_at(2, 5, 0), job_at(3, 10, 0)});
  return d;
}

OpenJobsOffer ask(Dispatcher& d, RobotId robot, double now_s) {
  const auto offers = of_type<OpenJobsOffer>(d.handle(OpenJobsQuery{robot}, now_s));
  EXPECT_EQ(offers.size(), 1U);
  return offers.empty() ? OpenJobsOffer{} : offers.front();
}

TEST(AuctionRound, AllocatesInPreferenceOrderLevelByLevel) {
  AuctionRound round(1, 0.0, 2.0);
  for (RobotId r : {10U, 11U, 12U}) round.add_bidder(r);
  EXPECT_EQ(round.add_bid(Bid{10, 1, {1, 2}}), BidOutcome::accepted);
  EXPECT_EQ(round.add_bid(Bid{11, 1, {1, 3}}), BidOutcome::accepted);
  EXPECT_EQ(round.add_bid(Bid{12, 1, {2, 1}}), BidOutcome::accepted);
  EXPECT_EQ(round.add_bid(Bid{12, 1, {3}}), BidOutcome::duplicate);
  EXPECT_EQ(round.add_bid(Bid{99, 1, {3}}), BidOutcome::not_a_bidder);
  EXPECT_TRUE(round.all_answered());
  const auto a = round.allocate([](JobId) { return true; });
  ASSERT_EQ(a.size(), 3U);
  // First choices first: 10 gets 1 (earlier bid), 12 gets 2; then 11's second choice, 3.
  EXPECT_EQ(a[0].job, 1U);
  EXPECT_EQ(a[1].job, 3U);
  EXPECT_EQ(a[2].job, 2U);
}

TEST(AuctionRound, BidderWithOnlyTakenJobsGetsNothing) {
  AuctionRound round(1, 0.0, 2.0);
  round.add_bidder(1);
  round.add_bidder(2);
  round.add_bid(Bid{1, 1, {5}});
  round.add_bid(Bid{2, 1, {5}});
  const auto a = round.allocate([](JobId) { return true; });
  EXPECT_EQ(a[0].job, 5U);
  EXPECT_FALSE(a[1].job.has_value());
}

TEST(Auction, RoundClosesWhenEveryBidderHasAnswered) {
  Dispatcher d = make_dispatcher();
  const auto o1 = ask(d, 1, 0.0);
  const auto o2 = ask(d, 2, 0.1);
  EXPECT_EQ(o1.round, o2.round);  // both joined the same round
  EXPECT_EQ(o1.jobs.size(), 3U);
  EXPECT_DOUBLE_EQ(o1.closes_at_s, 2.0);
  EXPECT_TRUE(d.handle(Bid{1, o1.round, {1, 2}}, 0.2).empty());  // still waiting for robot 2
  EXPECT_EQ(d.open_round(), o1.round);
  const auto out = d.handle(Bid{2, o2.round, {1, 3}}, 0.3);
  const auto jobs = of_type<JobAssignment>(out);
  ASSERT_EQ(jobs.size(), 2U);
  EXPECT_EQ(jobs[0].robot, 1U);
  EXPECT_EQ(jobs[0].job.id, 1U);
  EXPECT_EQ(jobs[1].robot, 2U);
  EXPECT_EQ(jobs[1].job.id, 3U);
  EXPECT_FALSE(d.open_round().has_value());
  EXPECT_EQ(d.stats().rounds_closed_all_answered, 1U);
}

TEST(Auction, RoundClosesOnTimeoutWithTheBidsItHas) {
  Dispatcher d = make_dispatcher();
  const auto o1 = ask(d, 1, 0.0);
  ask(d, 2, 0.5);  // robot 2 never bids (out of range)
  d.handle(Bid{1, o1.round, {2}}, 1.0);
  EXPECT_TRUE(d.tick(1.9).empty());
  const auto jobs = of_type<JobAssignment>(d.tick(2.0));
  ASSERT_EQ(jobs.size(), 1U);
  EXPECT_EQ(jobs[0].robot, 1U);
  EXPECT_EQ(jobs[0].job.id, 2U);
  EXPECT_EQ(d.stats().rounds_closed_timeout, 1U);
}

TEST(Auction, LateBidsAreRejectedWithAReason) {
  Dispatcher d = make_dispatcher();
  const auto o1 = ask(d, 1, 0.0);
  const auto o2 = ask(d, 2, 0.0);
  d.tick(5.0);  // round closed by its deadline
  const auto rejected = of_type<BidRejected>(d.handle(Bid{2, o2.round, {1}}, 5.1));
  ASSERT_EQ(rejected.size(), 1U);
  EXPECT_EQ(rejected[0].reason, BidRejectReason::round_closed);
  EXPECT_EQ(d.stats().late_bids, 1U);
  EXPECT_EQ(d.jobs().state(1), JobState::open);  // a late bid allocates nothing

  // Past its deadline a bid is late even before tick() runs.
  const auto o3 = ask(d, 3, 10.0);
  const auto late = of_type<BidRejected>(d.handle(Bid{3, o3.round, {1}}, 12.5));
  ASSERT_EQ(late.size(), 1U);
  EXPECT_EQ(late[0].reason, BidRejectReason::round_closed);
  (void)o1;
}

TEST(Auction, BidsForUnknownRoundsOrFromStrangersAreRejected) {
  Dispatcher d = make_dispatcher();
  const auto o1 = ask(d, 1, 0.0);
  auto reason = [&](const Bid& b) {
    const auto r = of_type<BidRejected>(d.handle(b, 0.1));
    return r.empty() ? std::optional<BidRejectReason>{} : r[0].reason;
  };
  EXPECT_EQ(reason(Bid{1, o1.round + 7, {1}}), BidRejectReason::unknown_round);
  EXPECT_EQ(reason(Bid{9, o1.round, {1}}), BidRejectReason::not_a_bidder);
  ask(d, 2, 0.0);
  EXPECT_FALSE(reason(Bid{1, o1.round, {1}}).has_value());
  EXPECT_EQ(reason(Bid{1, o1.round, {2}}), BidRejectReason::duplicate_bid);
}

TEST(Auction, RobotsRankWithTheLibraryPreferenceFunction) {
  Dispatcher d = make_dispatcher();
  const auto offer = ask(d, 1, 0.0);
  PreferenceInput me;
  me.position_m = {9, 0};
  PreferenceParams p;
  p.strategy = StrategyKind::closest;
  Bid bid{1, offer.round, {}};
  for (const auto& r : rank_jobs(me, offer.jobs, p, EuclideanTravelCost{}))
    bid.ranked.push_back(r.job);
  const auto jobs = of_type<JobAssignment>(d.handle(bid, 0.5));
  ASSERT_EQ(jobs.size(), 1U);
  EXPECT_EQ(jobs[0].job.id, 3U);  // the closest to (9, 0)
}

TEST(Auction, QueriesInManagedModeAndRequestsInAuctionModeAreRefused) {
  Dispatcher d = make_dispatcher();
  const auto no = of_type<NoJob>(d.handle(testing::request(1, 0, 0), 0.0));
  ASSERT_EQ(no.size(), 1U);
  EXPECT_EQ(no[0].reason, NoJobReason::wrong_mode);
  Dispatcher managed(DispatcherConfig{}, testing::euclid());
  const auto no2 = of_type<NoJob>(managed.handle(OpenJobsQuery{1}, 0.0));
  ASSERT_EQ(no2.size(), 1U);
  EXPECT_EQ(no2[0].reason, NoJobReason::wrong_mode);
}

}  // namespace
}  // namespace centibots::dispatch
