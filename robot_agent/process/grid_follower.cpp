#include "grid_follower.hpp"

#include <centibots_idl/MapPubSubTypes.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "centibots/services/topic_names.hpp"
#include "centibots/twin/wired_messages.hpp"

namespace centibots {

GridFollower::GridFollower(Participant& participant) : participant_(participant) {
  auto* topic = participant.topic<msg::OccupancyGridMsgPubSubType>(topics::kOccupancyGrid);
  if (topic != nullptr) reader_ = participant.make_reader(topic, "map_grid_reader", nullptr, 1);
}

GridFollower::~GridFollower() { participant_.delete_reader(reader_); }

Expected<std::optional<GridFollower::Update>, std::string> GridFollower::take_newer() {
  if (reader_ == nullptr) return std::optional<Update>{};
  std::optional<msg::OccupancyGridMsg> newest;
  msg::OccupancyGridMsg m;
  dds::SampleInfo info;
  while (reader_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data && (!newest || m.version() > newest->version())) newest = m;
  }
  if (!newest || newest->version() <= version_) return std::optional<Update>{};
  twin::MapOffer offer;
  offer.version = newest->version();
  offer.resolution_m = newest->resolution_m();
  offer.origin_x_m = newest->origin_x_m();
  offer.origin_y_m = newest->origin_y_m();
  offer.width = static_cast<int>(newest->width());
  offer.height = static_cast<int>(newest->height());
  offer.cells_z = newest->cells_z();
  offer.final = newest->final();
  auto grid = twin::decode_map(offer);
  if (!grid) return unexpected("fused map v" + std::to_string(offer.version) + ": " + grid.error());
  version_ = offer.version;
  return std::optional<Update>(Update{std::move(*grid), offer.version, offer.final});
}

}  // namespace centibots
