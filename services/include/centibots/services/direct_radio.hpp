#pragma once
// The direct radio transport: RadioFrames straight over DDS, as on a real network where
// every robot's radio reaches the others (DESIGN.md, "On a real network the same API sends
// frames directly"). The reader filters by destination on the writer side, so a robot only
// receives frames for itself and broadcasts.
#include <memory>
#include <mutex>

#include "centibots/common/radio.hpp"
#include "centibots/services/participant.hpp"

namespace centibots {

class DirectRadioTransport final : public radio::Transport {
 public:
  DirectRadioTransport(Participant& participant, int address);
  ~DirectRadioTransport() override;
  DirectRadioTransport(const DirectRadioTransport&) = delete;
  DirectRadioTransport& operator=(const DirectRadioTransport&) = delete;

  [[nodiscard]] int address() const override { return address_; }
  bool transmit(const radio::Frame& frame) override;
  void set_receiver(std::function<void(const radio::Frame&)> receiver) override;
  /// Frames the DDS layer delivered that did not fit the envelope (never a crash).
  [[nodiscard]] std::uint64_t malformed_frames() const { return malformed_; }

 private:
  class Listener;
  void on_data();

  Participant& participant_;
  int address_;
  radio::ReceiverSlot receiver_;
  std::unique_ptr<Listener> listener_;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  dds::ContentFilteredTopic* filtered_ = nullptr;
  std::atomic<std::uint64_t> malformed_{0};
};

}  // namespace centibots
