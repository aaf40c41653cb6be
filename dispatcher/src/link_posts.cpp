#include "centibots/dispatch/link_posts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace centibots::dispatch {
namespace {

/// Whether a robot at `a` hears one at `b`: by the radio model when there is one, else when
/// the travel between them (asked only then) is within spacing_m.
template <class Travel>
bool hears(const LinkConfig& config, const LinkModel* radio, const Point2& a, const Point2& b, Travel travel_m) {
  return radio ? radio->hears(a, b) : travel_m() <= config.spacing_m;
}

}  // namespace

std::vector<std::size_t> link_chain(const Point2& start_m, const Job& target,
                                    const std::vector<Job>& sites, const TravelCost& cost,
                                    const LinkConfig& config, const LinkModel* radio) {
  std::vector<std::size_t> chain;
  if (!(config.spacing_m > 0.0)) return chain;
  const double total = cost.to_job_m(start_m, target);
  if (!std::isfinite(total)) return chain;
  const std::size_t n = sites.size();
  std::vector<double> from(n), to(n);
  for (std::size_t i = 0; i < n; ++i) {
    from[i] = cost.to_job_m(start_m, sites[i]);
    to[i] = cost.between_jobs_m(sites[i], target);
  }
  std::optional<std::size_t> last;
  double reached_m = 0.0;  // the last post's travel from the start
  const auto at = [&](std::optional<std::size_t> i) { return i ? sites[*i].position_m : start_m; };
  while (!hears(config, radio, at(last), target.position_m, [&] { return last ? to[*last] : total; })) {
    // The site on the way that gets farthest from the start in one hop (a strictly farther
    // one each time, so the chain ends).
    std::optional<std::size_t> best;
    double best_from = reached_m;
    for (std::size_t i = 0; i < n; ++i) {
      if (sites[i].id == target.id || !(from[i] + to[i] <= total + config.detour_m)) continue;
      if (!(from[i] > best_from)) continue;
      const auto hop_m = [&] { return last ? cost.between_jobs_m(sites[*last], sites[i]) : from[i]; };
      if (!hears(config, radio, at(last), sites[i].position_m, hop_m)) continue;
      best = i;
      best_from = from[i];
    }
    if (!best) break;  // a gap with no site on the way: the chain reaches this far
    chain.push_back(*best);
    last = best;
    reached_m = best_from;
  }
  return chain;
}

std::vector<std::optional<Job>> tour_link_posts(const Point2& start_m, const std::vector<TourEnd>& tours,
                                                const std::vector<Job>& sites, const TravelCost& cost,
                                                const LinkConfig& config, const LinkModel* radio) {
  std::vector<std::optional<Job>> posts(tours.size());
  if (!(config.spacing_m > 0.0)) return posts;
  // Farthest tour end first: its robot reports last, so its chain matters most.
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t r = 0; r < tours.size(); ++r) {
    if (!tours[r].last) continue;
    const double d = cost.to_job_m(start_m, *tours[r].last);
    if (std::isfinite(d) && !hears(config, radio, start_m, tours[r].last->position_m, [d] { return d; }))
      order.emplace_back(-d, r);
  }
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> wanted;
  std::set<JobId> seen;
  for (const auto& [minus_d, r] : order) {
    for (const std::size_t i : link_chain(start_m, *tours[r].last, sites, cost, config, radio)) {
      if (seen.insert(sites[i].id).second) wanted.push_back(i);
    }
  }
  for (const std::size_t i : wanted) {
    std::optional<std::size_t> best;
    double best_at_m = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < tours.size(); ++r) {
      if (!tours[r].last || posts[r]) continue;
      const double walk_m = cost.between_jobs_m(*tours[r].last, sites[i]);
      if (!(walk_m <= config.max_walk_m)) continue;
      if (const double at_m = tours[r].length_m + walk_m; at_m < best_at_m) {
        best = r;
        best_at_m = at_m;
      }
    }
    if (best) posts[*best] = sites[i];
  }
  return posts;
}

}  // namespace centibots::dispatch
