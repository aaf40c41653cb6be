#include "centibots/twin/mission_record.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

namespace centibots::twin {

std::string_view to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kJobAssigned: return "job_assigned";
    case EventKind::kJobCompleted: return "job_completed";
    case EventKind::kJobRequeued: return "job_requeued";
    case EventKind::kRobotDeath: return "robot_death";
    case EventKind::kReplacement: return "replacement";
    case EventKind::kOoiFound: return "ooi_found";
    case EventKind::kStageChange: return "stage_change";
  }
  return "?";
}

std::size_t MissionRecord::count(EventKind kind) const {
  return static_cast<std::size_t>(
      std::count_if(events_.begin(), events_.end(), [&](const auto& e) { return e.kind == kind; }));
}

namespace {
std::string opt(const std::optional<std::uint32_t>& v) { return v ? std::to_string(*v) : ""; }
}  // namespace

Expected<bool, std::string> MissionRecord::write_csv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return unexpected(path + ": cannot open for writing");
  out << "time_s,kind,robot,job,team,detail\n";
  for (const auto& e : events_)
    out << e.time_s << ',' << to_string(e.kind) << ',' << opt(e.robot) << ',' << opt(e.job) << ','
        << opt(e.team) << ',' << e.detail << '\n';
  if (!out) return unexpected(path + ": write failed");
  return true;
}

Expected<bool, std::string> MissionRecord::write_jsonl(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return unexpected(path + ": cannot open for writing");
  for (const auto& e : events_) {
    nlohmann::json j{{"time_s", e.time_s}, {"kind", to_string(e.kind)}};
    if (e.robot) j["robot"] = *e.robot;
    if (e.job) j["job"] = *e.job;
    if (e.team) j["team"] = *e.team;
    if (!e.detail.empty()) j["detail"] = e.detail;
    out << j.dump() << '\n';
  }
  if (!out) return unexpected(path + ": write failed");
  return true;
}

}  // namespace centibots::twin
