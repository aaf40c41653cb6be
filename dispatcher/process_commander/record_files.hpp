#pragma once
// The commander's run record besides its event stream (issue 7, the report of a run): the
// map and TG the mission was planned on and the jobs of each stage (spare's placements),
// written into mission.record_dir as soon as they are known, so that a run killed in the
// middle still leaves what the report draws. Each file is written under a temporary name
// and renamed: a reader sees it whole or not at all.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "centibots/common/map_io.hpp"
#include "centibots/dispatch/job.hpp"
#include "centibots/spare/export.hpp"
#include "centibots/twin/map_fetch.hpp"

namespace centibots {

class RecordFiles {
 public:
  /// No folder (mission.record_dir unset): every write is a no-op.
  explicit RecordFiles(std::optional<std::string> dir) : dir_(std::move(dir)) {}

  /// `name` in the record folder, atomically; the error names the file.
  [[nodiscard]] std::optional<std::string> write_json(const std::string& name, const nlohmann::json& j) const {
    if (!dir_) return std::nullopt;
    std::error_code ec;
    std::filesystem::create_directories(*dir_, ec);
    const std::string path = *dir_ + "/" + name;
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      out << j.dump(1) << "\n";
      if (!out) return path + ": write failed";
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) return path + ": " + ec.message();
    return std::nullopt;
  }

  /// mission_map.yaml (+ .pgm): the grid the mission was planned on (the fused map when
  /// mapping), and tg.json: the commander's TG on it (vertices, edges with their skeleton
  /// cells; the format of spare_tool's tg.json).
  [[nodiscard]] std::optional<std::string> write_mission_map(const twin::MissionMap& map) const {
    if (!dir_) return std::nullopt;
    std::error_code ec;
    std::filesystem::create_directories(*dir_, ec);
    if (auto saved = save_map_server(map.grid, *dir_ + "/mission_map.yaml"); !saved)
      return *dir_ + "/mission_map.yaml: " + saved.error().to_string();
    nlohmann::json tg = spare::graph_to_json(map.tg->graph(), map.tg->facts());
    tg["map_version"] = map.version;
    tg["resolution_m"] = map.grid.resolution_m();
    tg["command_center_m"] = {map.command_center_m.x_m, map.command_center_m.y_m};
    return write_json("tg.json", tg);
  }

  /// One stage's jobs: id, kind, position, TG node, team.
  static nlohmann::json jobs_json(const std::vector<dispatch::Job>& jobs) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& j : jobs)
      out.push_back({{"id", j.id}, {"kind", std::string(dispatch::to_string(j.kind))}, {"x_m", j.position_m.x_m},
                     {"y_m", j.position_m.y_m}, {"node", j.node}, {"team", j.team}});
    return out;
  }

 private:
  std::optional<std::string> dir_;
};

}  // namespace centibots
