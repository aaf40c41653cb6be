#pragma once
// How far a robot's planner inflates the walls: its own body's radius plus a margin, so that
// an AmigoBot plans through doors a Pioneer cannot pass and a Pioneer (a mapper turned
// explorer) does not plan through them at all.

namespace centibots::robot {

/// Clearance kept beyond the body: the follower cuts corners and the map's walls are a cell
/// thick at best (assumption, tuned in the twin).
inline constexpr double kPlanningMarginM = 0.06;

[[nodiscard]] constexpr double planning_inflation_m(double body_radius_m) {
  return body_radius_m + kPlanningMarginM;
}

}  // namespace centibots::robot
