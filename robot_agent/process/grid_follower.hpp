#pragma once
// An explorer's map in a mission that starts from an unknown building (issue 6): the grid
// map_publisher fuses from the mappers' scans, read from its OccupancyGrid topic on the
// infrastructure plane (RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1: a robot that starts late
// still gets the latest map at once). The paper's searchers used the map the mappers built
// (section 2); with the building file they would know what nobody has seen yet.
#include <cstdint>
#include <optional>
#include <string>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/services/participant.hpp"

namespace centibots {

class GridFollower {
 public:
  explicit GridFollower(Participant& participant);
  ~GridFollower();
  GridFollower(const GridFollower&) = delete;
  GridFollower& operator=(const GridFollower&) = delete;

  [[nodiscard]] bool ok() const { return reader_ != nullptr; }

  struct Update {
    OccupancyGrid grid;
    std::uint32_t version = 0;
    bool final = false;
  };
  /// The newest map received since the last call, when it is newer than the last one
  /// returned (nullopt: none); an error when that sample does not decode.
  Expected<std::optional<Update>, std::string> take_newer();

 private:
  Participant& participant_;
  dds::DataReader* reader_ = nullptr;
  std::uint32_t version_ = 0;
};

}  // namespace centibots
