#pragma once
// Small builders shared by the dispatch tests.
#include <algorithm>
#include <memory>
#include <variant>
#include <vector>

#include "centibots/dispatch/dispatcher.hpp"

namespace centibots::dispatch::testing {

inline Job job_at(JobId id, double x_m, double y_m, JobKind kind = JobKind::search_for) {
  Job j;
  j.id = id;
  j.kind = kind;
  j.position_m = {x_m, y_m};
  j.node = id;
  return j;
}

inline std::shared_ptr<const TravelCost> euclid() {
  return std::make_shared<EuclideanTravelCost>();
}

inline RobotStatus status(RobotId robot, double x_m, double y_m, double battery = 1.0,
                          TaskStatus task = TaskStatus::idle) {
  RobotStatus s;
  s.robot = robot;
  s.position_m = {x_m, y_m};
  s.battery = battery;
  s.task_status = task;
  return s;
}

inline JobRequest request(RobotId robot, double x_m, double y_m, std::uint32_t jobs_done = 0) {
  JobRequest r;
  r.robot = robot;
  r.position_m = Point2{x_m, y_m};
  r.battery = 1.0;
  r.jobs_done = jobs_done;
  return r;
}

/// The messages of type T in `out`.
template <class T>
std::vector<T> of_type(const std::vector<Outgoing>& out) {
  std::vector<T> found;
  for (const auto& m : out) {
    if (const T* t = std::get_if<T>(&m)) found.push_back(*t);
  }
  return found;
}

}  // namespace centibots::dispatch::testing
