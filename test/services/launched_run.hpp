#pragma once
// Tests that launch a whole run with scripts/launch (the scenario tests): where the repository
// and this build's executables are, the launch command with the test's private Discovery
// Server port and DDS domain, and a run that is stopped by pid (scripts/stop) and whose
// domain's shared-memory files are cleaned whatever the test's outcome.
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "dds_test_support.hpp"
#include "process_test_support.hpp"

namespace centibots::testing_support {

inline const std::string kSource = CENTIBOTS_SOURCE_DIR;
inline const std::string kBin = CENTIBOTS_BIN_DIR;
/// The build directory scripts/launch takes (--build-dir): the parent of bin/.
inline std::string build_dir() { return std::filesystem::path(kBin).parent_path().string(); }

class LaunchedRun {
 public:
  /// `name`: the run folder (in the test's temp dir, emptied first); `ds_port_base`: this
  /// test's Discovery Server port range (private_ds_port); `args`: scripts/launch arguments
  /// beyond the run folder, build dir, port and domain (robots, config, --set ...).
  LaunchedRun(const std::string& name, int ds_port_base, const std::string& args)
      : dir_(temp_path(name)), domain_(private_domain()), ds_port_(private_ds_port(ds_port_base)) {
    std::filesystem::remove_all(dir_);
    const auto r = run_command(kSource + "/scripts/launch --run-dir " + dir_ + " --build-dir " + build_dir() +
                               " --ds-port " + std::to_string(ds_port_) + " --domain " + std::to_string(domain_) +
                               " " + args);
    launched_ = r.status == 0;
    launch_error_ = r.err;
  }
  ~LaunchedRun() {
    run_command(kSource + "/scripts/stop " + dir_);
    clean_domain_shm(domain_);
  }
  LaunchedRun(const LaunchedRun&) = delete;
  LaunchedRun& operator=(const LaunchedRun&) = delete;

  [[nodiscard]] bool launched() const { return launched_; }
  [[nodiscard]] const std::string& launch_error() const { return launch_error_; }
  [[nodiscard]] const std::string& dir() const { return dir_; }
  [[nodiscard]] int domain() const { return domain_; }
  [[nodiscard]] int ds_port() const { return ds_port_; }
  [[nodiscard]] std::string log(const std::string& name) const { return slurp(dir_ + "/logs/" + name + ".log"); }

  /// Polling reads whole files: once a second is plenty.
  static void pause() { std::this_thread::sleep_for(std::chrono::seconds(1)); }
  [[nodiscard]] bool wait_for_log(const std::string& name, const std::string& text, double timeout_s) const {
    return eventually([&] { return log(name).find(text) != std::string::npos; }, timeout_s, pause);
  }

 private:
  std::string dir_;
  int domain_;
  int ds_port_;
  bool launched_ = false;
  std::string launch_error_;
};

}  // namespace centibots::testing_support
