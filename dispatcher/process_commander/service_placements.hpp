#pragma once
// PlacementSource over the spare service: Commander::start_search and tick ask for a
// placement synchronously; this answers from the replies received so far and otherwise
// sends the request (again every retry_s) and says "pending", so the commander retries on
// its next tick. Replies arrive through the wired radio's handler.
#include <map>
#include <tuple>

#include "centibots/common/radio.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/twin/commander.hpp"
#include "centibots/twin/wired_messages.hpp"

namespace centibots {

class ServicePlacements final : public twin::PlacementSource {
 public:
  static constexpr const char* kPending = "pending: waiting for the spare service";
  /// The commander prefixes what a source returns; a pending answer is retried, not an error.
  static bool is_pending(const std::string& error) { return error.find(kPending) != std::string::npos; }

  ServicePlacements(radio::Radio& wired, std::function<double()> now_s, double retry_s = 2.0)
      : wired_(wired), now_s_(std::move(now_s)), retry_s_(retry_s) {
    wired_.on<twin::PlacementReply>([this](const radio::Envelope&, const twin::PlacementReply& r) {
      const auto it = pending_.find(r.request);
      if (it == pending_.end()) return;
      replies_[it->second] = r;
    });
  }

  Expected<std::vector<dispatch::Placement>, std::string> place(
      const std::string& mission, int robots, const std::optional<dispatch::Point2>& ooi_m) override {
    const Key key{mission, robots, ooi_m.has_value(), ooi_m ? ooi_m->x_m : 0.0, ooi_m ? ooi_m->y_m : 0.0};
    if (const auto it = replies_.find(key); it != replies_.end()) {
      if (!it->second.error.empty()) return unexpected("spare: " + it->second.error);
      return it->second.placements;
    }
    const double now = now_s_();
    auto& last = last_sent_s_[key];
    if (last == 0.0 || now - last >= retry_s_) {
      last = now;
      twin::PlacementRequest r{++request_, mission, robots, ooi_m};
      pending_[r.request] = key;
      wired_.send(radio::kSpareAddress, r);
    }
    return unexpected(std::string(kPending));
  }

 private:
  using Key = std::tuple<std::string, int, bool, double, double>;
  radio::Radio& wired_;
  std::function<double()> now_s_;
  double retry_s_;
  std::uint32_t request_ = 0;
  std::map<std::uint32_t, Key> pending_;
  std::map<Key, double> last_sent_s_;
  std::map<Key, twin::PlacementReply> replies_;
};

}  // namespace centibots
