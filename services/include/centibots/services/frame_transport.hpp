#pragma once
// Frames straight over one DDS topic: every endpoint writes, and reads only what is for its
// address or broadcast. The direct radio (a real network) and the command center's wired
// network are this with different types and QoS. With `filter_at_writer` our key filter
// runs on the writer side, so an endpoint is not even sent what is not for it: the direct
// radio's many robots need that. The wired network's handful of base services do not, and
// there it would risk Fast DDS 2.9's writer-filter crash when a killed service's reader goes
// away during a write (Fast-DDS#4878, see topics::receiver_topic).
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <memory>
#include <string>

#include "centibots/common/radio.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/participant.hpp"

namespace centibots {

struct FrameTopic {
  const char* topic;
  const char* writer_profile;
  const char* reader_profile;
  std::size_t max_body_bytes;
  bool filter_at_writer;
};

/// Msg: a fastddsgen struct with source, destination, kind, sequence_number, sent_time_s,
/// body (the leading fields in that order: the filter reads destination at byte 4).
template <class Msg, class PubSub>
class DdsFrameTransport : public radio::Transport {
 public:
  DdsFrameTransport(Participant& participant, int address, FrameTopic spec)
      : participant_(participant), address_(address), spec_(spec) {
    auto* topic = participant_.topic<PubSub>(spec.topic);
    writer_ = participant_.make_writer(topic, spec.writer_profile);
    // Base-station services also take frames for all of them (robot status).
    std::vector<std::int32_t> accepted{address, radio::kBroadcast, radio::kNeighbours};
    if (radio::is_base_station(address)) accepted.push_back(radio::kAllBaseServices);
    if (spec.filter_at_writer) {
      filtered_ = participant_.filtered_topic(topic, std::string(spec.topic) + "/to_" + std::to_string(address),
                                              /*destination*/ 4, accepted);
    }
    listener_ = std::make_unique<Listener>(*this);
    reader_ = participant_.make_reader(filtered_ != nullptr ? static_cast<dds::TopicDescription*>(filtered_) : topic,
                                       spec.reader_profile, listener_.get(), 1);
  }
  ~DdsFrameTransport() override {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      participant_.delete_reader(reader_);
    }
    participant_.delete_writer(writer_);
    if (filtered_ != nullptr) participant_.get().delete_contentfilteredtopic(filtered_);
  }
  DdsFrameTransport(const DdsFrameTransport&) = delete;
  DdsFrameTransport& operator=(const DdsFrameTransport&) = delete;

  [[nodiscard]] int address() const override { return address_; }
  bool transmit(const radio::Frame& frame) override {
    if (frame.body.size() > spec_.max_body_bytes) return false;
    Msg m;
    m.source(frame.source);
    m.destination(frame.destination);
    m.kind(frame.kind);
    m.sequence_number(frame.sequence_number);
    m.sent_time_s(frame.sent_time_s);
    m.body(frame.body);
    return writer_->write(&m);
  }
  void set_receiver(std::function<void(const radio::Frame&)> receiver) override {
    receiver_.set(std::move(receiver));
  }
  /// Samples that could not be a frame (never a crash).
  [[nodiscard]] std::uint64_t malformed_frames() const { return malformed_; }

 private:
  class Listener final : public dds::DataReaderListener {
   public:
    explicit Listener(DdsFrameTransport& t) : t_(t) {}
    void on_data_available(dds::DataReader* reader) override { t_.on_data(reader); }

   private:
    DdsFrameTransport& t_;
  };

  /// The listener's reader: reader_ is not yet set while create_datareader matches writers
  /// that already send (the listener may fire before it returns).
  void on_data(dds::DataReader* reader) {
    Msg m;
    dds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (m.source() < 0 || !radio::is_destination(m.destination())) {
        ++malformed_;
        continue;
      }
      // Without writer-side filtering (or from a writer without our filter factory: another
      // vendor, a tool) we get every frame: keep ours.
      const bool for_all_base = m.destination() == radio::kAllBaseServices && radio::is_base_station(address_);
      if (m.destination() != address_ && !radio::is_broadcast(m.destination()) && !for_all_base) continue;
      radio::Frame f;
      f.source = m.source();
      f.destination = m.destination();
      f.kind = m.kind();
      f.sequence_number = m.sequence_number();
      f.sent_time_s = m.sent_time_s();
      f.body = std::move(m.body());
      receiver_.deliver(f);
    }
  }

  Participant& participant_;
  int address_;
  FrameTopic spec_;
  radio::ReceiverSlot receiver_;
  std::unique_ptr<Listener> listener_;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  dds::ContentFilteredTopic* filtered_ = nullptr;
  std::atomic<std::uint64_t> malformed_{0};
};

}  // namespace centibots
