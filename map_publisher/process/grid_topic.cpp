#include "grid_topic.hpp"

#include <centibots_idl/MapPubSubTypes.h>

namespace centibots {

GridTopic::GridTopic(Participant& participant) : participant_(participant) {
  auto* topic = participant.topic<msg::OccupancyGridMsgPubSubType>(kMapTopic);
  publisher_ = participant.get().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  if (topic == nullptr || publisher_ == nullptr) return;
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.data_sharing().off();
  // Payloads as large as the map, taken as needed rather than preallocated at the bound.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  writer_ = publisher_->create_datawriter(topic, qos);
}

GridTopic::~GridTopic() {
  if (publisher_ == nullptr) return;
  if (writer_ != nullptr) publisher_->delete_datawriter(writer_);
  participant_.get().delete_publisher(publisher_);
}

bool GridTopic::publish(const twin::MapOffer& offer, double stamp_s, std::uint64_t scans_fused) {
  if (writer_ == nullptr) return false;
  if (offer.cells_z.size() > static_cast<std::size_t>(msg::MAP_MAX_CELL_BYTES)) return false;
  msg::OccupancyGridMsg m;
  m.version(offer.version);
  m.stamp_s(stamp_s);
  m.final(offer.final);
  m.resolution_m(offer.resolution_m);
  m.origin_x_m(offer.origin_x_m);
  m.origin_y_m(offer.origin_y_m);
  m.width(offer.width);
  m.height(offer.height);
  m.scans_fused(scans_fused);
  m.cells_z(offer.cells_z);
  return writer_->write(&m);
}

dds::DataReaderQos map_reader_qos() {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.data_sharing().off();
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  return qos;
}

}  // namespace centibots
