// Integration (issue 2): scripts/launch starts 20 real processes behind a Discovery Server;
// every one appears in the registry; 3 robots are SIGKILLed and leave every view; stop ends
// the run with nothing left running.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "dds_test_support.hpp"
#include "launched_run.hpp"
#include "process_test_support.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::run_command;
using testing_support::slurp;

using testing_support::kBin;
using testing_support::kSource;

std::set<std::string> listed(const std::string& ds, int domain) {
  const auto r = run_command(kBin + "/centibots_list --json --listen 2 --log-level warn --discovery-server " + ds +
                             " --domain " + std::to_string(domain));
  std::set<std::string> keys;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) keys.insert(j["kind"].get<std::string>() + "/" + std::to_string(j["id"].get<int>()));
  }
  return keys;
}

TEST(LaunchIntegration, TwentyProcessesFindEachOtherAndKilledOnesLeave) {
  const int domain = testing_support::private_domain();
  const int ds_port = testing_support::private_ds_port(20000);
  const std::string ds = "127.0.0.1:" + std::to_string(ds_port);
  const std::string run_dir = testing_support::temp_path("launch_run");
  std::filesystem::remove_all(run_dir);
  const std::string build_dir = testing_support::build_dir();

  // 15 robots + sim_world, map_publisher, spare, commander, one dispatcher = 20 processes.
  auto r = run_command(kSource + "/scripts/launch --robots 15 --run-dir " + run_dir + " --build-dir " + build_dir +
                       " --ds-port " + std::to_string(ds_port) + " --domain " + std::to_string(domain) +
                       " --seed 7 --batch 5 --batch-pause 0.2 --set robot_agent.behaviour=idle");
  // Whatever fails below (or in the launch), what was started is stopped by pid; the stop
  // at the end is checked, this one only makes sure (scripts/stop twice is harmless).
  struct StopAtExit {
    std::string dir;
    ~StopAtExit() { run_command(kSource + "/scripts/stop " + dir); }
  } stop_at_exit{run_dir};
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> expected;
  for (int i = 0; i < 15; ++i) expected.insert("robot_agent/" + std::to_string(i));
  for (const char* s : {"sim_world/0", "map_publisher/0", "spare/0", "commander/0", "dispatcher/0"}) expected.insert(s);

  std::set<std::string> seen;
  EXPECT_TRUE(eventually([&] { return (seen = listed(ds, domain)) == expected; }, 90.0))
      << "listed " << seen.size() << " of " << expected.size();

  r = run_command(kSource + "/scripts/kill --run-dir " + run_dir + " --role robot_agent --id 3 --id 7 --id 11");
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> killed{"robot_agent/3", "robot_agent/7", "robot_agent/11"};
  // Every base-side view drops them (the services log each leave).
  for (const char* service : {"commander-0", "dispatcher-0", "map_publisher-0", "spare-0", "sim_world-0"}) {
    const std::string log = run_dir + "/logs/" + service + ".log";
    EXPECT_TRUE(eventually(
        [&] {
          const auto text = slurp(log);
          for (const auto& k : killed) {
            if (text.find("service left: " + k + " ") == std::string::npos) return false;
          }
          return true;
        },
        60.0))
        << service << " still lists a killed robot";
    // And nobody else left: no false removals.
    const auto text = slurp(log);
    std::size_t lefts = 0;
    for (auto p = text.find("service left:"); p != std::string::npos; p = text.find("service left:", p + 1)) ++lefts;
    EXPECT_EQ(lefts, killed.size()) << service;
  }
  std::set<std::string> after;
  for (const auto& k : expected) {
    if (!killed.contains(k)) after.insert(k);
  }
  EXPECT_TRUE(eventually([&] { return listed(ds, domain) == after; }, 30.0));
  EXPECT_NE(slurp(run_dir + "/kills.tsv").find("robot_agent\t7"), std::string::npos);

  r = run_command(kSource + "/scripts/stop " + run_dir);
  EXPECT_EQ(r.status, 0) << r.err;
  testing_support::clean_domain_shm(domain);  // ports of the centibots_list runs
  std::istringstream pids(slurp(run_dir + "/pids.tsv"));
  std::string line;
  std::getline(pids, line);  // header
  while (std::getline(pids, line)) {
    std::istringstream fields(line);
    std::string role, id, pid;
    fields >> role >> id >> pid;
    EXPECT_FALSE(testing_support::process_running(std::stoi(pid))) << role << " " << id << " still running";
  }
}

}  // namespace
}  // namespace centibots
