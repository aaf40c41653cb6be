// Every executable runs the same skeleton: bad flags and bad config give one clear line and
// exit status 2; SIGTERM is a clean shutdown that removes the participant's shared memory.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <thread>

#include "dds_test_support.hpp"
#include "process_test_support.hpp"

namespace centibots {
namespace {

using testing_support::line_count;
using testing_support::run_command;

const std::string kBin = CENTIBOTS_BIN_DIR;

std::string exe(const std::string& name) {
  // Executables with required flags get them, so that only the error under test remains.
  if (name == "robot_agent") return kBin + "/robot_agent --id 1";
  return kBin + "/" + name;
}

class EveryExecutable : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryExecutable, HelpExitsZero) {
  const auto r = run_command(exe(GetParam()) + " --help");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("--config"), std::string::npos);
  EXPECT_NE(r.out.find("--set"), std::string::npos);
}

TEST_P(EveryExecutable, UnknownFlagIsOneLineAndStatusTwo) {
  const auto r = run_command(exe(GetParam()) + " --no-such-flag");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1U) << r.err;
  EXPECT_NE(r.err.find("--no-such-flag"), std::string::npos) << r.err;
}

TEST_P(EveryExecutable, MalformedConfigFileIsOneLineNamingTheFile) {
  const std::string path = testing_support::temp_path("bad") + ".yaml";
  { std::ofstream(path) << "dds: {domain_id: [1,\n"; }
  const auto r = run_command(exe(GetParam()) + " --config " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1U) << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed YAML"), std::string::npos) << r.err;
}

TEST_P(EveryExecutable, BadValuesNameTheirKeyPath) {
  const std::string path = testing_support::temp_path("badvalues") + ".yaml";
  { std::ofstream(path) << "dds: {domain_id: 999}\nregistry: {lease_s: fast}\n"; }
  const auto r = run_command(exe(GetParam()) + " --config " + path + " --set radio.max_frames_per_s=-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1U) << r.err;
  for (const char* key : {"dds.domain_id", "registry.lease_s", "radio.max_frames_per_s"}) {
    EXPECT_NE(r.err.find(key), std::string::npos) << key << " not in: " << r.err;
  }
}

TEST_P(EveryExecutable, MissingConfigFileIsNamed) {
  const auto r = run_command(exe(GetParam()) + " --config /nonexistent/mission.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/mission.yaml: cannot open file"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Processes, EveryExecutable,
                         ::testing::Values("robot_agent", "dispatcher", "commander", "map_publisher", "spare",
                                           "sim_world", "centibots_list"));

TEST(RobotAgent, RequiresItsId) {
  const auto r = run_command(kBin + "/robot_agent --role explorer");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--id"), std::string::npos) << r.err;
}

TEST(ProcessSkeleton, SigtermIsACleanShutdownThatRemovesItsSharedMemory) {
  const int domain = testing_support::private_domain();
  const int participant_id = 77;
  const std::string log = testing_support::temp_path("robot") + ".log";
  const std::string cmd = kBin + "/robot_agent --id 5 --domain " + std::to_string(domain) +
                          " --participant-id " + std::to_string(participant_id) + " --log-file " + log + " --set robot_agent.body=false" +
                          " --set dds.shared_memory=true";  // off by default; this is the case that leaves files
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd + " 2>/dev/null").c_str(), nullptr);
    _exit(127);
  }
  const int port = 7400 + 250 * domain + 10 + 2 * participant_id;
  const std::string shm_port = "/dev/shm/fastrtps_port" + std::to_string(port);
  ASSERT_TRUE(testing_support::eventually([&] {
    return testing_support::slurp(log).find("up as explorer") != std::string::npos && std::filesystem::exists(shm_port);
  }));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_NE(testing_support::slurp(log).find("stopped cleanly"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(shm_port)) << shm_port << " left behind";
}

}  // namespace
}  // namespace centibots
