#pragma once
// dispatch::TravelCost on SPARE's topological graph: to the nearest TG vertex in sight,
// along the TG's shortest path, then to the point. Jobs carry their vertex, so job-to-job
// costs are table look-ups. Not thread-safe (a one-entry cache of the last point's vertex).
#include <Eigen/Core>
#include <optional>

#include "centibots/dispatch/travel_cost.hpp"
#include "centibots/spare/planner.hpp"

namespace centibots::twin {

class TgTravelCost final : public dispatch::TravelCost {
 public:
  explicit TgTravelCost(const spare::Planner& planner) : planner_(planner) {}
  [[nodiscard]] double between_m(const dispatch::Point2& a, const dispatch::Point2& b) const override;
  [[nodiscard]] double to_job_m(const dispatch::Point2& from, const dispatch::Job& job) const override;
  [[nodiscard]] double between_jobs_m(const dispatch::Job& a, const dispatch::Job& b) const override;

 private:
  [[nodiscard]] std::optional<int> vertex_of(const dispatch::Point2& p) const;
  const spare::Planner& planner_;
  mutable std::optional<dispatch::Point2> cached_point_;
  mutable std::optional<int> cached_vertex_;
};

}  // namespace centibots::twin
