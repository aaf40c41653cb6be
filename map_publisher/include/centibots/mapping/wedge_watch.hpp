#pragma once
// A mapper on its way that has not moved for a while is pressed against a wall or a teammate
// (sim_world stalls the wheels; the waypoint follower only drives forward, so it pushes on):
// it backs off a little, then chooses its goal again. One watch per mapper, shared by the
// mapper process (mapper_runner) and the in-process exploration, so both bodies of the same
// brain get unstuck the same way. Without it two in-process mappers that met head-on in the
// open on ipa_office_a pushed on each other for 150 s.
#include <Eigen/Core>
#include <optional>

namespace centibots::mapping {

struct WedgeParams {
  double wedged_s = 15.0;           ///< not moved wedged_distance_m in this long: wedged
  double wedged_distance_m = 0.2;
  double backoff_s = 2.0;           ///< then reverse at backoff_mps for this long
  double backoff_mps = 0.15;
};

class WedgeWatch {
 public:
  enum class Step {
    kFree,        ///< moving, or not driving: carry on
    kBackOffNow,  ///< wedged: start reversing at backoff_mps now
    kBackingOff,  ///< reversing: leave the body alone
    kBackedOff,   ///< the back-off just ended: choose a goal again
  };
  explicit WedgeWatch(WedgeParams params = {}) : params_(params) {}

  /// `driving`: the mapper is on its way to a goal (only then can it be wedged).
  Step step(double now_s, const Eigen::Vector2d& at_m, bool driving) {
    if (backoff_until_s_) {
      if (now_s < *backoff_until_s_) return Step::kBackingOff;
      backoff_until_s_.reset();
      restart(now_s, at_m);
      return Step::kBackedOff;
    }
    if (!driving || (at_m - moved_from_).norm() >= params_.wedged_distance_m) {
      restart(now_s, at_m);
      return Step::kFree;
    }
    if (now_s - moved_at_s_ < params_.wedged_s) return Step::kFree;
    stuck_for_s_ = now_s - moved_at_s_;
    backoff_until_s_ = now_s + params_.backoff_s;
    return Step::kBackOffNow;
  }
  /// How long it had not moved when the last back-off began.
  [[nodiscard]] double stuck_for_s() const { return stuck_for_s_; }
  [[nodiscard]] const WedgeParams& params() const { return params_; }

 private:
  void restart(double now_s, const Eigen::Vector2d& at_m) {
    moved_from_ = at_m;
    moved_at_s_ = now_s;
  }
  WedgeParams params_;
  Eigen::Vector2d moved_from_ = Eigen::Vector2d::Zero();
  double moved_at_s_ = 0.0;
  std::optional<double> backoff_until_s_;
  double stuck_for_s_ = 0.0;
};

}  // namespace centibots::mapping
