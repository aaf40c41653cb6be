#include "centibots/twin/failure_spec.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "centibots/common/rng.hpp"

namespace centibots::twin {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

VictimSpec read_victims(ConfigReader& r) {
  VictimSpec v;
  std::optional<int> id;
  r.get("id", id);
  std::optional<std::vector<int>> ids;
  r.get("ids", ids);
  if (id && ids) r.require(false, "id", "give id or ids, not both");
  if (id) v.ids = std::vector<int>{*id};
  if (ids) v.ids = ids;
  r.get("fraction", v.fraction);
  r.get("seed", v.seed);
  return v;
}

/// Exactly one way of choosing, and each in range.
void validate_victims(const VictimSpec& v, const std::string& path, ConfigErrors& errors) {
  if (v.ids.has_value() == v.fraction.has_value()) {
    errors.add(path, "give exactly one of id, ids or fraction");
  }
  if (v.ids) {
    if (v.ids->empty()) errors.add(path + ".ids", "must not be empty");
    for (std::size_t i = 0; i < v.ids->size(); ++i)
      if ((*v.ids)[i] < 0) errors.add(path + ".ids[" + std::to_string(i) + "]", "must be >= 0, got " + std::to_string((*v.ids)[i]));
  }
  if (v.fraction && !(*v.fraction > 0.0 && *v.fraction <= 1.0))
    errors.add(path + ".fraction", "must be in (0, 1], got " + num(*v.fraction));
  if (v.seed && !v.fraction) errors.add(path + ".seed", "only with fraction");
}

FailureSpec read_entry(const YAML::Node& node, const std::string& path, ConfigErrors& errors) {
  FailureSpec f;
  ConfigReader r(node, path, errors);
  std::optional<double> at_s;
  r.get("at_s", at_s);
  r.require(at_s.has_value(), "at_s", "required (sim time of the failure, s)");
  f.at_s = at_s.value_or(0.0);
  if (const auto k = r.raw("kill"); k && !k.IsNull()) {
    ConfigReader kr(k, r.path_of("kill"), errors);
    KillSpec ks;
    kr.get("role", ks.role);
    ks.victims = read_victims(kr);
    f.kill = ks;
  }
  if (const auto d = r.raw("drain_battery"); d && !d.IsNull()) {
    ConfigReader dr(d, r.path_of("drain_battery"), errors);
    DrainBatterySpec ds;
    ds.victims = read_victims(dr);
    std::optional<double> to;
    dr.get("to", to);
    dr.require(to.has_value(), "to", "required (charge level in [0, 1))");
    ds.to = to.value_or(0.0);
    f.drain_battery = ds;
  }
  if (const auto b = r.raw("radio_blackout"); b && !b.IsNull()) {
    ConfigReader br(b, r.path_of("radio_blackout"), errors);
    RadioBlackoutSpec bs;
    std::optional<double> x, y, radius, for_s;
    br.get("x_m", x);
    br.get("y_m", y);
    br.get("radius_m", radius);
    br.get("for_s", for_s);
    br.require(x.has_value(), "x_m", "required");
    br.require(y.has_value(), "y_m", "required");
    br.require(radius.has_value(), "radius_m", "required");
    br.require(for_s.has_value(), "for_s", "required");
    bs.x_m = x.value_or(0.0);
    bs.y_m = y.value_or(0.0);
    bs.radius_m = radius.value_or(1.0);
    bs.for_s = for_s.value_or(1.0);
    f.radio_blackout = bs;
  }
  return f;
}

}  // namespace

const std::vector<std::string>& killable_roles() {
  static const std::vector<std::string> roles{"robot_agent", "dispatcher", "commander",
                                              "sim_world",   "spare",      "map_publisher"};
  return roles;
}

std::vector<FailureSpec> read_failures(const YAML::Node& node, const std::string& path,
                                       ConfigErrors& errors) {
  std::vector<FailureSpec> out;
  if (!node || node.IsNull()) return out;
  if (!node.IsSequence()) {
    errors.add(path, "must be a list of failures ({at_s, kill | drain_battery | radio_blackout})");
    return out;
  }
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(read_entry(node[i], path + "[" + std::to_string(i) + "]", errors));
  validate_failures(out, path, errors);
  return out;
}

void validate_failures(const std::vector<FailureSpec>& failures, const std::string& path,
                       ConfigErrors& errors) {
  for (std::size_t i = 0; i < failures.size(); ++i) {
    const auto& f = failures[i];
    const std::string p = path + "[" + std::to_string(i) + "]";
    if (!(f.at_s >= 0.0) || !std::isfinite(f.at_s)) errors.add(p + ".at_s", "must be >= 0, got " + num(f.at_s));
    const int actions = (f.kill ? 1 : 0) + (f.drain_battery ? 1 : 0) + (f.radio_blackout ? 1 : 0);
    if (actions != 1) errors.add(p, "give exactly one of kill, drain_battery or radio_blackout");
    if (f.kill) {
      const auto& roles = killable_roles();
      if (std::find(roles.begin(), roles.end(), f.kill->role) == roles.end()) {
        std::string allowed;
        for (const auto& r : roles) allowed += (allowed.empty() ? "" : "|") + r;
        errors.add(p + ".kill.role", "must be one of " + allowed + ", got '" + f.kill->role + "'");
      }
      validate_victims(f.kill->victims, p + ".kill", errors);
    }
    if (f.drain_battery) {
      validate_victims(f.drain_battery->victims, p + ".drain_battery", errors);
      if (!(f.drain_battery->to >= 0.0 && f.drain_battery->to < 1.0))
        errors.add(p + ".drain_battery.to", "must be in [0, 1), got " + num(f.drain_battery->to));
    }
    if (f.radio_blackout) {
      const auto& b = *f.radio_blackout;
      const std::string bp = p + ".radio_blackout";
      if (!std::isfinite(b.x_m)) errors.add(bp + ".x_m", "must be finite");
      if (!std::isfinite(b.y_m)) errors.add(bp + ".y_m", "must be finite");
      if (!(b.radius_m > 0.0) || !std::isfinite(b.radius_m)) errors.add(bp + ".radius_m", "must be > 0, got " + num(b.radius_m));
      if (!(b.for_s > 0.0) || !std::isfinite(b.for_s)) errors.add(bp + ".for_s", "must be > 0, got " + num(b.for_s));
    }
  }
}

std::vector<int> choose_victims(const VictimSpec& victims, std::vector<int> candidates,
                                std::uint64_t master_seed, std::size_t entry) {
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<int> out;
  if (victims.ids) {
    for (int id : *victims.ids)
      if (std::binary_search(candidates.begin(), candidates.end(), id)) out.push_back(id);
  } else if (victims.fraction && !candidates.empty()) {
    const std::uint64_t seed = victims.seed ? *victims.seed : derive_seed(master_seed, "failures", entry);
    // A Fisher-Yates shuffle written out (std::shuffle's draws are the library's choice), so
    // the twin and centibots_inject pick the same victims whatever they are built with.
    auto rng = Rng(seed);
    for (std::size_t i = candidates.size() - 1; i > 0; --i) {
      const std::size_t j = static_cast<std::size_t>(rng() % (i + 1));
      std::swap(candidates[i], candidates[j]);
    }
    const auto n = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::lround(*victims.fraction * static_cast<double>(candidates.size()))), 1,
        candidates.size());
    out.assign(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(n));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string describe(const FailureSpec& f) {
  const auto who = [](const VictimSpec& v) {
    if (v.ids) {
      std::string s = "ids";
      for (int id : *v.ids) s += " " + std::to_string(id);
      return s;
    }
    return "fraction " + num(v.fraction.value_or(0.0));
  };
  if (f.kill) return "kill " + f.kill->role + " " + who(f.kill->victims);
  if (f.drain_battery) return "drain_battery " + who(f.drain_battery->victims) + " to " + num(f.drain_battery->to);
  if (f.radio_blackout) {
    const auto& b = *f.radio_blackout;
    return "radio_blackout at " + num(b.x_m) + "," + num(b.y_m) + " radius " + num(b.radius_m) + " m for " +
           num(b.for_s) + " s";
  }
  return "nothing";
}

FailureSpec kill_fraction_at(double fraction, double at_s) {
  FailureSpec f;
  f.at_s = at_s;
  KillSpec k;
  k.victims.fraction = fraction;
  f.kill = k;
  return f;
}

}  // namespace centibots::twin
