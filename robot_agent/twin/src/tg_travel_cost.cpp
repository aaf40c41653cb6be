#include "centibots/twin/tg_travel_cost.hpp"

#include <bit>
#include <limits>

namespace centibots::twin {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
Eigen::Vector2d vec(const dispatch::Point2& p) { return {p.x_m, p.y_m}; }
}  // namespace

std::optional<int> TgTravelCost::vertex_of(const dispatch::Point2& p) const {
  // The vertex is a function of the point (the planner does not change): a cached one is
  // the one nearest_vertex would find again.
  const PointKey key{std::bit_cast<std::uint64_t>(p.x_m), std::bit_cast<std::uint64_t>(p.y_m)};
  if (const auto it = cached_.find(key); it != cached_.end()) return it->second;
  if (cached_.size() >= kMaxCachedPoints) cached_.clear();
  const auto v = planner_.nearest_vertex(vec(p));
  cached_.emplace(key, v);
  return v;
}

double TgTravelCost::between_m(const dispatch::Point2& a, const dispatch::Point2& b) const {
  const auto va = vertex_of(a);
  if (!va) return kInf;
  const Eigen::Vector2d pa = planner_.graph().vertices()[static_cast<std::size_t>(*va)].position_m;
  const auto vb = vertex_of(b);
  if (!vb) return kInf;
  const Eigen::Vector2d pb = planner_.graph().vertices()[static_cast<std::size_t>(*vb)].position_m;
  return (vec(a) - pa).norm() + planner_.distance_m(*va, *vb) + (pb - vec(b)).norm();
}

double TgTravelCost::to_job_m(const dispatch::Point2& from, const dispatch::Job& job) const {
  const auto va = vertex_of(from);
  if (!va) return kInf;
  const auto n = static_cast<int>(job.node);
  if (n < 0 || static_cast<std::size_t>(n) >= planner_.graph().vertices().size())
    return between_m(from, job.position_m);
  const Eigen::Vector2d pa = planner_.graph().vertices()[static_cast<std::size_t>(*va)].position_m;
  return (vec(from) - pa).norm() + planner_.distance_m(*va, n);
}

double TgTravelCost::between_jobs_m(const dispatch::Job& a, const dispatch::Job& b) const {
  const auto n = planner_.graph().vertices().size();
  if (a.node >= n || b.node >= n) return between_m(a.position_m, b.position_m);
  return planner_.distance_m(static_cast<int>(a.node), static_cast<int>(b.node));
}

}  // namespace centibots::twin
