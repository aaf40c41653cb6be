// centibots_sim_control: pauses, resumes or re-paces sim_world's clock, then waits until the
// published clock confirms it (exit 0), or gives up after --timeout (exit 1).
//   centibots_sim_control pause
//   centibots_sim_control resume
//   centibots_sim_control rtf 10        (sim seconds per wall second)
//   centibots_sim_control rtf max       (as fast as possible)
#include <spdlog/fmt/fmt.h>

#include <charconv>
#include <cmath>
#include <iostream>

#include "centibots/services/process.hpp"

using namespace centibots;

namespace {

/// The factor argument of `rtf`: a positive number or "max".
bool parse_factor(const std::string& text, SimControlCommand& c, std::string& error) {
  if (text == "max") return true;  // real_time_factor unset: as fast as possible
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v <= 0.0) {
    error = "rtf: expected a number > 0 or 'max', got '" + text + "'";
    return false;
  }
  c.real_time_factor = v;
  return true;
}

/// Does this clock sample show the command in effect?
bool confirms(const SimControlCommand& c, const SimClockSample& s) {
  switch (c.kind) {
    case SimControlCommand::Kind::kPause: return s.paused;
    case SimControlCommand::Kind::kResume: return !s.paused;
    case SimControlCommand::Kind::kSetFactor:
      return c.real_time_factor ? s.target_factor == *c.real_time_factor : s.target_factor < 0.0;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::string action;
  std::string factor;
  double timeout_s = 10.0;
  ProcessDefinition def;
  def.kind = "centibots_sim_control";
  def.description = "Pause, resume or change the real-time factor of sim_world's clock.";
  def.add_flags = [&](CLI::App& app) {
    app.add_option("action", action, "pause | resume | rtf")
        ->required()
        ->check(CLI::IsMember({"pause", "resume", "rtf"}));
    app.add_option("factor", factor, "For rtf: sim seconds per wall second (> 0), or 'max'");
    app.add_option("--timeout", timeout_s, "Wall seconds to wait for sim_world and its confirmation")
        ->check(CLI::PositiveNumber);
  };
  def.run = [&](ProcessContext& ctx) {
    SimControlCommand command;
    if (action == "pause") {
      command.kind = SimControlCommand::Kind::kPause;
    } else if (action == "resume") {
      command.kind = SimControlCommand::Kind::kResume;
    } else {
      command.kind = SimControlCommand::Kind::kSetFactor;
      std::string error = factor.empty() ? "rtf: missing the factor (a number > 0 or 'max')" : "";
      if (!error.empty() || !parse_factor(factor, command, error)) {
        std::cerr << error << "\n";
        return 2;
      }
    }
    SimClockWatcher watcher(ctx.participant());
    SimControlSender sender(ctx.participant());
    WallClock wall;
    const double deadline = wall.now_s() + timeout_s;
    if (!sender.wait_for_sim_world(timeout_s, ctx.stop_flag())) {
      std::cerr << fmt::format("no sim_world reads the control topic (waited {} s)\n", timeout_s);
      return 1;
    }
    const std::uint64_t before = watcher.samples_received();
    if (!sender.send(command, std::max(0.1, deadline - wall.now_s()))) {
      ctx.log().warn("the control request was not acknowledged yet; waiting for the clock");
    }
    // Confirmed by a clock sample received after the request went out.
    while (!ctx.stop_requested() && wall.now_s() < deadline) {
      const auto s = watcher.latest();
      if (s && watcher.samples_received() > before && confirms(command, *s)) {
        std::cout << fmt::format("sim {:.3f} s, {}, target factor {}\n", s->sim_time_s,
                                 s->paused ? "paused" : "running",
                                 s->target_factor < 0 ? std::string("max") : fmt::format("{}", s->target_factor));
        return 0;
      }
      wall.sleep_for(0.05, ctx.stop_flag());
    }
    std::cerr << "sim_world did not confirm the request on its clock\n";
    return 1;
  };
  return run_process(argc, argv, std::move(def));
}
