#pragma once
// The command center's wired network between base-station services (DESIGN.md, "Two
// planes"): map, placements, team job lists and progress travel here as typed messages over
// the same Radio API, without range, loss or the radio's size limit. Robots never join it.
#include <centibots_idl/Wired.h>
#include <centibots_idl/WiredPubSubTypes.h>

#include "centibots/services/frame_transport.hpp"
#include "centibots/services/topic_names.hpp"

namespace centibots {

class WiredTransport final : public DdsFrameTransport<msg::WiredFrame, msg::WiredFramePubSubType> {
 public:
  /// `address`: the service's base-station address (radio_addresses.hpp).
  WiredTransport(Participant& participant, int address)
      : DdsFrameTransport(participant, address,
                          {topics::kWired, "wired_writer", "wired_reader",
                           static_cast<std::size_t>(msg::WIRED_MAX_BODY_BYTES), /*filter_at_writer*/ false}) {}
};

/// Limits of a Radio over the wired network: whole maps, no rate limit worth the name.
inline radio::RadioLimits wired_limits() {
  return radio::RadioLimits{static_cast<std::size_t>(msg::WIRED_MAX_BODY_BYTES), 1.0e6, 1.0e6};
}

}  // namespace centibots
