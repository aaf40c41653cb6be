#include "map_publisher_config.hpp"

namespace centibots {
namespace {

/// A duration in sim seconds that may be null (no limit): > 0 when given.
void read_optional_seconds(ConfigReader& r, const std::string& key, std::optional<double>& field) {
  const auto n = r.raw(key);
  if (!n) return;
  if (n.IsNull()) {
    field.reset();
    return;
  }
  try {
    const double v = n.as<double>();
    r.require(v > 0, key, "must be > 0 (or null for no limit)");
    field = v;
  } catch (const YAML::Exception&) {
    r.errors().add(r.path_of(key), "expected a number or null");
  }
}

}  // namespace

MapPublisherConfig read_map_publisher_config(const YAML::Node& root, const twin::MissionConfig& mission,
                                             ConfigErrors& errors) {
  MapPublisherConfig c;
  ConfigReader r(root["map_publisher"], "map_publisher", errors);
  r.get_enum("mode", c.mode, {{"known", MapPublisherMode::kKnown}, {"fuse", MapPublisherMode::kFuse}});
  r.get("state_dir", c.state_dir);
  r.get("persist_period_s", c.persist_period_s);
  r.require(c.persist_period_s > 0, "persist_period_s", "must be > 0");
  r.get("publish_period_s", c.publish_period_s);
  r.require(c.publish_period_s > 0, "publish_period_s", "must be > 0");
  r.get("save_map_period_s", c.save_map_period_s);
  r.require(c.save_map_period_s > 0, "save_map_period_s", "must be > 0");
  r.get("min_mappers", c.min_mappers);
  r.require(c.min_mappers >= 1, "min_mappers", "must be >= 1");
  read_optional_seconds(r, "max_mapping_s", c.max_mapping_s);
  read_optional_seconds(r, "done_grace_s", c.done_grace_s);
  r.get("relay", c.relay);
  r.get("progress_period_s", c.progress_period_s);
  r.require(c.progress_period_s > 0, "progress_period_s", "must be > 0");
  r.get("explorer_radius_m", c.explorer_radius_m);
  r.require(c.explorer_radius_m >= 0, "explorer_radius_m", "must be >= 0");
  r.get("mapper_radius_m", c.mapper_radius_m);
  r.require(c.mapper_radius_m >= 0, "mapper_radius_m", "must be >= 0");
  if (c.mode == MapPublisherMode::kFuse && !c.state_dir) {
    if (mission.record_dir) c.state_dir = *mission.record_dir + "/map_publisher";
    else r.require(false, "state_dir", "required in fuse mode when mission.record_dir is not set");
  }
  return c;
}

}  // namespace centibots
