#include "centibots/dispatch/auction.hpp"

#include <algorithm>
#include <unordered_set>

namespace centibots::dispatch {

BidOutcome AuctionRound::add_bid(const Bid& bid) {
  if (!bidders_.contains(bid.robot)) return BidOutcome::not_a_bidder;
  const bool seen =
      std::any_of(bids_.begin(), bids_.end(), [&](const Bid& b) { return b.robot == bid.robot; });
  if (seen) return BidOutcome::duplicate;
  bids_.push_back(bid);
  return BidOutcome::accepted;
}

bool AuctionRound::all_answered() const {
  return !bidders_.empty() && bids_.size() == bidders_.size();
}

std::vector<Allocation> AuctionRound::allocate(const std::function<bool(JobId)>& is_open) const {
  std::vector<Allocation> out(bids_.size());
  std::vector<bool> served(bids_.size(), false);
  std::unordered_set<JobId> taken;
  std::size_t longest = 0;
  for (std::size_t b = 0; b < bids_.size(); ++b) {
    out[b].robot = bids_[b].robot;
    longest = std::max(longest, bids_[b].ranked.size());
  }
  for (std::size_t level = 0; level < longest; ++level) {
    for (std::size_t b = 0; b < bids_.size(); ++b) {
      if (served[b] || level >= bids_[b].ranked.size()) continue;
      const JobId job = bids_[b].ranked[level];
      if (taken.contains(job) || !is_open(job)) continue;
      taken.insert(job);
      out[b].job = job;
      served[b] = true;
    }
  }
  return out;
}

}  // namespace centibots::dispatch
