#pragma once
// The fused map on the infrastructure plane (issue 6: "publishes the OccupancyGrid ... with
// durability so a late joiner gets it"): one writer of msg::OccupancyGridMsg, RELIABLE,
// TRANSIENT_LOCAL, KEEP_LAST 1, so a viewer or service that joins later is sent the latest
// map at once. Its own publisher, because the QoS differs from every shared profile.
#include <centibots_idl/Map.h>

#include "centibots/services/participant.hpp"
#include "centibots/twin/wired_messages.hpp"

namespace centibots {

/// The topic's name (beside topic_names.hpp's until that lists it).
inline constexpr const char* kMapTopic = "centibots/map/occupancy_grid";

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
  dds::Publisher* publisher_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
};

/// The reader side's QoS (tests and viewers): what matches the writer and gets the latest.
dds::DataReaderQos map_reader_qos();

}  // namespace centibots
