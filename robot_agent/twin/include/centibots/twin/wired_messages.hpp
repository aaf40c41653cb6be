#pragma once
// Messages of the command center's wired network (DESIGN.md, "Two planes"): among the
// base-station services only — map_publisher, spare, commander, dispatchers. Every message
// is idempotent or answered, so a lost or repeated one costs a retry, never a job:
//   any -> map_publisher   MapRequest            -> MapOffer (the grid, zlib-compressed)
//   commander -> spare     PlacementRequest      -> PlacementReply
//   commander -> dispatcher TeamJobList (the team's whole list so far; re-sent until reported)
//   dispatcher -> commander DispatcherReport every second (jobs known, completed ids)
//   any -> map_publisher   MappingStatusRequest  -> MappingStatus (is the map final yet?)
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/common/radio_kinds.hpp"
#include "centibots/dispatch/job.hpp"

namespace centibots::twin {

struct MapRequest {
  static constexpr std::uint16_t kKind = radio::kinds::kMapRequest;
  static constexpr const char* kName = "MapRequest";
  std::uint32_t have_version = 0;  ///< 0: none yet
};

struct MapOffer {
  static constexpr std::uint16_t kKind = radio::kinds::kMapOffer;
  static constexpr const char* kName = "MapOffer";
  std::uint32_t version = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  int width = 0;
  int height = 0;
  /// Cell values + 1 (0 unknown, 1..101 for 0..100), row-major from cell (0, 0), deflated.
  std::vector<std::uint8_t> cells_z;
  bool final = false;             ///< mapping is over (or the map was known)
};
/// Encodes/decodes the grid (lossless for the trinary values).
Expected<MapOffer, std::string> encode_map(const OccupancyGrid& grid, std::uint32_t version, bool final);
Expected<OccupancyGrid, std::string> decode_map(const MapOffer& offer);

struct PlacementRequest {
  static constexpr std::uint16_t kKind = radio::kinds::kPlacementRequest;
  static constexpr const char* kName = "PlacementRequest";
  std::uint32_t request = 0;
  std::string mission;  ///< "search" | "protect" | another weight set in spare's config
  int robots = 0;
  std::optional<dispatch::Point2> ooi_m;
};

struct PlacementReply {
  static constexpr std::uint16_t kKind = radio::kinds::kPlacementReply;
  static constexpr const char* kName = "PlacementReply";
  std::uint32_t request = 0;
  std::string mission;
  std::vector<dispatch::Placement> placements;  ///< OOI and backbone first (protect)
  std::string error;                            ///< non-empty: no placement
};

struct TeamJobList {
  static constexpr std::uint16_t kKind = radio::kinds::kTeamJobList;
  static constexpr const char* kName = "TeamJobList";
  dispatch::TeamId team = 0;
  std::vector<dispatch::Job> jobs;  ///< every job the commander gave this team so far
  /// The robots expected to prefer this team (TeamJobs::robots). On the wire: absent when
  /// not known; senders before it was optional wrote 0 then, which a dispatcher reads as an
  /// expectation of none and plans the same (for the robots that ask).
  std::optional<std::uint32_t> robots;
};

struct DispatcherReport {
  static constexpr std::uint16_t kKind = radio::kinds::kDispatcherReport;
  static constexpr const char* kName = "DispatcherReport";
  dispatch::TeamId team = 0;
  std::uint32_t jobs_known = 0;
  std::vector<dispatch::JobId> completed;
  std::uint32_t open = 0;
  std::uint32_t assigned = 0;
  std::uint32_t robots = 0;  ///< robots heard from recently
  std::uint32_t guard_posts_occupied = 0;
  std::uint64_t duplicate_completions = 0;
};

/// Asks map_publisher how mapping goes (the commander waits on it when mission.mapping).
struct MappingStatusRequest {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingStatusRequest;
  static constexpr const char* kName = "MappingStatusRequest";
  std::uint32_t request = 0;
};

/// map_publisher's answer. In fuse mode MapRequests are answered only once `final`, so a
/// service that fetches the map at start (spare, commander) gets the finished map.
struct MappingStatus {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingStatus;
  static constexpr const char* kName = "MappingStatus";
  std::uint32_t request = 0;
  bool fusing = false;  ///< false: a known map is offered (final from the start)
  bool final = false;   ///< mapping is over; MapRequests are answered
  std::uint32_t version = 0;
  std::uint64_t scans_fused = 0;
  std::uint32_t mappers_heard = 0;
  std::uint32_t mappers_done = 0;
  /// known (free or occupied) cells / all cells of the grid
  double known_fraction = 0.0;
  /// sim seconds since the first scan
  double mapping_s = 0.0;
  std::string end_reason;
};

void to_json(nlohmann::json& j, const MappingStatusRequest& m);
void from_json(const nlohmann::json& j, MappingStatusRequest& m);
void to_json(nlohmann::json& j, const MappingStatus& m);
void from_json(const nlohmann::json& j, MappingStatus& m);
void to_json(nlohmann::json& j, const MapRequest& m);
void from_json(const nlohmann::json& j, MapRequest& m);
void to_json(nlohmann::json& j, const MapOffer& m);
void from_json(const nlohmann::json& j, MapOffer& m);
void to_json(nlohmann::json& j, const PlacementRequest& m);
void from_json(const nlohmann::json& j, PlacementRequest& m);
void to_json(nlohmann::json& j, const PlacementReply& m);
void from_json(const nlohmann::json& j, PlacementReply& m);
void to_json(nlohmann::json& j, const TeamJobList& m);
void from_json(const nlohmann::json& j, TeamJobList& m);
void to_json(nlohmann::json& j, const DispatcherReport& m);
void from_json(const nlohmann::json& j, DispatcherReport& m);

}  // namespace centibots::twin
