#pragma once
// The spare component's configuration (the `spare` subtree of a mission YAML, or a file of
// its own: config/spare/default.yaml). Missions are weight vectors: `search` and `protect`
// are the paper's presets; any other named weight vector is a new task type.
#include <map>
#include <string>

#include "centibots/common/config.hpp"
#include "centibots/common/expected.hpp"
#include "centibots/spare/annealer.hpp"
#include "centibots/spare/costs.hpp"
#include "centibots/spare/tg_builder.hpp"

namespace centibots::spare {

/// Search: c5, c8, c10 (paper, "Results"). w[0] is w1.
constexpr CostWeights kSearchWeights = {0, 0, 0, 0, 10, 0, 0, 2, 0, 30};
/// Protect: c1, c5, c6, c7, c8, c9, c10.
constexpr CostWeights kProtectWeights = {4, 0, 0, 0, 6, 8, 10, 1, 4, 30};

struct SpareConfig {
  TgOptions graph;
  CostParams costs;  ///< desired_robots is overridden by the request's robot count
  AnnealOptions annealing;
  /// a vertex is seen when this fraction of its region is in view (visibility.hpp)
  double visibility_min_seen_fraction = 0.8;
  std::map<std::string, CostWeights> missions = {{"search", kSearchWeights}, {"protect", kProtectWeights}};
};

void read_config(ConfigReader& reader, SpareConfig& config);
void validate(const SpareConfig& config, const std::string& path, ConfigErrors& errors);

/// Reads a YAML file whose top level (or its `spare` key, when present) is a SpareConfig.
Expected<SpareConfig, std::string> load_spare_config(const std::string& path);

}  // namespace centibots::spare
