// Recorder durability (issue 7): the twin app streams its record line by line, so SIGKILLing
// it mid-run leaves a readable record: every line whole (but perhaps a torn last one, which
// the reader drops), events in sim-time order. The reader is read_record_jsonl (C++); the
// figure scripts read the same files with scripts/lib/figures/record.py.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "centibots/twin/mission_record.hpp"

namespace centibots::twin {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string temp_dir(const std::string& name) {
  const auto d = ::testing::TempDir() + name + "." + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(TwinRecord, KilledMidRunLeavesAReadableRecordInTimeOrder) {
  const std::string dir = temp_dir("twin_record");
  const std::string app = std::string(CENTIBOTS_BIN_DIR) + "/centibots_twin";
  const std::string map = std::string(CENTIBOTS_SOURCE_DIR) + "/config/buildings/office.yaml";
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string log = dir + "/app.log";
    execl("/bin/sh", "sh", "-c",
          ("exec " + app + " --map " + map + " --robots 20 --max-sim 3000 --seed 3 --out " + dir + " > " + log + " 2>&1")
              .c_str(),
          nullptr);
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  // Wait (bounded) until the run has recorded a good deal, then kill it without warning.
  const std::string jsonl = dir + "/events.jsonl";
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool exited = false;
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    if (std::filesystem::file_size(jsonl, ec) > 40000 && !ec) break;
    if (waitpid(pid, nullptr, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(exited) << "the run ended before it could be killed: " << slurp(dir + "/app.log");
  ::kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  const auto read = read_record_jsonl(jsonl);
  ASSERT_TRUE(read.has_value()) << read.error();
  ASSERT_GT(read->events.size(), 100U);
  for (std::size_t i = 1; i < read->events.size(); ++i)
    ASSERT_LE(read->events[i - 1].time_s, read->events[i].time_s) << "event " << i;
  // Nothing after the kill: the run was cut short, before the search completed.
  EXPECT_LT(read->events.back().time_s, 3000.0);

  // The CSV twin of it: a header, then whole 6-field lines (a torn last line aside).
  std::istringstream csv(slurp(dir + "/events.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time_s,kind,robot,job,team,detail");
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_GT(lines.size(), 100U);
  for (std::size_t i = 0; i + 1 < lines.size(); ++i)
    EXPECT_GE(std::count(lines[i].begin(), lines[i].end(), ','), 5) << "line " << i + 2 << ": " << lines[i];
}

TEST(TwinRecord, ReaderDropsATornLastLineAndRefusesAMalformedMiddleOne) {
  const std::string dir = temp_dir("twin_record_reader");
  MissionRecord rec;
  ASSERT_TRUE(rec.stream_to(dir).has_value());
  rec.add({1.0, EventKind::kJobAssigned, 3, 7, 0, "closest"});
  rec.add({2.5, EventKind::kJobCompleted, 3, 7, 0, ""});
  {
    std::ofstream torn(dir + "/events.jsonl", std::ios::app);
    torn << R"({"time_s": 3.0, "kind": "job_compl)";
  }
  auto r = read_record_jsonl(dir + "/events.jsonl");
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_TRUE(r->dropped_torn_last_line);
  ASSERT_EQ(r->events.size(), 2U);
  EXPECT_EQ(r->events[0], rec.events()[0]);
  EXPECT_EQ(r->events[1], rec.events()[1]);

  std::ofstream(dir + "/bad.jsonl") << "{\"time_s\": 1, \"kind\": \"job_assigned\"}\nnot json\n{\"time_s\": 2, \"kind\": \"ooi_found\"}\n";
  const auto bad = read_record_jsonl(dir + "/bad.jsonl");
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().find("bad.jsonl:2"), std::string::npos) << bad.error();
  EXPECT_FALSE(read_record_jsonl(dir + "/missing.jsonl").has_value());
}

TEST(TwinRecord, StreamedFilesEqualTheWholeRecordWrittenAtTheEnd) {
  const std::string dir = temp_dir("twin_record_same");
  MissionRecord rec;
  rec.add({0.0, EventKind::kStageChange, {}, {}, {}, "search"});
  ASSERT_TRUE(rec.stream_to(dir).has_value());
  rec.add({1.0, EventKind::kFailure, {}, {}, {}, "kill robot_agent ids 1: 1"});
  rec.add({2.0, EventKind::kRadioLoad, {}, {}, {}, "frames_sent=3 bytes_sent=4"});
  ASSERT_TRUE(rec.write_jsonl(dir + "/whole.jsonl").has_value());
  ASSERT_TRUE(rec.write_csv(dir + "/whole.csv").has_value());
  EXPECT_EQ(slurp(dir + "/events.jsonl"), slurp(dir + "/whole.jsonl"));
  EXPECT_EQ(slurp(dir + "/events.csv"), slurp(dir + "/whole.csv"));
}

}  // namespace
}  // namespace centibots::twin
