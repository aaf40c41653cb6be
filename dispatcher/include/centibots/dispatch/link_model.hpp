#pragma once
// Which places hear each other by radio, as the dispatcher predicts it (ours; link_posts.hpp).
// The dispatcher library knows no radio: the process and the twin give it a model of the
// building's radio (sim_world's multi-wall rule on the known map, world/connectivity.hpp).
#include "centibots/dispatch/job.hpp"

namespace centibots::dispatch {

class LinkModel {
 public:
  virtual ~LinkModel() = default;
  /// True when robots standing at `a` and at `b` would hear each other directly.
  [[nodiscard]] virtual bool hears(const Point2& a, const Point2& b) const = 0;
};

}  // namespace centibots::dispatch
