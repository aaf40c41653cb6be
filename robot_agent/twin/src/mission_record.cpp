#include "centibots/twin/mission_record.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace centibots::twin {

namespace {
constexpr std::string_view kCsvHeader = "time_s,kind,robot,job,team,detail";
std::string opt(const std::optional<std::uint32_t>& v) { return v ? std::to_string(*v) : ""; }
}  // namespace

std::string_view to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kJobAssigned: return "job_assigned";
    case EventKind::kJobCompleted: return "job_completed";
    case EventKind::kJobRequeued: return "job_requeued";
    case EventKind::kRobotDeath: return "robot_death";
    case EventKind::kReplacement: return "replacement";
    case EventKind::kOoiFound: return "ooi_found";
    case EventKind::kStageChange: return "stage_change";
    case EventKind::kFailure: return "failure";
    case EventKind::kRadioLoad: return "radio_load";
  }
  return "?";
}

std::optional<EventKind> event_kind_from(std::string_view name) {
  for (auto k : {EventKind::kJobAssigned, EventKind::kJobCompleted, EventKind::kJobRequeued,
                 EventKind::kRobotDeath, EventKind::kReplacement, EventKind::kOoiFound,
                 EventKind::kStageChange, EventKind::kFailure, EventKind::kRadioLoad})
    if (to_string(k) == name) return k;
  return std::nullopt;
}

std::string csv_line(const MissionEvent& e) {
  std::ostringstream out;
  out << e.time_s << ',' << to_string(e.kind) << ',' << opt(e.robot) << ',' << opt(e.job) << ','
      << opt(e.team) << ',' << e.detail;
  return out.str();
}

std::string json_line(const MissionEvent& e) {
  nlohmann::json j{{"time_s", e.time_s}, {"kind", to_string(e.kind)}};
  if (e.robot) j["robot"] = *e.robot;
  if (e.job) j["job"] = *e.job;
  if (e.team) j["team"] = *e.team;
  if (!e.detail.empty()) j["detail"] = e.detail;
  return j.dump();
}

/// Two C streams written a whole line at a time and flushed after each: the line is in the
/// kernel when add() returns, so SIGKILL cannot lose it (a power cut could; no fsync per event).
class MissionRecord::Sink {
 public:
  Sink(std::FILE* csv, std::FILE* jsonl) : csv_(csv), jsonl_(jsonl) {}
  ~Sink() {
    std::fclose(csv_);
    std::fclose(jsonl_);
  }
  Sink(const Sink&) = delete;
  Sink& operator=(const Sink&) = delete;
  void write(const MissionEvent& e) {
    put(csv_, csv_line(e));
    put(jsonl_, json_line(e));
  }
  static void put(std::FILE* f, std::string line) {
    line += '\n';
    std::fwrite(line.data(), 1, line.size(), f);
    std::fflush(f);
  }

 private:
  std::FILE* csv_;
  std::FILE* jsonl_;
};

void MissionRecord::add(MissionEvent e) {
  if (sink_) sink_->write(e);
  events_.push_back(std::move(e));
}

std::size_t MissionRecord::count(EventKind kind) const {
  return static_cast<std::size_t>(
      std::count_if(events_.begin(), events_.end(), [&](const auto& e) { return e.kind == kind; }));
}

Expected<bool, std::string> MissionRecord::write_csv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return unexpected(path + ": cannot open for writing");
  out << kCsvHeader << '\n';
  for (const auto& e : events_) out << csv_line(e) << '\n';
  if (!out) return unexpected(path + ": write failed");
  return true;
}

Expected<bool, std::string> MissionRecord::write_jsonl(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return unexpected(path + ": cannot open for writing");
  for (const auto& e : events_) out << json_line(e) << '\n';
  if (!out) return unexpected(path + ": write failed");
  return true;
}

Expected<bool, std::string> MissionRecord::stream_to(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return unexpected(dir + ": cannot create: " + ec.message());
  const std::string csv_path = dir + "/events.csv", jsonl_path = dir + "/events.jsonl";
  std::FILE* csv = std::fopen(csv_path.c_str(), "w");
  if (csv == nullptr) return unexpected(csv_path + ": cannot open for writing");
  std::FILE* jsonl = std::fopen(jsonl_path.c_str(), "w");
  if (jsonl == nullptr) {
    std::fclose(csv);
    return unexpected(jsonl_path + ": cannot open for writing");
  }
  sink_ = std::make_shared<Sink>(csv, jsonl);
  Sink::put(csv, std::string(kCsvHeader));
  for (const auto& e : events_) sink_->write(e);
  return true;
}

Expected<RecordRead, std::string> read_record_jsonl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return unexpected(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  RecordRead out;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    const bool last = nl == std::string::npos || nl + 1 >= text.size();
    const std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    ++line_no;
    pos = nl == std::string::npos ? text.size() : nl + 1;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    std::optional<MissionEvent> e;
    if (!j.is_discarded() && j.is_object() && j.contains("time_s") && j.contains("kind") &&
        j["time_s"].is_number() && j["kind"].is_string()) {
      const auto k = event_kind_from(j["kind"].get<std::string>());
      try {
        if (!k) throw std::invalid_argument("kind");
        MissionEvent ev;
        ev.time_s = j["time_s"].get<double>();
        ev.kind = *k;
        if (j.contains("robot")) ev.robot = j["robot"].get<std::uint32_t>();
        if (j.contains("job")) ev.job = j["job"].get<std::uint32_t>();
        if (j.contains("team")) ev.team = j["team"].get<std::uint32_t>();
        if (j.contains("detail")) ev.detail = j["detail"].get<std::string>();
        e = ev;
      } catch (const std::exception&) {
        e.reset();  // a field of the wrong type: not a record event
      }
    }
    if (nl == std::string::npos || !e) {
      if (last) {
        out.dropped_torn_last_line = true;
        break;
      }
      return unexpected(path + ":" + std::to_string(line_no) + ": not a record event");
    }
    out.events.push_back(std::move(*e));
  }
  return out;
}

}  // namespace centibots::twin
