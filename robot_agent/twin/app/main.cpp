// centibots_twin: the in-process twin of the search-and-protect mission, as a tool.
// Parses the command line, runs the mission as fast as the CPU allows, writes the record
// (events.csv, events.jsonl) and prints a summary.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "centibots/twin/twin.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  CLI::App app{"Centibots in-process twin: search and protect"};
  twin::TwinConfig c;
  std::string mode = "managed";
  std::string strategy = "clustering";
  std::string congestion = "on";
  std::optional<double> kill_fraction;
  std::string out_dir;
  bool no_protect = false;
  bool json = false;
  app.add_option("--map", c.map_yaml, "map_server YAML")->capture_default_str();
  app.add_option("--robots", c.robots, "robot count")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--dispatchers", c.dispatchers, "team dispatchers")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--mode", mode, "managed | auction")->check(CLI::IsMember({"managed", "auction"}));
  app.add_option("--strategy", strategy, "closest | farthest | clustering | partition")
      ->check(CLI::IsMember({"closest", "farthest", "clustering", "partition"}));
  app.add_option("--congestion", congestion, "on | off")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--seed", c.seed, "master seed")->capture_default_str();
  app.add_option("--kill-fraction", kill_fraction, "fraction of robots killed at --kill-at")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--kill-at", c.kill_at_s, "sim time of the kill, s")->capture_default_str();
  app.add_option("--max-sim", c.max_sim_s, "sim time limit, s")->capture_default_str();
  app.add_flag("--no-protect", no_protect, "stop when the search is complete");
  app.add_flag("--json", json, "also print a one-line JSON summary (last line)");
  app.add_option("--out", out_dir, "folder for events.csv and events.jsonl");
  CLI11_PARSE(app, argc, argv);
  c.mode = mode == "auction" ? dispatch::DispatchMode::auction : dispatch::DispatchMode::managed;
  c.strategy = strategy == "closest"    ? dispatch::StrategyKind::closest
               : strategy == "farthest" ? dispatch::StrategyKind::farthest
               : strategy == "partition" ? dispatch::StrategyKind::partition
                                         : dispatch::StrategyKind::clustering;
  c.congestion = congestion == "on";
  c.kill_fraction = kill_fraction;
  c.protect = !no_protect;

  const auto r = twin::run_twin(c);
  if (!r) {
    std::cerr << "centibots_twin: " << r.error() << '\n';
    return 1;
  }
  if (!out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    for (const auto& w : {r->record.write_csv(out_dir + "/events.csv"),
                          r->record.write_jsonl(out_dir + "/events.jsonl")}) {
      if (!w) {
        std::cerr << "centibots_twin: " << w.error() << '\n';
        return 1;
      }
    }
  }
  const auto opt = [](const std::optional<double>& v) { return v ? std::to_string(*v) : std::string("-"); };
  std::cout << "robots " << c.robots << " dispatchers " << c.dispatchers << " mode " << mode
            << " strategy " << strategy << " congestion " << congestion << " seed " << c.seed << '\n'
            << "search jobs " << r->search_jobs_done << "/" << r->search_jobs << ", completed at "
            << opt(r->search_completion_s) << " s (lower bound " << r->lower_bound_s << " s)\n"
            << "ooi found at " << opt(r->ooi_found_s) << " s; guard posts " << r->guard_posts_occupied
            << "/" << r->guard_posts << " occupied at " << opt(r->protect_complete_s) << " s\n"
            << "robots killed " << r->robots_killed << "; events " << r->record.events().size()
            << "; sim " << r->sim_time_s << " s in " << r->wall_s << " s wall ("
            << (r->wall_s > 0 ? r->sim_time_s / r->wall_s : 0.0) << "x real time)\n"
            << "plans " << r->plans << " (" << r->plan_failures << " failed); final modes "
            << r->final_modes << '\n';
  if (json) {
    const double completion = r->search_completion_s.value_or(-1.0);
    std::cout << "{\"robots\": " << c.robots << ", \"strategy\": \"" << strategy
              << "\", \"mode\": \"" << mode << "\", \"congestion\": \"" << congestion
              << "\", \"completion_s\": " << completion << ", \"lower_bound_s\": "
              << r->lower_bound_s << ", \"ratio\": "
              << (r->lower_bound_s > 0 && completion > 0 ? completion / r->lower_bound_s : -1.0)
              << ", \"jobs_done\": " << r->search_jobs_done << ", \"jobs\": " << r->search_jobs
              << ", \"real_time_factor\": " << (r->wall_s > 0 ? r->sim_time_s / r->wall_s : 0.0)
              << "}\n";
  }
  return 0;
}
