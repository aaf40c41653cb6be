#pragma once
// The direct radio transport: RadioFrames straight over DDS, as on a real network where
// every robot's radio reaches the others (DESIGN.md, "On a real network the same API sends
// frames directly"). The reader filters by destination on the writer side, so a robot only
// receives frames for itself and broadcasts.
#include <centibots_idl/Radio.h>
#include <centibots_idl/RadioPubSubTypes.h>

#include "centibots/services/frame_transport.hpp"
#include "centibots/services/topic_names.hpp"

namespace centibots {

class DirectRadioTransport final : public DdsFrameTransport<msg::RadioFrame, msg::RadioFramePubSubType> {
 public:
  DirectRadioTransport(Participant& participant, int address)
      : DdsFrameTransport(participant, address,
                          {topics::kRadioDirect, "radio_writer", "radio_reader",
                           static_cast<std::size_t>(msg::RADIO_MAX_BODY_BYTES), /*filter_at_writer*/ true}) {}
};

}  // namespace centibots
