// centibots_watch: prints services joining and leaving as it happens, one line each:
//   <wall time> JOIN|LEAVE kind/id name pid [reason]
// Runs until SIGINT/SIGTERM or --for seconds.
#include <spdlog/fmt/fmt.h>

#include <iostream>
#include <mutex>

#include "centibots/services/process.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  std::optional<double> run_for_s;
  ProcessDefinition def;
  def.kind = "centibots_watch";
  def.description = "Watch centibots services join and leave.";
  def.add_flags = [&](CLI::App& app) {
    app.add_option("--for", run_for_s, "Stop after this many seconds")->check(CLI::PositiveNumber);
  };
  def.run = [&](ProcessContext& ctx) {
    std::mutex out;
    WallClock wall;
    ctx.watch_registry([&](const RegistryChange& c) {
      std::lock_guard lock(out);
      std::cout << fmt::format("{:.3f} {} {} {} {}{}\n", wall.now_s(),
                               c.kind == RegistryChange::Kind::kJoined ? "JOIN " : "LEAVE", c.info.key(),
                               c.info.name, c.info.pid, c.reason.empty() ? "" : " " + c.reason)
                << std::flush;
    });
    if (run_for_s) wall.sleep_for(*run_for_s, ctx.stop_flag());
    else ctx.wait_for_stop();
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
