#include "centibots/dispatch/job.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace centibots::dispatch {
namespace {
constexpr std::array<std::pair<JobKind, std::string_view>, 6> kKindNames{{
    {JobKind::search_for, "search_for"},
    {JobKind::guard, "guard"},
    {JobKind::replace, "replace"},
    {JobKind::video, "video"},
    {JobKind::track, "track"},
    {JobKind::search_room, "search_room"},
}};
}  // namespace

double euclidean_m(const Point2& a, const Point2& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

std::string_view to_string(JobKind kind) {
  for (const auto& [k, name] : kKindNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

std::optional<JobKind> job_kind_from_string(std::string_view text) {
  for (const auto& [k, name] : kKindNames) {
    if (name == text) return k;
  }
  return std::nullopt;
}

std::vector<Job> jobs_from_placements(const std::vector<Placement>& placements, JobKind kind,
                                      TeamId team, JobId first_id) {
  std::vector<Job> jobs;
  jobs.reserve(placements.size());
  JobId id = first_id;
  for (const auto& p : placements) {
    Job j;
    j.id = id++;
    j.kind = kind;
    j.position_m = p.position_m;
    j.node = p.node;
    j.team = team;
    jobs.push_back(j);
  }
  return jobs;
}

}  // namespace centibots::dispatch
