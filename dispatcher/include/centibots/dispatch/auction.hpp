#pragma once
// One auction round (paper 4: "the robot bids with its ranked job list and the dispatcher
// allocates jobs in preference order"). A round opens at the first query, registers every
// robot that asks while it is open as a bidder, and closes when all bidders have answered or
// at its deadline; bids for a closed round are rejected by the dispatcher.
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "centibots/dispatch/messages.hpp"

namespace centibots::dispatch {

enum class BidOutcome : std::uint8_t { accepted, not_a_bidder, duplicate };

struct Allocation {
  RobotId robot = 0;
  std::optional<JobId> job;  ///< nullopt: every job of the robot's list was taken
};

class AuctionRound {
 public:
  AuctionRound(RoundId id, double opened_s, double closes_at_s)
      : id_(id), opened_s_(opened_s), closes_at_s_(closes_at_s) {}

  [[nodiscard]] RoundId id() const { return id_; }
  [[nodiscard]] double opened_s() const { return opened_s_; }
  [[nodiscard]] double closes_at_s() const { return closes_at_s_; }
  void add_bidder(RobotId robot) { bidders_.insert(robot); }
  [[nodiscard]] bool is_bidder(RobotId robot) const { return bidders_.contains(robot); }
  BidOutcome add_bid(const Bid& bid);
  /// Every registered bidder has answered.
  [[nodiscard]] bool all_answered() const;
  [[nodiscard]] bool expired(double now_s) const { return now_s >= closes_at_s_; }
  [[nodiscard]] std::size_t bidder_count() const { return bidders_.size(); }
  [[nodiscard]] std::size_t bid_count() const { return bids_.size(); }

  /// Allocation in preference order, rank level by rank level: every bidder's first choice
  /// is served before anyone's second choice; among bidders wanting the same job at the same
  /// level the earlier bid wins. Only bidders who bid appear in the result (bid order).
  [[nodiscard]] std::vector<Allocation> allocate(const std::function<bool(JobId)>& is_open) const;

 private:
  RoundId id_;
  double opened_s_;
  double closes_at_s_;
  std::set<RobotId> bidders_;
  std::vector<Bid> bids_;  ///< arrival order
};

}  // namespace centibots::dispatch
