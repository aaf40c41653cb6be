// centibots_inject: failure injection for a multi-process run (issue 7). Reads the mission
// config's `mission.failures` (the same spec the in-process twin honours), follows
// sim_world's clock, and at each entry's sim time SIGKILLs the chosen processes of the run by
// pid (from the run folder's pids.tsv), appending each kill to kills.tsv, one flushed line.
//   centibots_inject --run-dir runs/latest --config mission.yaml [--discovery-server ...]
// scripts/launch --inject starts it with the run. Victims are chosen by
// twin::choose_victims among the ids the role was launched with, from the run's master seed,
// so a twin run with the same spec and seed kills the same robots.
// Not honoured here yet: drain_battery and radio_blackout (sim_world has no control for
// them); they are logged and skipped.
#include <signal.h>
#include <spdlog/fmt/fmt.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "centibots/services/process.hpp"
#include "centibots/twin/mission_config.hpp"

using namespace centibots;

namespace {

struct RunProc {
  std::string role;
  int id = 0;
  int pid = 0;
};

/// pids.tsv: role, id, pid, participant_id, log (a header line first).
std::vector<RunProc> read_pids(const std::string& path) {
  std::vector<RunProc> out;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream f(line);
    RunProc p;
    if (f >> p.role >> p.id >> p.pid) out.push_back(p);
  }
  return out;
}

bool running(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] != 'Z';
}

/// kills.tsv, shared with scripts/kill (wall_time_s, role, id, pid, reason); the sim time of
/// the kill is a sixth column. One line per kill, flushed before the next kill.
class KillLog {
 public:
  explicit KillLog(const std::string& path) {
    const bool fresh = !std::filesystem::exists(path);
    file_ = std::fopen(path.c_str(), "a");
    if (file_ != nullptr && fresh) put("wall_time_s\trole\tid\tpid\treason\tsim_s\n");
  }
  ~KillLog() {
    if (file_ != nullptr) std::fclose(file_);
  }
  KillLog(const KillLog&) = delete;
  KillLog& operator=(const KillLog&) = delete;
  [[nodiscard]] bool ok() const { return file_ != nullptr; }
  void kill(const RunProc& p, const std::string& reason, double sim_s) {
    const double wall_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    put(fmt::format("{:.3f}\t{}\t{}\t{}\t{}\t{:.3f}\n", wall_s, p.role, p.id, p.pid, reason, sim_s));
  }

 private:
  void put(const std::string& s) {
    std::fwrite(s.data(), 1, s.size(), file_);
    std::fflush(file_);
  }
  std::FILE* file_ = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  std::string run_dir;
  double clock_timeout_s = 120.0;
  twin::MissionConfig mission;
  ProcessDefinition def;
  def.kind = "centibots_inject";
  def.description = "Kill a run's processes at the sim times of the config's mission.failures.";
  def.add_flags = [&](CLI::App& app) {
    app.add_option("--run-dir", run_dir, "Run folder (pids.tsv; kills.tsv is appended)")->required();
    app.add_option("--clock-timeout", clock_timeout_s, "Wall seconds to wait for sim_world's clock")
        ->check(CLI::PositiveNumber);
  };
  def.read_config = [&](const YAML::Node& root, ConfigErrors& errors) {
    mission = twin::read_mission_config(root, errors);
  };
  def.run = [&](ProcessContext& ctx) {
    const std::string pids_path = run_dir + "/pids.tsv";
    if (!std::filesystem::exists(pids_path)) {
      ctx.log().error("{}: no such file (not a run folder?)", pids_path);
      return 2;
    }
    const auto& failures = mission.failures;
    std::vector<bool> done(failures.size(), false);
    for (std::size_t i = 0; i < failures.size(); ++i) {
      if (failures[i].kill) continue;
      ctx.log().warn("mission.failures[{}] ({}): not honoured in the multi-process path yet", i,
                     twin::describe(failures[i]));
      done[i] = true;
    }
    ctx.log().info("{} failures to inject, master seed {}", failures.size(), ctx.master_seed());
    KillLog kills(run_dir + "/kills.tsv");
    if (!kills.ok()) {
      ctx.log().error("{}/kills.tsv: cannot open for appending", run_dir);
      return 2;
    }
    SimClockWatcher watcher(ctx.participant());
    WallClock wall;
    const double clock_deadline = wall.now_s() + clock_timeout_s;
    while (!ctx.stop_requested()) {
      if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) {
        ctx.log().info("every failure injected");
        return 0;
      }
      const auto sample = watcher.latest();
      if (!sample) {
        if (wall.now_s() > clock_deadline) {
          ctx.log().error("no sim clock after {} s: is sim_world running?", clock_timeout_s);
          return 1;
        }
        wall.sleep_for(0.05, ctx.stop_flag());
        continue;
      }
      const double sim_s = sample->sim_time_s;
      for (std::size_t i = 0; i < failures.size(); ++i) {
        if (done[i] || sim_s < failures[i].at_s) continue;
        done[i] = true;
        const auto& k = *failures[i].kill;
        // Read now: robots launched after this tool started are in pids.tsv too.
        const auto procs = read_pids(pids_path);
        std::vector<int> ids;
        std::map<int, RunProc> by_id;
        for (const auto& p : procs) {
          if (p.role != k.role) continue;
          ids.push_back(p.id);
          by_id[p.id] = p;
        }
        const auto victims = twin::choose_victims(k.victims, ids, ctx.master_seed(), i);
        ctx.log().info("sim {:.3f} s: mission.failures[{}] {}: {} victims", sim_s, i, twin::describe(failures[i]),
                       victims.size());
        for (int id : victims) {
          const auto& p = by_id[id];
          if (!running(p.pid)) {
            ctx.log().warn("{} {} (pid {}) is already gone", p.role, p.id, p.pid);
            continue;
          }
          if (::kill(p.pid, SIGKILL) == 0) {
            kills.kill(p, fmt::format("centibots_inject failures[{}]", i), sim_s);
            ctx.log().info("killed {} {} pid {} at sim {:.3f} s", p.role, p.id, p.pid, sim_s);
          }
        }
      }
      wall.sleep_for(0.02, ctx.stop_flag());
    }
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
