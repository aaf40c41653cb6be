#pragma once
// The relayed radio transport: frames go up to sim_world's radio medium, which delivers each
// one only where a multi-hop route of in-range radios exists (DESIGN.md, "Radio plane").
// Star topology: one uplink reader (sim_world), and each receiver reads its deliveries on its
// own downlink topic (topics::receiver_topic), so it matches only sim_world's writer for it.
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "centibots/common/radio.hpp"
#include "centibots/services/participant.hpp"

namespace centibots {

class SimRadioTransport final : public radio::Transport {
 public:
  SimRadioTransport(Participant& participant, int address);
  ~SimRadioTransport() override;
  SimRadioTransport(const SimRadioTransport&) = delete;
  SimRadioTransport& operator=(const SimRadioTransport&) = delete;

  [[nodiscard]] int address() const override { return address_; }
  bool transmit(const radio::Frame& frame) override;
  void set_receiver(std::function<void(const radio::Frame&)> receiver) override;
  [[nodiscard]] std::uint64_t malformed_frames() const { return malformed_; }

 private:
  class Listener;
  void on_data(dds::DataReader* reader);

  Participant& participant_;
  int address_;
  radio::ReceiverSlot receiver_;
  std::unique_ptr<Listener> listener_;
  dds::DataWriter* writer_ = nullptr;
  std::vector<dds::DataReader*> readers_;
  std::mutex on_data_mutex_;
  std::atomic<std::uint64_t> malformed_{0};
};

}  // namespace centibots
