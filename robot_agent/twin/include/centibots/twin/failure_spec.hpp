#pragma once
// Failure injection, as the `mission.failures` list of the mission config (issue 7): the same
// spec drives the in-process twin and the multi-process run (centibots_inject kills real
// processes by pid at the right sim time). Each entry fires once, at sim time at_s, and does
// exactly one thing:
//
//   mission:
//     failures:
//       - at_s: 120
//         kill: {role: robot_agent, fraction: 0.2, seed: 3}   # or id: 7 / ids: [1, 2]
//       - at_s: 200
//         kill: {role: dispatcher, id: 1}
//       - at_s: 60
//         drain_battery: {fraction: 0.1, to: 0.1}              # or ids: [...]
//       - at_s: 90
//         radio_blackout: {x_m: 10, y_m: 5, radius_m: 4, for_s: 30}
//
// Victims are chosen the same way in both paths (choose_victims), from the ids a role was
// launched with, so a twin run and its multi-process cross-check kill the same robots.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/config.hpp"

namespace centibots::twin {

/// Whom a kill or a drain hits: explicit ids, or a random fraction of the role's ids.
struct VictimSpec {
  std::optional<std::vector<int>> ids;  ///< `id: 7` or `ids: [1, 2]`
  std::optional<double> fraction;  ///< in (0, 1]; at least one victim
  /// Seed of the random choice; unset: derived from the run's master seed and the entry index.
  std::optional<std::uint64_t> seed;
};

struct KillSpec {
  /// Process role as in a run's pids.tsv: robot_agent, dispatcher, commander, sim_world,
  /// spare, map_publisher. The twin honours robot_agent and dispatcher only.
  std::string role = "robot_agent";
  VictimSpec victims;
};

/// Robots' batteries drop to charge level `to` at once (then drain on as usual).
struct DrainBatterySpec {
  VictimSpec victims;
  double to = 0.0;  ///< charge in [0, 1)
};

/// Radios inside a disc are dead for a while (robots neither send, receive nor relay).
struct RadioBlackoutSpec {
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 0.0;
  double for_s = 0.0;
};

struct FailureSpec {
  double at_s = 0.0;  ///< sim time
  std::optional<KillSpec> kill;
  std::optional<DrainBatterySpec> drain_battery;
  std::optional<RadioBlackoutSpec> radio_blackout;
};

/// The roles a kill may name.
const std::vector<std::string>& killable_roles();

/// Reads the list at `node` (absent or null: no failures); `path` is its key path
/// ("mission.failures"). Field errors go to `errors` with paths like
/// "mission.failures[2].kill.fraction". Calls validate_failures.
std::vector<FailureSpec> read_failures(const YAML::Node& node, const std::string& path,
                                       ConfigErrors& errors);
/// Every semantic check of a failure list, each error with its key path, e.g.
/// "mission.failures[2].kill.fraction: must be in (0, 1], got 1.5".
void validate_failures(const std::vector<FailureSpec>& failures, const std::string& path,
                       ConfigErrors& errors);

/// The ids hit by `victims` among `candidates` (the ids the role was launched with), sorted.
/// Explicit ids not among the candidates are dropped. `entry` is the entry's index in the
/// list, so two fraction entries without a seed draw different robots.
std::vector<int> choose_victims(const VictimSpec& victims, std::vector<int> candidates,
                                std::uint64_t master_seed, std::size_t entry);

/// "kill robot_agent fraction 0.2" etc., for logs and the run record.
std::string describe(const FailureSpec& failure);

/// The simple shorthand (the twin's --kill-fraction/--kill-at): kill this fraction of the robots.
FailureSpec kill_fraction_at(double fraction, double at_s);

}  // namespace centibots::twin
