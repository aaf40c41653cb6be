#include "centibots/spare/spare_config.hpp"

namespace centibots::spare {

void read_config(ConfigReader& r, SpareConfig& c) {
  // One camera range for the added-vertex spacing, c5 and the coverage.
  std::optional<double> range;
  r.get("sensor_range_m", range);
  if (range) c.graph.sensor_range_m = c.costs.sensor_range_m = *range;
  {
    ConfigReader g = r.child("graph");
    read_config(g, c.graph);
  }
  {
    ConfigReader k = r.child("costs");
    read_config(k, c.costs);
  }
  {
    ConfigReader a = r.child("annealing");
    read_config(a, c.annealing);
  }
  r.get("visibility_min_seen_fraction", c.visibility_min_seen_fraction);
  const YAML::Node missions = r.raw("missions");
  if (!missions) return;
  if (!missions.IsMap()) {
    r.require(false, "missions", "expected a mapping of mission name -> weights");
    return;
  }
  for (const auto& kv : missions) {
    const std::string name = kv.first.as<std::string>("");
    CostWeights w = c.missions.contains(name) ? c.missions[name] : CostWeights{};
    ConfigReader m(kv.second, r.path_of("missions." + name), r.errors());
    ConfigReader wr = m.child("weights");
    for (int i = 0; i < kCostCount; ++i) wr.get("c" + std::to_string(i + 1), w[static_cast<std::size_t>(i)]);
    c.missions[name] = w;
  }
}

void validate(const SpareConfig& c, const std::string& path, ConfigErrors& e) {
  const auto sub = [&](const char* k) { return path.empty() ? std::string(k) : path + "." + k; };
  if (c.graph.sensor_range_m != c.costs.sensor_range_m) {
    e.add(sub("graph.sensor_range_m"), "differs from costs.sensor_range_m; set sensor_range_m once at the top");
  }
  validate(c.graph, sub("graph"), e);
  validate(c.costs, sub("costs"), e);
  validate(c.annealing, sub("annealing"), e);
  if (!(c.visibility_min_seen_fraction > 0 && c.visibility_min_seen_fraction <= 1)) {
    e.add(sub("visibility_min_seen_fraction"), "must be in (0, 1]");
  }
  for (const auto& [name, w] : c.missions) {
    bool any = false;
    for (const double x : w) any = any || x != 0.0;
    if (!any) e.add(sub("missions") + "." + name + ".weights", "all weights are 0");
  }
}

Expected<SpareConfig, std::string> load_spare_config(const std::string& path) {
  std::string err;
  auto root = load_yaml_file(path, err);
  if (!root) return unexpected(err);
  ConfigErrors errors;
  SpareConfig c;
  {
    YAML::Node node = *root;
    const bool nested = node.IsMap() && node["spare"];
    ConfigReader top(nested ? node["spare"] : node, nested ? "spare" : "", errors);
    read_config(top, c);
  }
  validate(c, "", errors);
  if (!errors.empty()) return unexpected(path + ": " + errors.to_string());
  return c;
}

}  // namespace centibots::spare
