#include "grid_topic.hpp"

#include <centibots_idl/MapPubSubTypes.h>

#include "centibots/services/topic_names.hpp"

namespace centibots {

GridTopic::GridTopic(Participant& participant) : participant_(participant) {
  auto* topic = participant.topic<msg::OccupancyGridMsgPubSubType>(topics::kOccupancyGrid);
  if (topic != nullptr) writer_ = participant.make_writer(topic, "map_grid_writer");
}

GridTopic::~GridTopic() { participant_.delete_writer(writer_); }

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

}  // namespace centibots
