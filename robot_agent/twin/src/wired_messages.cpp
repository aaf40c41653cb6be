#include "centibots/twin/wired_messages.hpp"

#include <opencv2/imgcodecs.hpp>

#include "centibots/robot/messages.hpp"

namespace centibots::twin {
using nlohmann::json;
namespace {
json pt(const dispatch::Point2& p) { return json::array({p.x_m, p.y_m}); }
dispatch::Point2 pt(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }
}  // namespace

Expected<MapOffer, std::string> encode_map(const OccupancyGrid& grid, std::uint32_t version, bool final) {
  if (grid.width() <= 0 || grid.height() <= 0) return unexpected(std::string("encode_map: empty grid"));
  // value + 1 as an 8-bit grey image: exact for every OccupancyGrid value (-1..100), and a
  // PNG of an office floor is a few kilobytes.
  cv::Mat img(grid.height(), grid.width(), CV_8UC1);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(grid.at({x, y}) + 1);
  MapOffer m;
  m.version = version;
  m.resolution_m = grid.resolution_m();
  m.origin_x_m = grid.origin_m().x();
  m.origin_y_m = grid.origin_m().y();
  m.width = grid.width();
  m.height = grid.height();
  m.final = final;
  if (!cv::imencode(".png", img, m.png)) return unexpected(std::string("encode_map: PNG encoding failed"));
  return m;
}

Expected<OccupancyGrid, std::string> decode_map(const MapOffer& offer) {
  if (offer.width <= 0 || offer.height <= 0 || !(offer.resolution_m > 0.0))
    return unexpected(std::string("map offer: bad size or resolution"));
  cv::Mat img;
  try {
    img = cv::imdecode(offer.png, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    img = cv::Mat();
  }
  if (img.empty()) return unexpected(std::string("map offer: the PNG does not decode"));
  if (img.cols != offer.width || img.rows != offer.height)
    return unexpected("map offer: the PNG is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                      ", the offer says " + std::to_string(offer.width) + "x" + std::to_string(offer.height));
  OccupancyGrid g(offer.width, offer.height, offer.resolution_m, {offer.origin_x_m, offer.origin_y_m});
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const int v = img.at<std::uint8_t>(y, x);
      if (v > OccupancyGrid::kOccupied + 1) return unexpected(std::string("map offer: cell value out of range"));
      g.set({x, y}, static_cast<std::int8_t>(v - 1));
    }
  return g;
}

void to_json(json& j, const MapRequest& m) { j = json{{"have", m.have_version}}; }
void from_json(const json& j, MapRequest& m) { m.have_version = j.at("have").get<std::uint32_t>(); }

void to_json(json& j, const MapOffer& m) {
  j = json{{"v", m.version}, {"res", m.resolution_m}, {"ox", m.origin_x_m}, {"oy", m.origin_y_m},
           {"w", m.width},   {"h", m.height},       {"png", json::binary(m.png)}, {"final", m.final}};
}
void from_json(const json& j, MapOffer& m) {
  m.version = j.at("v").get<std::uint32_t>();
  m.resolution_m = j.at("res").get<double>();
  m.origin_x_m = j.at("ox").get<double>();
  m.origin_y_m = j.at("oy").get<double>();
  m.width = j.at("w").get<int>();
  m.height = j.at("h").get<int>();
  m.png = j.at("png").get_binary();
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

void to_json(json& j, const TeamJobList& m) { j = json{{"team", m.team}, {"jobs", robot::jobs_json(m.jobs)}}; }
void from_json(const json& j, TeamJobList& m) {
  m.team = j.at("team").get<dispatch::TeamId>();
  m.jobs = robot::jobs_of(j.at("jobs"));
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

}  // namespace centibots::twin
