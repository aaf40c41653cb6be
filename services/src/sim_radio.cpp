#include "centibots/services/sim_radio.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Body.h>
#include <centibots_idl/BodyPubSubTypes.h>
#include <centibots_idl/Radio.h>
#include <centibots_idl/RadioPubSubTypes.h>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/radio_frame_convert.hpp"
#include "centibots/services/topic_names.hpp"

namespace centibots {

class SimRadioTransport::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(SimRadioTransport& t) : t_(t) {}
  void on_data_available(dds::DataReader* r) override { t_.on_data(r); }

 private:
  SimRadioTransport& t_;
};

SimRadioTransport::SimRadioTransport(Participant& participant, int address)
    : participant_(participant), address_(address) {
  auto* up = participant_.topic<msg::RadioFramePubSubType>(topics::kRadioUplink);
  writer_ = participant_.make_writer(up, "radio_writer");
  listener_ = std::make_unique<Listener>(*this);
  // Our deliveries come on our own topic; a base-station service also hears, on a second
  // topic, the broadcasts that reached the command center (receiver kAllBaseServices).
  std::vector<int> receivers{address};
  if (radio::is_base_station(address)) receivers.push_back(radio::kAllBaseServices);
  for (int receiver : receivers) {
    auto* down = participant_.topic<msg::RadioDeliveryPubSubType>(topics::receiver_topic(topics::kRadioDownlink, receiver));
    readers_.push_back(participant_.make_reader(down, "radio_reader", listener_.get(), 1));
  }
}

SimRadioTransport::~SimRadioTransport() {
  for (auto* reader : readers_) {
    if (reader == nullptr) continue;
    reader->set_listener(nullptr);
    participant_.delete_reader(reader);
  }
  participant_.delete_writer(writer_);
}

bool SimRadioTransport::transmit(const radio::Frame& frame) {
  if (frame.body.size() > static_cast<std::size_t>(msg::RADIO_MAX_BODY_BYTES)) return false;
  auto m = to_dds_frame(frame);
  return writer_->write(&m);
}

void SimRadioTransport::set_receiver(std::function<void(const radio::Frame&)> receiver) {
  receiver_.set(std::move(receiver));
}

void SimRadioTransport::on_data(dds::DataReader* reader) {
  // A base service has two readers: its receiver is called from one of them at a time,
  // as it was when there was one.
  std::lock_guard lock(on_data_mutex_);
  msg::RadioDelivery m;
  dds::SampleInfo info;
  while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    const bool for_us = m.receiver() == address_ ||
                        (m.receiver() == radio::kAllBaseServices && radio::is_base_station(address_));
    if (!for_us || m.source() < 0 || !radio::is_destination(m.destination())) {
      ++malformed_;
      continue;
    }
    radio::Frame f;
    f.source = m.source();
    f.destination = m.destination();
    f.kind = m.kind();
    f.sequence_number = m.sequence_number();
    f.sent_time_s = m.sent_time_s();
    f.body = m.body();
    receiver_.deliver(f);
  }
}

}  // namespace centibots
