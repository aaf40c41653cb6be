#include "centibots/dispatch/dispatcher_config.hpp"

#include <sstream>

namespace centibots::dispatch {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

}  // namespace

std::string_view to_string(DispatchMode mode) {
  switch (mode) {
    case DispatchMode::managed:
      return "managed";
    case DispatchMode::auction:
      return "auction";
    case DispatchMode::auction_as_managed:
      return "auction_as_managed";
  }
  return "unknown";
}

DispatcherConfig read_dispatcher_config(const YAML::Node& node, const std::string& path,
                                        ConfigErrors& errors) {
  DispatcherConfig c;
  {
    ConfigReader r(node, path, errors);
    r.get("team", c.team);
    r.get_enum<DispatchMode>("mode", c.mode,
                             {{"managed", DispatchMode::managed},
                              {"auction", DispatchMode::auction},
                              {"auction_as_managed", DispatchMode::auction_as_managed}});
    r.get_enum<StrategyKind>("strategy", c.strategy,
                             {{"closest", StrategyKind::closest},
                              {"farthest", StrategyKind::farthest},
                              {"clustering", StrategyKind::clustering},
                              {"partition", StrategyKind::partition}});
    {
      auto start = r.child("start");
      start.get("x_m", c.start_m.x_m);
      start.get("y_m", c.start_m.y_m);
    }
    r.get("requeue_after_s", c.requeue_after_s);
    r.get("reclaim_unclaimed_after_s", c.reclaim_unclaimed_after_s);
    r.get("full_charge_range_m", c.full_charge_range_m);
    {
      auto a = r.child("auction");
      a.get("timeout_s", c.auction.timeout_s);
      a.get("max_bid_jobs", c.auction.max_bid_jobs);
    }
    {
      auto n = r.child("nearby");
      n.get("enabled", c.nearby.enabled);
      n.get("radius_m", c.nearby.radius_m);
      n.get("max_jobs", c.nearby.max_jobs);
    }
    {
      auto p = r.child("partition");
      p.get("max_iterations", c.partition.max_iterations);
      p.get("regions", c.partition.regions);
      p.get("rebuild_interval_s", c.partition.rebuild_interval_s);
      p.get("ahead_jobs", c.partition.ahead_jobs);
      p.get("speed_mps", c.partition.speed_mps);
      p.get("job_cost_m", c.partition.job_cost_m);
      p.get("kicks", c.partition.kicks);
      p.get("link_holds_for_silent_owner_after_s", c.partition.link_holds_for_silent_owner_after_s);
      {
        auto l = p.child("links");
        l.get("spacing_m", c.partition.links.spacing_m);
        l.get("detour_m", c.partition.links.detour_m);
        l.get("max_walk_m", c.partition.links.max_walk_m);
        l.get("by_radio", c.partition.links.by_radio);
      }
    }
    {
      auto p = r.child("protect");
      p.get("enabled", c.protect.enabled);
      p.get("replace_below_battery", c.protect.replace_below_battery);
      p.get("guard_silent_after_s", c.protect.guard_silent_after_s);
      p.get("out_of_reach_recheck_s", c.protect.out_of_reach_recheck_s);
      p.get("plan_heard_within_s", c.protect.plan_heard_within_s);
    }
  }  // readers report unknown keys here
  validate(c, path, errors);
  return c;
}

void validate(const DispatcherConfig& c, const std::string& path, ConfigErrors& errors) {
  auto positive = [&](double v, const std::string& key) {
    if (!(v > 0.0)) errors.add(join(path, key), "must be > 0, got " + num(v));
  };
  positive(c.requeue_after_s, "requeue_after_s");
  positive(c.reclaim_unclaimed_after_s, "reclaim_unclaimed_after_s");
  if (c.full_charge_range_m) positive(*c.full_charge_range_m, "full_charge_range_m");
  positive(c.auction.timeout_s, "auction.timeout_s");
  if (c.auction.max_bid_jobs && *c.auction.max_bid_jobs < 1) {
    errors.add(join(path, "auction.max_bid_jobs"),
               "must be >= 1 (omit it for the whole ranking), got " +
                   std::to_string(*c.auction.max_bid_jobs));
  }
  if (c.nearby.radius_m < 0.0) {
    errors.add(join(path, "nearby.radius_m"), "must be >= 0, got " + num(c.nearby.radius_m));
  }
  if (c.nearby.max_jobs < 0) {
    errors.add(join(path, "nearby.max_jobs"),
               "must be >= 0, got " + std::to_string(c.nearby.max_jobs));
  }
  if (c.partition.max_iterations < 0) {
    errors.add(join(path, "partition.max_iterations"),
               "must be >= 0, got " + std::to_string(c.partition.max_iterations));
  }
  if (c.partition.regions && *c.partition.regions < 1) {
    errors.add(join(path, "partition.regions"), "must be >= 1 (omit it for one per robot), got " +
                                                    std::to_string(*c.partition.regions));
  }
  if (c.partition.rebuild_interval_s < 0.0) {
    errors.add(join(path, "partition.rebuild_interval_s"),
               "must be >= 0, got " + num(c.partition.rebuild_interval_s));
  }
  if (c.partition.ahead_jobs < 0 || c.partition.ahead_jobs > 32) {
    errors.add(join(path, "partition.ahead_jobs"),
               "must be in [0, 32] (they ride in one radio frame), got " +
                   std::to_string(c.partition.ahead_jobs));
  }
  positive(c.partition.speed_mps, "partition.speed_mps");
  if (c.partition.kicks < 0) {
    errors.add(join(path, "partition.kicks"), "must be >= 0, got " + std::to_string(c.partition.kicks));
  }
  if (!(c.partition.job_cost_m >= 0.0)) {
    errors.add(join(path, "partition.job_cost_m"), "must be >= 0, got " + num(c.partition.job_cost_m));
  }
  if (!(c.partition.link_holds_for_silent_owner_after_s >= 0.0)) {
    errors.add(join(path, "partition.link_holds_for_silent_owner_after_s"),
               "must be >= 0 (0: off), got " + num(c.partition.link_holds_for_silent_owner_after_s));
  }
  const LinkConfig& l = c.partition.links;
  if (!(l.spacing_m >= 0.0)) {
    errors.add(join(path, "partition.links.spacing_m"), "must be >= 0 (0: off), got " + num(l.spacing_m));
  }
  if (!(l.detour_m >= 0.0)) errors.add(join(path, "partition.links.detour_m"), "must be >= 0, got " + num(l.detour_m));
  if (!(l.max_walk_m >= 0.0)) {
    errors.add(join(path, "partition.links.max_walk_m"), "must be >= 0, got " + num(l.max_walk_m));
  }
  const double b = c.protect.replace_below_battery;
  if (!(b >= 0.0 && b <= 1.0)) {
    errors.add(join(path, "protect.replace_below_battery"), "must be in [0, 1], got " + num(b));
  }
  positive(c.protect.guard_silent_after_s, "protect.guard_silent_after_s");
  positive(c.protect.plan_heard_within_s, "protect.plan_heard_within_s");
  if (!(c.protect.out_of_reach_recheck_s >= c.protect.guard_silent_after_s)) {
    errors.add(join(path, "protect.out_of_reach_recheck_s"),
               "must be >= protect.guard_silent_after_s (" + num(c.protect.guard_silent_after_s) +
                   "), got " + num(c.protect.out_of_reach_recheck_s));
  }
}

ChooserConfig read_chooser_config(const YAML::Node& node, const std::string& path,
                                  ConfigErrors& errors) {
  ChooserConfig c;
  {
    ConfigReader r(node, path, errors);
    r.get("answer_timeout_s", c.answer_timeout_s);
    r.get("retry_unreachable_after_s", c.retry_unreachable_after_s);
    r.get("retry_empty_after_s", c.retry_empty_after_s);
  }
  validate(c, path, errors);
  return c;
}

void validate(const ChooserConfig& c, const std::string& path, ConfigErrors& errors) {
  auto positive = [&](double v, const std::string& key) {
    if (!(v > 0.0)) errors.add(join(path, key), "must be > 0, got " + num(v));
  };
  positive(c.answer_timeout_s, "answer_timeout_s");
  positive(c.retry_unreachable_after_s, "retry_unreachable_after_s");
  positive(c.retry_empty_after_s, "retry_empty_after_s");
}

Expected<DispatcherConfig, ConfigErrors> load_dispatcher_config(const std::string& file,
                                                                const std::string& key) {
  std::string error;
  auto root = load_yaml_file(file, error);
  ConfigErrors errors;
  if (!root) {
    errors.add(file, error);
    return unexpected(errors);
  }
  if (!root->IsMap()) {
    errors.add(file, "expected a mapping at the top level");
    return unexpected(errors);
  }
  const YAML::Node& doc = *root;
  ConfigErrors inner;
  DispatcherConfig c = read_dispatcher_config(doc[key], key, inner);
  if (!inner.empty()) {
    for (const auto& e : inner.all()) errors.add(file + ": " + e.path, e.message);
    return unexpected(errors);
  }
  return c;
}

}  // namespace centibots::dispatch
