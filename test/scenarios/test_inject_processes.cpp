// Failure injection in the multi-process path (issue 7): scripts/launch --inject starts
// centibots_inject with a mission config whose failures name sim times; the chosen robot
// processes die at or after those sim times (never before), the others live, and kills.tsv
// says who died at which sim time.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "centibots/services/dds_clock.hpp"
#include "centibots/services/participant.hpp"
#include "launched_run.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::slurp;

struct Row {
  std::map<std::string, std::string> f;
};

/// A TSV file with a header line, as rows keyed by column name.
std::vector<Row> read_tsv(const std::string& path) {
  std::vector<Row> rows;
  std::istringstream in(slurp(path));
  std::string line;
  std::vector<std::string> header;
  if (std::getline(in, line)) {
    std::istringstream h(line);
    for (std::string c; std::getline(h, c, '\t');) header.push_back(c);
  }
  while (std::getline(in, line)) {
    std::istringstream l(line);
    Row r;
    std::size_t i = 0;
    for (std::string c; std::getline(l, c, '\t') && i < header.size(); ++i) r.f[header[i]] = c;
    rows.push_back(r);
  }
  return rows;
}

TEST(InjectProcesses, RobotsDieAtTheirSimTimeAndKillsTsvSaysSo) {
  const std::string config = testing_support::temp_path("inject_run.yaml");
  constexpr double kFirstAt = 6.0, kSecondAt = 9.0;
  std::ofstream(config) << "mission:\n  failures:\n"
                        << "    - {at_s: " << kFirstAt << ", kill: {role: robot_agent, ids: [1, 4]}}\n"
                        << "    - {at_s: " << kSecondAt << ", kill: {role: robot_agent, ids: [2]}}\n"
                        << "    - {at_s: 7, radio_blackout: {x_m: 0, y_m: 0, radius_m: 3, for_s: 5}}\n";
  const testing_support::LaunchedRun run("inject_run", 21000,
                                         "--robots 6 --seed 5 --batch 6 --config " + config +
                                             " --inject --set robot_agent.behaviour=idle");
  ASSERT_TRUE(run.launched()) << run.launch_error();
  const std::string& run_dir = run.dir();
  const int ds_port = run.ds_port();

  std::map<int, int> robot_pid;
  for (const auto& row : read_tsv(run_dir + "/pids.tsv"))
    if (row.f.at("role") == "robot_agent") robot_pid[std::stoi(row.f.at("id"))] = std::stoi(row.f.at("pid"));
  ASSERT_EQ(robot_pid.size(), 6U);

  // Watch the sim clock as the injector does: before a failure's sim time its victims live.
  DdsConfig dds = testing_support::private_dds_config();
  dds.discovery_server = parse_discovery_server("127.0.0.1:" + std::to_string(ds_port));
  auto participant = Participant::create(dds, "inject-observer");
  ASSERT_TRUE(participant.has_value()) << participant.error();
  SimClockWatcher watcher(**participant);
  const auto sim_s = [&] { return watcher.latest() ? watcher.latest()->sim_time_s : -1.0; };
  const std::set<int> victims{1, 2, 4};
  bool seen_before_first = false;
  ASSERT_TRUE(eventually(
      [&] {
        const double t = sim_s();
        // Sampled clock then pids: a pid dead while the clock read earlier was below its
        // failure's time would be a kill before its time.
        if (t >= 0 && t < kFirstAt - 0.5) {
          seen_before_first = true;
          for (int id : {1, 4}) {
            EXPECT_TRUE(testing_support::process_running(robot_pid[id])) << "robot " << id << " at sim " << t;
          }
        }
        if (t >= 0 && t < kSecondAt - 0.5) {
          EXPECT_TRUE(testing_support::process_running(robot_pid[2])) << "at sim " << t;
        }
        for (int id : victims)
          if (testing_support::process_running(robot_pid[id])) return false;
        return true;
      },
      180.0))
      << "victims still running at sim " << sim_s() << "\n" << slurp(run_dir + "/logs/centibots_inject-0.log");
  EXPECT_TRUE(seen_before_first) << "the clock was never seen before the first failure";
  for (const auto& [id, pid] : robot_pid)
    if (!victims.contains(id)) {
      EXPECT_TRUE(testing_support::process_running(pid)) << "robot " << id << " died";
    }

  const auto kills = read_tsv(run_dir + "/kills.tsv");
  ASSERT_EQ(kills.size(), victims.size()) << slurp(run_dir + "/kills.tsv");
  for (const auto& k : kills) {
    EXPECT_EQ(k.f.at("role"), "robot_agent");
    const int id = std::stoi(k.f.at("id"));
    EXPECT_TRUE(victims.contains(id));
    EXPECT_EQ(std::stoi(k.f.at("pid")), robot_pid[id]);
    EXPECT_GE(std::stod(k.f.at("sim_s")), id == 2 ? kSecondAt : kFirstAt);
    EXPECT_GT(std::stod(k.f.at("wall_time_s")), 0.0);
  }
  // The blackout is not honoured by processes yet, and says so.
  EXPECT_NE(slurp(run_dir + "/logs/centibots_inject-0.log").find("not honoured"), std::string::npos);
}

}  // namespace
}  // namespace centibots
