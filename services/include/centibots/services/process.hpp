#pragma once
// The one skeleton every executable runs (STYLE.md, "Every process has the same skeleton"):
// parse the command line, load and validate the config, construct, run, stop cleanly.
//
//   --help, --config FILE, --set key.path=value (repeatable), --log-level, --log-file,
//   --seed N, --participant-id N, --discovery-server ip:port[:id], --domain N
//
// Bad flags or config: one line on stderr naming the problem, exit status 2.
// SIGINT/SIGTERM: the stop flag is raised (by a thread in sigwait, never in a handler), run()
// returns, and RAII deletes the DDS entities and their shared memory.
#include <spdlog/logger.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "centibots/common/clock.hpp"
#include "centibots/common/radio.hpp"
#include "centibots/services/dds_clock.hpp"
#include "centibots/services/dds_config.hpp"
#include "centibots/services/participant.hpp"
#include "centibots/services/registry.hpp"

namespace centibots {

/// The sections of a config file that every process reads.
struct ServicesConfig {
  DdsConfig dds;
  RegistryConfig registry;
  ClockSource clock = ClockSource::kAuto;
  radio::RadioLimits radio;
  /// Master seed of the run; unset means one is drawn and logged.
  std::optional<std::uint64_t> seed;
};

struct ProcessDefinition;
int run_process_impl(int argc, char** argv, ProcessDefinition& definition);

class ProcessContext {
 public:
  [[nodiscard]] const std::string& kind() const { return kind_; }
  [[nodiscard]] spdlog::logger& log() { return *log_; }
  [[nodiscard]] std::shared_ptr<spdlog::logger> logger() { return log_; }
  [[nodiscard]] const ServicesConfig& services_config() const { return services_; }
  [[nodiscard]] const YAML::Node& config_root() const { return root_; }
  [[nodiscard]] std::uint64_t master_seed() const { return seed_; }
  Participant& participant() { return *participant_; }
  Clock& clock() { return clock_->clock(); }

  /// Starts announcing this process in the registry (kind is filled in).
  ServiceAnnouncer& announce(ServiceInfo info);
  /// A live view of the registry (base-side processes and tools only: a robot that watches
  /// every service costs O(N^2) matching).
  ServiceRegistry& watch_registry(ServiceRegistry::OnChange on_change = {});

  [[nodiscard]] bool stop_requested() const { return stop_.load(); }
  [[nodiscard]] const std::atomic<bool>& stop_flag() const { return stop_; }
  /// Blocks until a stop is requested.
  void wait_for_stop();
  /// Asks the process to stop (as a signal would).
  void request_stop();

 private:
  friend int run_process_impl(int argc, char** argv, ProcessDefinition& definition);
  std::string kind_;
  std::shared_ptr<spdlog::logger> log_;
  ServicesConfig services_;
  YAML::Node root_;
  std::uint64_t seed_ = 0;
  std::atomic<bool> stop_{false};
  std::mutex stop_mutex_;
  std::condition_variable stop_cv_;
  // Declaration order is teardown order in reverse: registry users go before the participant.
  std::unique_ptr<Participant> participant_;
  std::unique_ptr<ProcessClock> clock_;
  std::unique_ptr<ServiceRegistry> registry_;
  std::unique_ptr<ServiceAnnouncer> announcer_;
};

struct ProcessDefinition {
  std::string kind;
  std::string description;
  /// Adds the process's own flags (e.g. --id, --role).
  std::function<void(CLI::App&)> add_flags;
  /// Reads and validates the process's own config section(s) from the whole document;
  /// called after the flags are parsed and the overrides applied.
  std::function<void(const YAML::Node& root, ConfigErrors& errors)> read_config;
  /// Runs until ctx.stop_requested(); returns the exit status.
  std::function<int(ProcessContext& ctx)> run;
  /// Applies flag values to the config document before validation (e.g. --id into a key).
  std::function<void(YAML::Node& root)> flags_to_config;
};

int run_process(int argc, char** argv, ProcessDefinition definition);

/// A registry callback that logs every join and leave at info level, e.g.
///   service joined: robot_agent/17 robot-17 pid 4242
///   service left: robot_agent/17 robot-17 pid 4242 (lease expired)
/// (the discovery benchmark reads these lines from every base-side log).
ServiceRegistry::OnChange log_registry_changes(std::shared_ptr<spdlog::logger> log);

/// Reads the shared sections (dds, registry, clock, radio, seed) of a config document.
ServicesConfig read_services_config(const YAML::Node& root, ConfigErrors& errors);

}  // namespace centibots
