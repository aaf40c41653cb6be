#pragma once
// The travel-cost oracle: how far a robot must drive. The dispatcher never assumes straight
// lines; the caller injects the metric (Euclidean in tests, TG shortest paths from spare in
// the mission), so strategies respect walls when the oracle does.
#include "centibots/dispatch/job.hpp"

namespace centibots::dispatch {

class TravelCost {
 public:
  virtual ~TravelCost() = default;
  /// Travel distance in metres from a to b; +infinity when b cannot be reached from a.
  [[nodiscard]] virtual double between_m(const Point2& a, const Point2& b) const = 0;
  /// From a point to a job; overridden when the job's TG node makes it cheaper to look up.
  [[nodiscard]] virtual double to_job_m(const Point2& from, const Job& job) const {
    return between_m(from, job.position_m);
  }
  /// Between two jobs (used by clustering of jobs and by the lower bound).
  [[nodiscard]] virtual double between_jobs_m(const Job& a, const Job& b) const {
    return between_m(a.position_m, b.position_m);
  }
};

class EuclideanTravelCost final : public TravelCost {
 public:
  [[nodiscard]] double between_m(const Point2& a, const Point2& b) const override {
    return euclidean_m(a, b);
  }
};

}  // namespace centibots::dispatch
