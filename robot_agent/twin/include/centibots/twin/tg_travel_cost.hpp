#pragma once
// dispatch::TravelCost on SPARE's topological graph: to the nearest TG vertex in sight,
// along the TG's shortest path, then to the point. Jobs carry their vertex, so job-to-job
// costs are table look-ups. Not thread-safe (a cache of the points' vertices).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_map>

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
  /// The vertex of each point asked lately, by the bits of its coordinates: the dispatcher
  /// asks the cost from every holder's last reported place to its job on every request
  /// (Dispatcher::overtakeable) and every tick (silence_allowed_s), and a one-entry cache
  /// missed all but the asker's. Cleared when it grows past kMaxCachedPoints (the robots
  /// move on).
  struct PointKey {
    std::uint64_t x, y;
    bool operator==(const PointKey&) const = default;
  };
  struct PointHash {
    std::size_t operator()(const PointKey& k) const { return std::hash<std::uint64_t>{}(k.x * 0x9E3779B97F4A7C15ULL ^ k.y); }
  };
  static constexpr std::size_t kMaxCachedPoints = 4096;
  mutable std::unordered_map<PointKey, std::optional<int>, PointHash> cached_;
};

}  // namespace centibots::twin
