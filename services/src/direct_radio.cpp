#include "centibots/services/direct_radio.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Radio.h>
#include <centibots_idl/RadioPubSubTypes.h>

#include "centibots/services/radio_frame_convert.hpp"
#include "centibots/services/topic_names.hpp"

namespace centibots {

class DirectRadioTransport::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(DirectRadioTransport& t) : t_(t) {}
  void on_data_available(dds::DataReader*) override { t_.on_data(); }

 private:
  DirectRadioTransport& t_;
};

DirectRadioTransport::DirectRadioTransport(Participant& participant, int address)
    : participant_(participant), address_(address) {
  auto* topic = participant_.topic<msg::RadioFramePubSubType>(topics::kRadioDirect);
  writer_ = participant_.make_writer(topic, "radio_writer");
  filtered_ = participant_.filtered_topic(topic, std::string(topics::kRadioDirect) + "/to_" + std::to_string(address),
                                          /*destination*/ 4,
                                          {address, radio::kBroadcast});
  listener_ = std::make_unique<Listener>(*this);
  reader_ = participant_.make_reader(filtered_ != nullptr ? static_cast<dds::TopicDescription*>(filtered_) : topic,
                                     "radio_reader", listener_.get(), 1);
}

DirectRadioTransport::~DirectRadioTransport() {
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    participant_.delete_reader(reader_);
  }
  participant_.delete_writer(writer_);
  if (filtered_ != nullptr) participant_.get().delete_contentfilteredtopic(filtered_);
}

bool DirectRadioTransport::transmit(const radio::Frame& frame) {
  if (frame.body.size() > static_cast<std::size_t>(msg::RADIO_MAX_BODY_BYTES)) return false;
  auto m = to_dds_frame(frame);
  return writer_->write(&m);
}

void DirectRadioTransport::set_receiver(std::function<void(const radio::Frame&)> receiver) {
  receiver_.set(std::move(receiver));
}

void DirectRadioTransport::on_data() {
  msg::RadioFrame m;
  dds::SampleInfo info;
  while (reader_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    auto frame = from_dds_frame(m);
    if (!frame) {
      ++malformed_;
      continue;
    }
    // The filter already did this on the writer side; a writer without filtering support
    // (another vendor, an old version) may still send us everything.
    if (frame->destination != address_ && frame->destination != radio::kBroadcast) continue;
    receiver_.deliver(*frame);
  }
}

}  // namespace centibots
