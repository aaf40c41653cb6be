#pragma once
// The fused map on the infrastructure plane (issue 6: "publishes the OccupancyGrid ... with
// durability so a late joiner gets it"): one writer of msg::OccupancyGridMsg, RELIABLE,
// TRANSIENT_LOCAL, KEEP_LAST 1, so a viewer or service that joins later is sent the latest
// map at once (profiles map_grid_writer / map_grid_reader, topic topics::kOccupancyGrid).
#include <centibots_idl/Map.h>

#include "centibots/services/participant.hpp"
#include "centibots/twin/wired_messages.hpp"

namespace centibots {

class GridTopic {
 public:
  explicit GridTopic(Participant& participant);
  ~GridTopic();
  GridTopic(const GridTopic&) = delete;
  GridTopic& operator=(const GridTopic&) = delete;

  /// False when the writer could not be created (logged by the caller) or the write failed.
  bool publish(const twin::MapOffer& offer, double stamp_s, std::uint64_t scans_fused);
  [[nodiscard]] bool ok() const { return writer_ != nullptr; }

 private:
  Participant& participant_;
  dds::DataWriter* writer_ = nullptr;
};

}  // namespace centibots
