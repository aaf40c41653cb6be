#pragma once
// Running real executables from tests: exit status, stdout and stderr captured in files.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace centibots::testing_support {

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + name + "." + std::to_string(::getpid());
}

/// Runs `command` with /bin/sh, waits for it.
inline CommandResult run_command(const std::string& command) {
  const std::string out = temp_path("out"), err = temp_path("err");
  const int raw = std::system((command + " > " + out + " 2> " + err + " < /dev/null").c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// True while `pid` runs; a zombie (exited, not yet reaped by its new parent) is not running.
inline bool process_running(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');
  if (paren == std::string::npos || paren + 2 >= text.size()) return false;
  return text[paren + 2] != 'Z';
}

/// Removes the shared-memory port files a test's domain left behind (a SIGKILLed process
/// leaves its ports; senders re-create ports of peers that already removed theirs). Only
/// unlocked ports of this domain's range are touched, so other runs are safe.
inline void clean_domain_shm(int domain) {
  std::system("fastdds shm clean > /dev/null 2>&1");
  const int first = 7400 + 250 * domain;
  for (int port = first; port < first + 250; ++port) {
    const std::string base = "/dev/shm/fastrtps_port" + std::to_string(port);
    if (std::ifstream(base + "_el").good()) continue;  // a live participant holds it
    std::remove(base.c_str());
    std::remove(("/dev/shm/sem.fastrtps_port" + std::to_string(port) + "_mutex").c_str());
  }
}

inline std::size_t line_count(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n');
}

/// The last `n` lines of `s`, for failure messages that would otherwise print a whole log.
inline std::string last_lines(const std::string& s, std::size_t n) {
  std::size_t pos = s.size();
  for (std::size_t seen = 0; pos > 0; --pos) {
    if (s[pos - 1] == '\n' && pos != s.size() && ++seen == n) break;
  }
  return s.substr(pos);
}

/// Processes a test started (stdout and stderr to a log each): SIGTERMed, reaped, and their
/// domain's shared memory cleaned when the test ends, whatever its outcome.
struct Spawned {
  int domain = 0;
  std::vector<pid_t> pids;
  ~Spawned() {
    for (pid_t p : pids) kill(p, SIGTERM);
    for (pid_t p : pids) waitpid(p, nullptr, 0);
    clean_domain_shm(domain);
  }
  pid_t spawn(const std::string& cmd, const std::string& log) {
    const pid_t pid = fork();
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c", ("exec " + cmd + " > " + log + " 2>&1").c_str(), nullptr);
      _exit(127);
    }
    pids.push_back(pid);
    return pid;
  }
};

}  // namespace centibots::testing_support
