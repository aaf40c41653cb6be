#pragma once
// Stage 1 of the mission when the building is unknown (issue 6, mission.mapping): the
// commander waits until map_publisher says the fused map is final (MappingStatus over the
// wired network), logging how mapping goes, and only then fetches the map and asks spare
// for the search placement on it (map_publisher answers MapRequests only once the map is
// final, so spare builds its TG on the finished map too). A known-map map_publisher says
// final at once, so the stage costs one round trip there.
#include <optional>

#include "centibots/common/clock.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/robot/messages.hpp"
#include "centibots/services/base_radios.hpp"
#include "centibots/services/process.hpp"
#include "centibots/twin/wired_messages.hpp"

namespace centibots {

class MappingStage {
 public:
  /// How often the status is asked (wall seconds), and a progress line is logged.
  static constexpr double kAskPeriodS = 1.0;
  static constexpr double kProgressPeriodS = 5.0;

  MappingStage(ProcessContext& ctx, BaseRadios& radios) : ctx_(ctx), radios_(radios) {
    radios_.wired().on<twin::MappingStatus>([this](const radio::Envelope&, const twin::MappingStatus& s) {
      if (!last_ || s.request >= last_->request) last_ = s;
    });
    // Robots that are not mapping already report; the command center's handler comes with
    // the search stage (until then they would be logged as frames of an unknown kind).
    if (radios_.has_radio()) radios_.radio().on<robot::RobotStatusMsg>([](const radio::Envelope&, const robot::RobotStatusMsg&) {});
  }
  /// The handler must not outlive the stage.
  ~MappingStage() {
    radios_.wired().on<twin::MappingStatus>([](const radio::Envelope&, const twin::MappingStatus&) {});
  }
  MappingStage(const MappingStage&) = delete;
  MappingStage& operator=(const MappingStage&) = delete;

  /// Blocks until the map is final (true) or a stop, or `max_sim_s` of sim time (false).
  bool wait_until_final(double max_sim_s) {
    WallClock wall;
    double next_ask = 0.0;
    double next_progress = wall.now_s() + kProgressPeriodS;
    ctx_.log().info("mapping stage: waiting for map_publisher's final map");
    while (!ctx_.stop_requested()) {
      const double w = wall.now_s();
      if (w >= next_ask) {
        next_ask = w + kAskPeriodS;
        radios_.wired().send(radio::kMapPublisherAddress, twin::MappingStatusRequest{++request_});
      }
      radios_.pump();
      if (last_ && last_->final) {
        ctx_.log().info("mapping stage over at {:.1f} s ({}): map v{}, {} scans from {} mappers ({} done), {:.1f} % of the grid known",
                        ctx_.clock().now_s(), last_->end_reason, last_->version, last_->scans_fused,
                        last_->mappers_heard, last_->mappers_done, 100.0 * last_->known_fraction);
        return true;
      }
      if (ctx_.clock().now_s() >= max_sim_s) {
        ctx_.log().error("mapping stage: max_sim_s reached before the map was final");
        return false;
      }
      if (w >= next_progress) {
        next_progress = w + kProgressPeriodS;
        if (last_) {
          ctx_.log().info("progress: stage mapping | scans {} | mappers {} ({} done) | known {:.1f} % | mapping {:.0f} s | sim {:.1f} s",
                          last_->scans_fused, last_->mappers_heard, last_->mappers_done, 100.0 * last_->known_fraction,
                          last_->mapping_s, ctx_.clock().now_s());
        } else {
          ctx_.log().info("progress: stage mapping | no answer from map_publisher yet | sim {:.1f} s", ctx_.clock().now_s());
        }
      }
      wall.sleep_for(0.05, ctx_.stop_flag());
    }
    return false;
  }

  [[nodiscard]] const std::optional<twin::MappingStatus>& last() const { return last_; }

 private:
  ProcessContext& ctx_;
  BaseRadios& radios_;
  std::uint32_t request_ = 0;
  std::optional<twin::MappingStatus> last_;
};

}  // namespace centibots
