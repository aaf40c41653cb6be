// centibots_list: the live services, like `ros2 node list` — kind, id, name, team, radio,
// pid and age. Listens for one lease so every live service has had time to heartbeat.
#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "centibots/services/process.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  double listen_s = 2.5;
  bool as_json = false;
  std::optional<std::string> kind_filter;
  ProcessDefinition def;
  def.kind = "centibots_list";
  def.description = "List the live centibots services.";
  def.add_flags = [&](CLI::App& app) {
    app.add_option("--listen", listen_s, "Seconds to listen for heartbeats before printing")->check(CLI::PositiveNumber);
    app.add_flag("--json", as_json, "Print one JSON object per service, one per line");
    app.add_option("--kind", kind_filter, "Only services of this kind");
  };
  def.run = [&](ProcessContext& ctx) {
    auto& registry = ctx.watch_registry();
    WallClock wall;
    wall.sleep_for(listen_s, ctx.stop_flag());
    auto entries = registry.list();
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
      return std::tie(a.info.kind, a.info.id) < std::tie(b.info.kind, b.info.id);
    });
    const double now_wall = wall.now_s();
    std::size_t shown = 0;
    if (!as_json) std::cout << fmt::format("{:<14} {:>5} {:<16} {:>5} {:<15} {:>8} {:>9}\n", "KIND", "ID", "NAME", "TEAM", "RADIO", "PID", "AGE_S");
    for (const auto& e : entries) {
      const auto& i = e.info;
      if (kind_filter && i.kind != *kind_filter) continue;
      ++shown;
      const double age = now_wall - i.started_wall_s;
      if (as_json) {
        nlohmann::json j{{"kind", i.kind}, {"id", i.id}, {"name", i.name}, {"team", i.team},
                         {"capabilities", i.capabilities}, {"radio", to_string(i.radio_location)},
                         {"radio_id", i.radio_id}, {"pid", i.pid}, {"host", i.host}, {"age_s", age}};
        std::cout << j.dump() << "\n";
      } else {
        std::cout << fmt::format("{:<14} {:>5} {:<16} {:>5} {:<15} {:>8} {:>9.1f}\n", i.kind, i.id, i.name,
                                 i.team < 0 ? std::string("-") : std::to_string(i.team),
                                 to_string(i.radio_location), i.pid, age);
      }
    }
    if (!as_json) std::cout << shown << " services\n";
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
