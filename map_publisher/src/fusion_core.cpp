#include "centibots/mapping/fusion_core.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace centibots::mapping {

FusionCore::FusionCore(LogOddsMap map, FusionEndParams end) : map_(std::move(map)), end_(end) {}

Expected<FuseResult, MappingError> FusionCore::on_scan(const ScanMessage& scan, double now_s) {
  auto r = map_.fuse(scan);
  if (!r) return r;
  MapperRecord& m = mappers_[scan.robot];
  m.last_heard_s = now_s;
  if (*r == FuseResult::kFused) {
    ++m.scans_fused;
    ++changes_;
    if (!first_scan_s_) first_scan_s_ = now_s;
    if (m.done_scans && !m.complete) refresh_complete(scan.robot);
  }
  return r;
}

void FusionCore::refresh_complete(std::uint32_t robot) {
  MapperRecord& m = mappers_[robot];
  if (!m.done_scans) return;
  // Counting is enough when every fused scan is below done_scans (always: a mapper numbers
  // its scans from 0 and says done after the last one); check the ids when it is not.
  bool all = m.scans_fused >= *m.done_scans;
  if (all && m.scans_fused > *m.done_scans) {
    for (std::uint32_t s = 0; s < *m.done_scans && all; ++s) all = map_.has_fused({robot, s});
  }
  m.complete = all;
}

bool FusionCore::on_robot_at(const Eigen::Vector2d& position_m, double body_radius_m) {
  if (over_ || map_.mark_body(position_m, body_radius_m) == 0) return false;
  ++changes_;
  return true;
}

MapperDoneAck FusionCore::on_done(const MapperDone& done, double now_s) {
  MapperRecord& m = mappers_[done.robot];
  m.last_heard_s = now_s;
  m.done_scans = done.scans_sent;
  m.done_reason = done.reason;
  if (!m.done_heard_s) m.done_heard_s = now_s;
  refresh_complete(done.robot);
  return MapperDoneAck{done.robot, m.complete, over_};
}

std::size_t FusionCore::complete_mappers() const {
  std::size_t n = 0;
  for (const auto& [id, m] : mappers_) n += m.complete;
  return n;
}

bool FusionCore::update_end(const std::set<std::uint32_t>& live, double now_s) {
  if (over_) return true;
  if (end_.max_mapping_s && first_scan_s_ && now_s - *first_scan_s_ >= *end_.max_mapping_s) {
    over_ = true;
    end_reason_ = "max_mapping_s reached";
    return true;
  }
  const auto enough = static_cast<std::size_t>(std::max(1, end_.min_mappers));
  bool all_complete = complete_mappers() >= enough;
  bool all_done = live.size() >= enough;
  double last_done_s = 0.0;
  for (std::uint32_t id : live) {
    const auto it = mappers_.find(id);
    const bool done = it != mappers_.end() && it->second.done_heard_s;
    all_done = all_done && done;
    if (done) last_done_s = std::max(last_done_s, *it->second.done_heard_s);
    if (it == mappers_.end() || !it->second.complete) all_complete = false;
  }
  if (all_complete) {
    over_ = true;
    end_reason_ = "every mapper done";
    return true;
  }
  if (all_done && end_.done_grace_s && now_s - last_done_s >= *end_.done_grace_s) {
    over_ = true;
    // Named only now, once: update_end runs every loop of the publisher.
    std::string missing;
    for (std::uint32_t id : live) {
      const MapperRecord& m = mappers_.at(id);
      if (m.complete) continue;
      missing += (missing.empty() ? "" : ", ") + std::to_string(id) + " (" +
                 std::to_string(*m.done_scans - std::min(*m.done_scans, m.scans_fused)) + ")";
    }
    end_reason_ = "every mapper done " + std::to_string(std::lround(*end_.done_grace_s)) +
                  " s ago; scans still on the way from mapper " + missing;
    return true;
  }
  return false;
}

namespace {

Expected<bool, MappingError> write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) return unexpected(MappingError{MappingError::Kind::kIoFailed, tmp, "cannot open for writing"});
    f << text;
    if (!f) return unexpected(MappingError{MappingError::Kind::kIoFailed, tmp, "write failed"});
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    return unexpected(MappingError{MappingError::Kind::kIoFailed, path, "rename from .tmp failed"});
  return true;
}

}  // namespace

Expected<bool, MappingError> FusionCore::save(const std::string& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return unexpected(MappingError{MappingError::Kind::kIoFailed, dir, "cannot create: " + ec.message()});
  nlohmann::json j;
  j["version"] = 1;
  j["changes"] = changes_;
  j["over"] = over_;
  j["end_reason"] = end_reason_;
  j["first_scan_s"] = first_scan_s_ ? nlohmann::json(*first_scan_s_) : nlohmann::json();
  nlohmann::json ms = nlohmann::json::array();
  for (const auto& [id, m] : mappers_) {
    ms.push_back({{"robot", id},
                  {"scans_fused", m.scans_fused},
                  {"last_heard_s", m.last_heard_s},
                  {"done_scans", m.done_scans ? nlohmann::json(*m.done_scans) : nlohmann::json()},
                  {"done_reason", m.done_reason},
                  {"complete", m.complete}});
  }
  j["mappers"] = ms;
  // The map first: mappers.json never claims more than the map state on disk holds (a crash
  // between the two leaves the older mappers.json, which a mapper's retransmission corrects).
  if (auto r = map_.save_state(dir + "/fusion.state"); !r) return r;
  return write_atomically(dir + "/mappers.json", j.dump(1));
}

Expected<bool, MappingError> FusionCore::load(const std::string& dir) {
  const std::string state = dir + "/fusion.state";
  const std::string book = dir + "/mappers.json";
  if (!std::filesystem::exists(state)) return false;
  LogOddsMap map = map_;
  if (auto r = map.load_state(state); !r) return unexpected(r.error());
  std::map<std::uint32_t, MapperRecord> mappers;
  std::optional<double> first;
  std::uint64_t changes = map.fused_count();
  bool over = false;
  std::string reason;
  if (std::filesystem::exists(book)) {
    std::ifstream f(book);
    const auto j = nlohmann::json::parse(f, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      return unexpected(MappingError{MappingError::Kind::kCorruptState, book, "not a JSON object"});
    try {
      changes = std::max<std::uint64_t>(changes, j.at("changes").get<std::uint64_t>());
      over = j.at("over").get<bool>();
      reason = j.at("end_reason").get<std::string>();
      if (!j.at("first_scan_s").is_null()) first = j.at("first_scan_s").get<double>();
      for (const auto& m : j.at("mappers")) {
        MapperRecord r;
        r.last_heard_s = m.at("last_heard_s").get<double>();
        if (!m.at("done_scans").is_null()) r.done_scans = m.at("done_scans").get<std::uint32_t>();
        r.done_reason = m.at("done_reason").get<std::string>();
        mappers[m.at("robot").get<std::uint32_t>()] = r;
      }
    } catch (const nlohmann::json::exception& e) {
      return unexpected(MappingError{MappingError::Kind::kCorruptState, book, std::string("bad field: ") + e.what()});
    }
  }
  // Fused counts come from the map's ids (the truth), not from the book.
  for (std::uint32_t robot : map.fused_robots()) mappers[robot];
  for (auto& [robot, r] : mappers) r.scans_fused = static_cast<std::uint32_t>(map.fused_count_of(robot));
  map_ = std::move(map);
  mappers_ = std::move(mappers);
  first_scan_s_ = first;
  changes_ = changes;
  over_ = over;
  end_reason_ = reason;
  for (auto& [robot, r] : mappers_) refresh_complete(robot);
  return true;
}

}  // namespace centibots::mapping
