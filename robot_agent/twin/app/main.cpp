// centibots_twin: the in-process twin of the search-and-protect mission, as a tool.
// Parses the command line, runs the mission as fast as the CPU allows, streams the record
// (events.csv, events.jsonl, one flushed line per event) and prints a summary.
//
// --config FILE reads the same mission YAML as scripts/launch --config: mission (map,
// dispatchers, failures), dispatcher (mode, strategy) and sim_world.world.congestion; flags given on
// the command line win over the file.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/twin/twin.hpp"

using namespace centibots;

namespace {

dispatch::StrategyKind strategy_from(const std::string& s) {
  return s == "closest"     ? dispatch::StrategyKind::closest
         : s == "farthest"  ? dispatch::StrategyKind::farthest
         : s == "partition" ? dispatch::StrategyKind::partition
                            : dispatch::StrategyKind::clustering;
}

std::string strategy_name(dispatch::StrategyKind k) {
  switch (k) {
    case dispatch::StrategyKind::closest: return "closest";
    case dispatch::StrategyKind::farthest: return "farthest";
    case dispatch::StrategyKind::partition: return "partition";
    default: return "clustering";
  }
}

/// Applies the file's sections under the flags the user did not give.
bool apply_config_file(const std::string& path, const CLI::App& app, twin::TwinConfig& c) {
  std::string error;
  const auto root = load_yaml_file(path, error);
  if (!root) {
    std::cerr << "centibots_twin: " << error << '\n';
    return false;
  }
  ConfigErrors errors;
  const auto mission = twin::read_mission_config(*root, errors);
  std::optional<dispatch::DispatcherConfig> dc;
  if ((*root)["dispatcher"]) dc = dispatch::read_dispatcher_config((*root)["dispatcher"], "dispatcher", errors);
  std::optional<bool> congestion;
  const YAML::Node sw = (*root)["sim_world"];
  const YAML::Node w = sw && sw.IsMap() ? sw["world"] : YAML::Node();
  if (w && w.IsMap() && w["congestion"]) {
    try {
      congestion = w["congestion"].as<bool>();
    } catch (const YAML::Exception&) {
      errors.add("sim_world.world.congestion", "expected a boolean");
    }
  }
  if (!errors.empty()) {
    std::cerr << "centibots_twin: " << path << ":\n" << errors.to_string() << '\n';
    return false;
  }
  const auto given = [&](const char* flag) { return app.get_option(flag)->count() > 0; };
  if (mission.map && !given("--map")) c.map_yaml = *mission.map;
  if (!given("--dispatchers")) c.dispatchers = mission.dispatchers;
  if (mission.robots && !given("--robots")) c.robots = *mission.robots;
  if (!given("--max-sim")) c.max_sim_s = mission.max_sim_s;
  c.failures = mission.failures;
  const YAML::Node d = (*root)["dispatcher"];
  if (dc) c.dispatcher = *dc;
  if (dc && d.IsMap() && d["requeue_after_s"]) c.requeue_after_s = dc->requeue_after_s;
  // The mission keys the document sets win over TwinConfig's defaults (which serve the tests).
  const YAML::Node m = (*root)["mission"];
  const auto set = [&m](const char* key) { return m && m.IsMap() && m[key]; };
  if (set("connectivity_wait_s")) c.connectivity_wait_s = mission.connectivity_wait_s;
  if (set("report_carry_after_s")) c.report_carry_after_s = mission.report_carry_after_s;
  if (set("link_regain_after_s")) c.link_regain_after_s = mission.link_regain_after_s;
  if (set("link_post_hold_s")) c.link_post_hold_s = mission.link_post_hold_s;
  if (set("make_way_clearance_m")) c.make_way_clearance_m = mission.make_way_clearance_m;
  if (set("protect")) c.protect = mission.protect;
  if (set("protect_after_search")) c.protect_after_search = mission.protect_after_search;
  if (set("protect_hold_s")) c.protect_hold_s = mission.protect_hold_s;
  if (set("guard_fraction")) c.guard_fraction = mission.guard_fraction;
  if (dc && d.IsMap() && d["mode"] && !given("--mode")) c.mode = dc->mode;
  if (dc && d.IsMap() && d["strategy"] && !given("--strategy")) c.strategy = dc->strategy;
  if (congestion && !given("--congestion")) c.congestion = *congestion;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Centibots in-process twin: search and protect"};
  twin::TwinConfig c;
  std::string mode = "managed";
  std::string strategy = "clustering";
  std::string congestion = "on";
  std::optional<double> kill_fraction;
  std::string out_dir;
  std::string config_file;
  bool no_protect = false;
  bool json = false;
  app.add_option("--config", config_file, "mission YAML (mission, dispatcher, sim_world.world.congestion)");
  app.add_option("--map", c.map_yaml, "map_server YAML")->capture_default_str();
  app.add_option("--robots", c.robots, "robot count")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--dispatchers", c.dispatchers, "team dispatchers")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--mode", mode, "managed | auction")->check(CLI::IsMember({"managed", "auction"}));
  app.add_option("--strategy", strategy, "closest | farthest | clustering | partition")
      ->check(CLI::IsMember({"closest", "farthest", "clustering", "partition"}));
  app.add_option("--congestion", congestion, "on | off")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--seed", c.seed, "master seed")->capture_default_str();
  app.add_option("--kill-fraction", kill_fraction,
                 "shorthand for a failure: kill this fraction of the robots at --kill-at")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--kill-at", c.kill_at_s, "sim time of the kill, s")->capture_default_str();
  app.add_option("--max-sim", c.max_sim_s, "sim time limit, s")->capture_default_str();
  app.add_flag("--no-protect", no_protect, "stop when the search is complete");
  app.add_flag("--json", json, "also print a one-line JSON summary (last line)");
  app.add_flag("--brain-events", c.brain_events,
               "print the robots' events (jobs given back: why and where) to stderr");
  std::string timeline;
  app.add_option("--timeline", timeline,
                 "CSV of what every robot does each sim second (mode, act phase, position, job, radio hops to the base)");
  app.add_option("--out", out_dir, "folder for events.csv and events.jsonl (written while the run goes)");
  CLI11_PARSE(app, argc, argv);
  c.mode = mode == "auction" ? dispatch::DispatchMode::auction : dispatch::DispatchMode::managed;
  c.strategy = strategy_from(strategy);
  c.congestion = congestion == "on";
  if (!config_file.empty() && !apply_config_file(config_file, app, c)) return 2;
  mode = c.mode == dispatch::DispatchMode::auction ? "auction" : "managed";
  strategy = strategy_name(c.strategy);
  congestion = c.congestion ? "on" : "off";
  c.kill_fraction = kill_fraction;
  if (no_protect) c.protect = false;
  if (!out_dir.empty()) c.record_dir = out_dir;
  if (!timeline.empty()) c.timeline_csv = timeline;

  const auto r = twin::run_twin(c);
  if (!r) {
    std::cerr << "centibots_twin: " << r.error() << '\n';
    return 1;
  }
  for (const auto& f : r->failures_not_honoured) std::cerr << "centibots_twin: not honoured: " << f << '\n';
  const auto opt = [](const std::optional<double>& v) { return v ? std::to_string(*v) : std::string("-"); };
  std::cout << "robots " << c.robots << " dispatchers " << c.dispatchers << " mode " << mode
            << " strategy " << strategy << " congestion " << congestion << " seed " << c.seed << '\n'
            << "search jobs " << r->search_jobs_done << "/" << r->search_jobs << ", completed at "
            << opt(r->search_completion_s) << " s, done in the field at " << opt(r->search_done_in_field_s)
            << " s (lower bound " << r->lower_bound_s << " s)\n"
            << "ooi found at " << opt(r->ooi_found_s) << " s; guard posts " << r->guard_posts_occupied
            << "/" << r->guard_posts << " occupied at " << opt(r->protect_complete_s) << " s\n"
            << "robots killed " << r->robots_killed << ", dispatchers killed " << r->dispatchers_killed
            << ", batteries drained " << r->batteries_drained << "; events " << r->record.events().size()
            << "; sim " << r->sim_time_s << " s in " << r->wall_s << " s wall ("
            << (r->wall_s > 0 ? r->sim_time_s / r->wall_s : 0.0) << "x real time)\n"
            << "plans " << r->plans << " (" << r->plan_failures << " failed); final modes "
            << r->final_modes << '\n';
  if (json) {
    const double completion = r->search_completion_s.value_or(-1.0);
    nlohmann::json j{{"robots", c.robots},
                     {"dispatchers", c.dispatchers},
                     {"strategy", strategy},
                     {"mode", mode},
                     {"congestion", congestion},
                     {"seed", c.seed},
                     {"completion_s", completion},
                     {"done_in_field_s", r->search_done_in_field_s.value_or(-1.0)},
                     {"lower_bound_s", r->lower_bound_s},
                     {"ratio", r->lower_bound_s > 0 && completion > 0 ? completion / r->lower_bound_s : -1.0},
                     {"jobs_done", r->search_jobs_done},
                     {"jobs", r->search_jobs},
                     {"ooi_found_s", r->ooi_found_s ? *r->ooi_found_s : -1.0},
                     {"robots_killed", r->robots_killed},
                     {"dispatchers_killed", r->dispatchers_killed},
                     {"sim_s", r->sim_time_s},
                     {"wall_s", r->wall_s},
                     {"real_time_factor", r->wall_s > 0 ? r->sim_time_s / r->wall_s : 0.0}};
    std::cout << j.dump() << '\n';
  }
  return 0;
}
