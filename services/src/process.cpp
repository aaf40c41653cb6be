#include "centibots/services/process.hpp"

#include <pthread.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <random>
#include <thread>

namespace centibots {

namespace {

/// Blocks SIGINT/SIGTERM (and SIGUSR2, our own wake-up) in every thread created from now on;
/// one thread takes them with sigwait. Nothing runs in a signal handler.
class SignalWaiter {
 public:
  explicit SignalWaiter(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    sigaddset(&set_, SIGUSR2);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
    thread_ = std::thread([this] {
      while (true) {
        int sig = 0;
        if (sigwait(&set_, &sig) != 0) continue;
        if (sig == SIGUSR2 && done_) return;
        if (sig != SIGUSR2) on_signal_(sig);
      }
    });
  }
  ~SignalWaiter() {
    done_ = true;
    pthread_kill(thread_.native_handle(), SIGUSR2);
    thread_.join();
  }
  SignalWaiter(const SignalWaiter&) = delete;
  SignalWaiter& operator=(const SignalWaiter&) = delete;

 private:
  sigset_t set_{};
  std::function<void(int)> on_signal_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

std::shared_ptr<spdlog::logger> make_logger(const std::string& name, const std::string& level,
                                            const std::optional<std::string>& file) {
  std::vector<spdlog::sink_ptr> sinks;
  sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  if (file) sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(*file, false));
  auto logger = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
  logger->set_level(spdlog::level::from_str(level));
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e [%n] %^%l%$ %v");
  logger->flush_on(spdlog::level::trace);  // a SIGKILLed process keeps its last lines
  spdlog::set_default_logger(logger);
  return logger;
}

int fail_usage(const std::string& kind, const std::string& message) {
  std::cerr << kind << ": error: " << message << "\n";
  return 2;
}

}  // namespace

ServicesConfig read_services_config(const YAML::Node& root, ConfigErrors& errors) {
  ServicesConfig c;
  {
    ConfigReader r(root["dds"], "dds", errors);
    c.dds = read_dds_config(r);
  }
  {
    ConfigReader r(root["registry"], "registry", errors);
    c.registry = read_registry_config(r);
  }
  {
    ConfigReader r(root["radio"], "radio", errors);
    int max_body = static_cast<int>(c.radio.max_body_bytes);
    r.get("max_body_bytes", max_body);
    r.get("max_frames_per_s", c.radio.max_frames_per_s);
    r.get("burst_frames", c.radio.burst_frames);
    r.require(max_body > 0 && max_body <= 8192, "max_body_bytes", "must be in (0, 8192], got " + std::to_string(max_body));
    r.require(c.radio.max_frames_per_s > 0, "max_frames_per_s", "must be > 0");
    r.require(c.radio.burst_frames >= 1, "burst_frames", "must be >= 1");
    c.radio.max_body_bytes = static_cast<std::size_t>(std::max(1, max_body));
  }
  if (const auto n = root["clock"]) {
    const auto text = n.IsScalar() ? n.Scalar() : std::string("?");
    if (text == "auto") c.clock = ClockSource::kAuto;
    else if (text == "wall") c.clock = ClockSource::kWall;
    else if (text == "sim") c.clock = ClockSource::kSim;
    else errors.add("clock", "must be one of auto|wall|sim, got '" + text + "'");
  }
  if (const auto n = root["seed"]) {
    try {
      c.seed = n.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      errors.add("seed", "expected a non-negative integer, got '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'");
    }
  }
  return c;
}

ServiceAnnouncer& ProcessContext::announce(ServiceInfo info) {
  info.kind = kind_;
  info.pid = static_cast<int>(::getpid());
  char host[256] = {0};
  ::gethostname(host, sizeof(host) - 1);
  info.host = host;
  info.started_wall_s = WallClock().now_s();
  announcer_ = std::make_unique<ServiceAnnouncer>(*participant_, std::move(info), services_.registry);
  return *announcer_;
}

ServiceRegistry& ProcessContext::watch_registry(ServiceRegistry::OnChange on_change) {
  registry_ = std::make_unique<ServiceRegistry>(*participant_, services_.registry, std::move(on_change));
  return *registry_;
}

void ProcessContext::wait_for_stop() {
  std::unique_lock lock(stop_mutex_);
  stop_cv_.wait(lock, [this] { return stop_.load(); });
}

void ProcessContext::request_stop() {
  {
    std::lock_guard lock(stop_mutex_);
    stop_ = true;
  }
  stop_cv_.notify_all();
  if (clock_) clock_->clock().wake_all();
}

int run_process_impl(int argc, char** argv, ProcessDefinition& def) {
  CLI::App app{def.description, def.kind};
  std::optional<std::string> config_file;
  std::vector<std::string> overrides;
  std::string log_level = "info";
  std::optional<std::string> log_file;
  std::optional<std::uint64_t> seed;
  std::optional<int> participant_id;
  std::optional<std::string> discovery_server;
  std::optional<int> domain;
  app.add_option("--config", config_file, "YAML config file (a mission file or a process's sections)");
  app.add_option("--set", overrides, "Override a config key: key.path=value (repeatable)");
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error|critical|off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.add_option("--log-file", log_file, "Also log to this file");
  app.add_option("--seed", seed, "Master seed of the run (overrides the config's seed)");
  app.add_option("--participant-id", participant_id, "Explicit DDS participant id (unique per host)");
  app.add_option("--discovery-server", discovery_server, "Fast DDS Discovery Server, ip:port[:id]; 'none' for simple discovery");
  app.add_option("--domain", domain, "DDS domain id");
  if (def.add_flags) def.add_flags(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    return fail_usage(def.kind, std::string(e.what()) + " (see --help)");
  }

  YAML::Node root(YAML::NodeType::Map);
  if (config_file) {
    std::string error;
    auto loaded = load_yaml_file(*config_file, error);
    if (!loaded) return fail_usage(def.kind, error);
    root = *loaded;
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) return fail_usage(def.kind, *config_file + ": top level must be a mapping of sections");
  }
  for (const auto& o : overrides) {
    if (auto err = apply_override(root, o)) return fail_usage(def.kind, *err);
  }
  // Flag sugar for the most common keys, applied as overrides so validation sees them.
  if (seed) root["seed"] = *seed;
  if (participant_id) root["dds"]["participant_id"] = *participant_id;
  if (discovery_server) root["dds"]["discovery_server"] = *discovery_server;
  if (domain) root["dds"]["domain_id"] = *domain;
  if (def.flags_to_config) def.flags_to_config(root);

  ConfigErrors errors;
  ServicesConfig services = read_services_config(root, errors);
  if (def.read_config) def.read_config(root, errors);
  if (!errors.empty()) {
    const auto& all = errors.all();
    std::string line = (config_file ? *config_file + ": " : std::string()) + all.front().path + ": " + all.front().message;
    if (all.size() > 1) line += " (and " + std::to_string(all.size() - 1) + " more: " + [&] {
      std::string rest;
      for (std::size_t i = 1; i < all.size(); ++i) rest += (i > 1 ? "; " : "") + all[i].path + ": " + all[i].message;
      return rest;
    }() + ")";
    return fail_usage(def.kind, line);
  }

  ProcessContext ctx;
  ctx.kind_ = def.kind;
  ctx.services_ = services;
  ctx.root_ = root;
  ctx.seed_ = services.seed.value_or(std::random_device{}() | (static_cast<std::uint64_t>(std::random_device{}()) << 32U));
  // Signals are blocked before any DDS thread exists, so every thread inherits the mask.
  SignalWaiter signals([&ctx](int sig) {
    spdlog::info("signal {} received: stopping", sig);
    ctx.request_stop();
  });
  std::string logger_name = def.kind;
  if (const auto id = root["_process_name"]) logger_name = id.as<std::string>(def.kind);
  ctx.log_ = make_logger(logger_name, log_level, log_file);
  ctx.log_->info("starting: pid {}, master seed {}{}", ::getpid(), ctx.seed_,
                 services.seed ? "" : " (drawn; pass --seed to repeat)");

  auto participant = Participant::create(services.dds, logger_name);
  if (!participant) {
    ctx.log_->error("{}", participant.error());
    return 1;
  }
  ctx.participant_ = std::move(participant).value();
  ctx.clock_ = std::make_unique<ProcessClock>(*ctx.participant_, services.clock);

  int status = 0;
  try {
    status = def.run(ctx);
  } catch (const std::exception& e) {
    ctx.log_->critical("stopped by an unexpected error: {}", e.what());
    status = 1;
  }
  ctx.request_stop();
  ctx.announcer_.reset();
  ctx.registry_.reset();
  ctx.clock_.reset();
  ctx.participant_.reset();
  ctx.log_->info("stopped cleanly (status {})", status);
  ctx.log_->flush();
  return status;
}

ServiceRegistry::OnChange log_registry_changes(std::shared_ptr<spdlog::logger> log) {
  return [log = std::move(log)](const RegistryChange& c) {
    if (c.kind == RegistryChange::Kind::kJoined) {
      log->info("service joined: {} {} pid {}", c.info.key(), c.info.name, c.info.pid);
    } else {
      log->info("service left: {} {} pid {} ({})", c.info.key(), c.info.name, c.info.pid, c.reason);
    }
  };
}

int run_process(int argc, char** argv, ProcessDefinition definition) {
  return run_process_impl(argc, argv, definition);
}

}  // namespace centibots
