#pragma once
// The two links of a base-station service (DESIGN.md, "Two planes"): the command center's
// wired network to the other base services, and optionally the radio to the robots (through
// the base station that sim_world relays). Both queue what they receive until pump(), so the
// service's logic runs on one thread.
#include <algorithm>
#include <memory>

#include "centibots/common/radio.hpp"
#include "centibots/common/radio_kinds.hpp"
#include "centibots/common/radio_queue.hpp"
#include "centibots/services/process.hpp"
#include "centibots/services/sim_radio.hpp"
#include "centibots/services/wired.hpp"

namespace centibots {

class BaseRadios {
 public:
  BaseRadios(ProcessContext& ctx, int address, bool with_radio)
      : wired_transport_(ctx.participant(), address), wired_queue_(wired_transport_),
        wired_(wired_queue_, wired_limits(), clock_of(ctx), log_of(ctx)) {
    if (!with_radio) return;
    radio_transport_ = std::make_unique<SimRadioTransport>(ctx.participant(), address);
    radio_queue_ = std::make_unique<radio::QueuedTransport>(*radio_transport_);
    radio_ = std::make_unique<radio::Radio>(*radio_queue_, base_station_limits(ctx), clock_of(ctx), log_of(ctx));
    // The base station is a radio neighbour of the robots near the command center, so every
    // base service overhears their one-hop messages to each other (radio::kNeighbours):
    // MakeWay (a robot asking the robots in its way to clear it) and PostRelief (a new guard
    // telling the old one, next to it, that it holds the post). Neither is for a base service:
    // a post in the base's reach is known held from its new guard's JobDone, one beyond reach
    // from the relieved guard's PostHandover (dispatch/guard_roster.hpp). Counted, not logged,
    // so that a kind nobody speaks still shows in the log.
    for (const std::uint16_t kind : {radio::kinds::kMakeWay, radio::kinds::kPostRelief}) radio_->ignore(kind);
  }
  radio::Radio& wired() { return wired_; }
  /// Only with with_radio.
  radio::Radio& radio() { return *radio_; }
  [[nodiscard]] bool has_radio() const { return radio_ != nullptr; }
  /// Runs the handlers of everything received since the last call, on this thread.
  void pump() {
    wired_queue_.pump();
    if (radio_queue_) radio_queue_->pump();
  }

 private:
  /// A base service answers every robot, so its send cap grows with the team (a robot's cap
  /// is per robot). Measured: at 100 robots the robots' 200 frames/s starved the replies of
  /// the one dispatcher, and no job was handed out in 300 s.
  static radio::RadioLimits base_station_limits(ProcessContext& ctx) {
    auto limits = ctx.services_config().radio;
    const double robots = std::max(1, ctx.services_config().dds.max_robots);
    limits.max_frames_per_s = std::max(limits.max_frames_per_s, 10.0 * robots);
    limits.burst_frames = std::max(limits.burst_frames, 2.0 * robots);
    return limits;
  }
  static radio::Radio::Clock clock_of(ProcessContext& ctx) {
    return [&ctx] { return ctx.clock().now_s(); };
  }
  static radio::Radio::LogDrop log_of(ProcessContext& ctx) {
    return [log = ctx.logger()](const std::string& s) { log->warn("{}", s); };
  }
  WiredTransport wired_transport_;
  radio::QueuedTransport wired_queue_;
  radio::Radio wired_;
  std::unique_ptr<SimRadioTransport> radio_transport_;
  std::unique_ptr<radio::QueuedTransport> radio_queue_;
  std::unique_ptr<radio::Radio> radio_;
};

}  // namespace centibots
