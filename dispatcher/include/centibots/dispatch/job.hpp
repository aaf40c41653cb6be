#pragma once
// Jobs: the fully instantiated act types the dispatcher hands out (paper section 3, Fig. 2:
// e.g. search-for(robot32, OOI, N85)); the robot is bound when the job is assigned.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace centibots::dispatch {

using JobId = std::uint32_t;
using RobotId = std::uint32_t;
using TeamId = std::uint32_t;
using NodeId = std::uint32_t;  ///< a TG vertex id, as spare numbers them

/// A world position in the map frame.
struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

/// Straight-line distance in metres.
double euclidean_m(const Point2& a, const Point2& b);

/// The act types a dispatcher hands out (paper Fig. 2). map and rotate are robot-side.
enum class JobKind : std::uint8_t { search_for, guard, replace, video, track, search_room };

std::string_view to_string(JobKind kind);
/// A guard job or a replace job: doing it means holding a guard post (protect stage).
constexpr bool is_post_job(JobKind kind) { return kind == JobKind::guard || kind == JobKind::replace; }
std::optional<JobKind> job_kind_from_string(std::string_view text);

struct Job {
  JobId id = 0;
  JobKind kind = JobKind::search_for;
  Point2 position_m;
  NodeId node = 0;
  TeamId team = 0;
  /// For replace jobs: the robot being relieved (replace(agent1, agent2) in the paper).
  std::optional<RobotId> replaces;
  friend bool operator==(const Job&, const Job&) = default;
};

/// One placement of spare (a TG node chosen for a robot), the input of job creation.
struct Placement {
  NodeId node = 0;
  Point2 position_m;
};

/// One job per placement, ids first_id, first_id+1, ... in placement order.
std::vector<Job> jobs_from_placements(const std::vector<Placement>& placements, JobKind kind,
                                      TeamId team, JobId first_id = 0);

}  // namespace centibots::dispatch
