#include "centibots/twin/wired_messages.hpp"

#include <zlib.h>

#include <cstdint>
#include <limits>

#include "centibots/robot/messages.hpp"

namespace centibots::twin {
using nlohmann::json;
namespace {
json pt(const dispatch::Point2& p) { return json::array({p.x_m, p.y_m}); }
dispatch::Point2 pt(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }
/// A JSON integer in [0, 2^32), else none: get<std::uint32_t> would take -3 for 4294967293,
/// 2.5 for 2 and 2^32 for 0.
std::optional<std::uint32_t> count_of(const json& v) {
  constexpr auto kMax = std::numeric_limits<std::uint32_t>::max();
  if (v.is_number_unsigned() && v.get<std::uint64_t>() <= kMax)
    return static_cast<std::uint32_t>(v.get<std::uint64_t>());
  if (v.is_number_integer() && v.get<std::int64_t>() >= 0 && v.get<std::int64_t>() <= std::int64_t{kMax})
    return static_cast<std::uint32_t>(v.get<std::int64_t>());
  return std::nullopt;
}
}  // namespace

Expected<MapOffer, std::string> encode_map(const OccupancyGrid& grid, std::uint32_t version, bool final) {
  if (grid.width() <= 0 || grid.height() <= 0) return unexpected(std::string("encode_map: empty grid"));
  // value + 1 as bytes, deflated: exact for every OccupancyGrid value (-1..100), and an
  // office floor is a few kilobytes.
  std::vector<std::uint8_t> raw(grid.cell_count());
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<std::uint8_t>(grid.data()[i] + 1);
  MapOffer m;
  m.version = version;
  m.resolution_m = grid.resolution_m();
  m.origin_x_m = grid.origin_m().x();
  m.origin_y_m = grid.origin_m().y();
  m.width = grid.width();
  m.height = grid.height();
  m.final = final;
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  m.cells_z.resize(size);
  if (compress2(m.cells_z.data(), &size, raw.data(), static_cast<uLong>(raw.size()), Z_BEST_SPEED) != Z_OK)
    return unexpected(std::string("encode_map: deflate failed"));
  m.cells_z.resize(size);
  return m;
}

Expected<OccupancyGrid, std::string> decode_map(const MapOffer& offer) {
  if (offer.width <= 0 || offer.height <= 0 || offer.width > 100000 || offer.height > 100000 ||
      !(offer.resolution_m > 0.0))
    return unexpected(std::string("map offer: bad size or resolution"));
  OccupancyGrid g(offer.width, offer.height, offer.resolution_m, {offer.origin_x_m, offer.origin_y_m});
  std::vector<std::uint8_t> raw(g.cell_count());
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &size, offer.cells_z.data(), static_cast<uLong>(offer.cells_z.size())) != Z_OK ||
      size != raw.size())
    return unexpected(std::string("map offer: the cells do not inflate to width x height"));
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] > OccupancyGrid::kOccupied + 1) return unexpected(std::string("map offer: cell value out of range"));
    g.data()[i] = static_cast<std::int8_t>(raw[i] - 1);
  }
  return g;
}

void to_json(json& j, const MapRequest& m) { j = json{{"have", m.have_version}}; }
void from_json(const json& j, MapRequest& m) { m.have_version = j.at("have").get<std::uint32_t>(); }

void to_json(json& j, const MapOffer& m) {
  j = json{{"v", m.version}, {"res", m.resolution_m}, {"ox", m.origin_x_m}, {"oy", m.origin_y_m},
           {"w", m.width},   {"h", m.height},       {"cells", json::binary(m.cells_z)}, {"final", m.final}};
}
void from_json(const json& j, MapOffer& m) {
  m.version = j.at("v").get<std::uint32_t>();
  m.resolution_m = j.at("res").get<double>();
  m.origin_x_m = j.at("ox").get<double>();
  m.origin_y_m = j.at("oy").get<double>();
  m.width = j.at("w").get<int>();
  m.height = j.at("h").get<int>();
  m.cells_z = j.at("cells").get_binary();
  m.final = j.at("final").get<bool>();
}

void to_json(json& j, const PlacementRequest& m) {
  j = json{{"req", m.request}, {"mission", m.mission}, {"robots", m.robots}};
  if (m.ooi_m) j["ooi"] = pt(*m.ooi_m);
}
void from_json(const json& j, PlacementRequest& m) {
  m.request = j.at("req").get<std::uint32_t>();
  m.mission = j.at("mission").get<std::string>();
  m.robots = j.at("robots").get<int>();
  m.ooi_m.reset();
  if (j.contains("ooi")) m.ooi_m = pt(j.at("ooi"));
}

void to_json(json& j, const PlacementReply& m) {
  json a = json::array();
  for (const auto& p : m.placements) a.push_back(json::array({p.node, p.position_m.x_m, p.position_m.y_m}));
  j = json{{"req", m.request}, {"mission", m.mission}, {"placements", a}, {"error", m.error}};
}
void from_json(const json& j, PlacementReply& m) {
  m.request = j.at("req").get<std::uint32_t>();
  m.mission = j.at("mission").get<std::string>();
  m.error = j.at("error").get<std::string>();
  m.placements.clear();
  for (const auto& e : j.at("placements"))
    m.placements.push_back({e.at(0).get<dispatch::NodeId>(), {e.at(1).get<double>(), e.at(2).get<double>()}});
}

void to_json(json& j, const TeamJobList& m) {
  j = json{{"team", m.team}, {"jobs", robot::jobs_json(m.jobs)}};
  if (m.robots) j["robots"] = *m.robots;
}
void from_json(const json& j, TeamJobList& m) {
  m.team = j.at("team").get<dispatch::TeamId>();
  m.jobs = robot::jobs_of(j.at("jobs"));
  m.robots.reset();
  const auto it = j.find("robots");
  if (it == j.end()) return;
  m.robots = count_of(*it);
  // A type_error, as nlohmann's own: the radio drops the frame as malformed and logs why.
  if (!m.robots)
    throw json::type_error::create(302, "TeamJobList.robots: must be a count in [0, 2^32), got " + it->dump(), &j);
}

void to_json(json& j, const DispatcherReport& m) {
  j = json{{"team", m.team},       {"known", m.jobs_known}, {"done", m.completed},
           {"open", m.open},       {"assigned", m.assigned}, {"robots", m.robots},
           {"posts", m.guard_posts_occupied}, {"dup", m.duplicate_completions}};
}
void from_json(const json& j, DispatcherReport& m) {
  m.team = j.at("team").get<dispatch::TeamId>();
  m.jobs_known = j.at("known").get<std::uint32_t>();
  m.completed = j.at("done").get<std::vector<dispatch::JobId>>();
  m.open = j.at("open").get<std::uint32_t>();
  m.assigned = j.at("assigned").get<std::uint32_t>();
  m.robots = j.at("robots").get<std::uint32_t>();
  m.guard_posts_occupied = j.at("posts").get<std::uint32_t>();
  m.duplicate_completions = j.at("dup").get<std::uint64_t>();
}

void to_json(json& j, const MappingStatusRequest& m) { j = json{{"r", m.request}}; }
void from_json(const json& j, MappingStatusRequest& m) { m.request = j.at("r").get<std::uint32_t>(); }

void to_json(json& j, const MappingStatus& m) {
  j = json{{"r", m.request},          {"fusing", m.fusing},          {"final", m.final},
           {"v", m.version},          {"scans", m.scans_fused},      {"heard", m.mappers_heard},
           {"done", m.mappers_done},  {"known", m.known_fraction},   {"t", m.mapping_s},
           {"why", m.end_reason}};
}
void from_json(const json& j, MappingStatus& m) {
  m.request = j.at("r").get<std::uint32_t>();
  m.fusing = j.at("fusing").get<bool>();
  m.final = j.at("final").get<bool>();
  m.version = j.at("v").get<std::uint32_t>();
  m.scans_fused = j.at("scans").get<std::uint64_t>();
  m.mappers_heard = j.at("heard").get<std::uint32_t>();
  m.mappers_done = j.at("done").get<std::uint32_t>();
  m.known_fraction = j.at("known").get<double>();
  m.mapping_s = j.at("t").get<double>();
  m.end_reason = j.at("why").get<std::string>();
}

}  // namespace centibots::twin
