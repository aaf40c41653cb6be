#include "centibots/dispatch/partition.hpp"

#include "centibots/dispatch/partition_routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace centibots::dispatch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Unreachable pairs still need an order: treat them as very far but comparable.
double finite(double c) { return std::isfinite(c) ? c : std::numeric_limits<double>::max(); }

std::vector<std::size_t> seed_medoids(const std::vector<Job>& jobs, std::size_t k,
                                      const Point2& start_m, const TravelCost& cost) {
  // Farthest-point seeding (Gonzalez): deterministic and spreads seeds over the building.
  std::vector<double> nearest(jobs.size(), kInf);
  std::vector<std::size_t> seeds;
  std::size_t first = 0;
  double best = -1.0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const double c = finite(cost.to_job_m(start_m, jobs[i]));
    if (c > best) {
      best = c;
      first = i;
    }
  }
  seeds.push_back(first);
  while (seeds.size() < k) {
    const Job& last = jobs[seeds.back()];
    std::size_t next = 0;
    double far = -1.0;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      nearest[i] = std::min(nearest[i], finite(cost.between_jobs_m(last, jobs[i])));
      if (nearest[i] > far) {
        far = nearest[i];
        next = i;
      }
    }
    seeds.push_back(next);
  }
  return seeds;
}

// Capacity-constrained assignment: all (job, medoid) pairs by increasing cost, each job to the
// first cluster with room, but never at more than max_detour_m beyond its nearest medoid (a
// job in a room of its own is not dragged across the building to even out the counts); jobs
// left over go to their nearest cluster. Returns the cluster of each job.
std::vector<std::size_t> assign_balanced(const std::vector<Job>& jobs,
                                         const std::vector<std::size_t>& medoids,
                                         const std::vector<std::size_t>& capacity,
                                         double max_detour_m, const TravelCost& cost) {
  const std::size_t k = medoids.size();
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  pairs.reserve(jobs.size() * k);
  std::vector<double> nearest(jobs.size(), kInf);
  std::vector<std::size_t> nearest_c(jobs.size(), 0);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    for (std::size_t c = 0; c < k; ++c) {
      const double d = finite(cost.between_jobs_m(jobs[medoids[c]], jobs[i]));
      pairs.emplace_back(d, i, c);
      if (d < nearest[i]) nearest[i] = d, nearest_c[i] = c;
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::size_t> cluster(jobs.size(), k);
  std::vector<std::size_t> size(k, 0);
  for (const auto& [d_m, i, c] : pairs) {
    if (cluster[i] != k || size[c] >= capacity[c] || d_m > nearest[i] + max_detour_m) continue;
    cluster[i] = c;
    ++size[c];
  }
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (cluster[i] == k) cluster[i] = nearest_c[i];
  }
  return cluster;
}

double mean_spacing_m(const std::vector<Job>& jobs, const TravelCost& cost) {
  if (jobs.size() < 2) return 0.0;
  double sum = 0.0;
  for (const Job& a : jobs) {
    double nearest = kInf;
    for (const Job& b : jobs) {
      if (a.id != b.id) nearest = std::min(nearest, cost.between_jobs_m(a, b));
    }
    sum += std::isfinite(nearest) ? nearest : 0.0;
  }
  return sum / static_cast<double>(jobs.size());
}

// Capacities summing to at least n. By time: x_c = (T - a_c) / per_job with T such that
// sum x_c = n, at least one job each; rounded up.
std::vector<std::size_t> capacities(const std::vector<Job>& jobs,
                                    const std::vector<std::size_t>& medoids, const Point2& start_m,
                                    double per_job_m, const PartitionParams& params,
                                    const TravelCost& cost) {
  const std::size_t k = medoids.size();
  const double n = static_cast<double>(jobs.size());
  if (!params.balance_by_time || per_job_m <= 0.0) {
    return std::vector<std::size_t>(k, (jobs.size() + k - 1) / k);
  }
  std::vector<double> approach(k);
  double sum_a = 0.0;
  for (std::size_t c = 0; c < k; ++c) {
    approach[c] = std::min(finite(cost.to_job_m(start_m, jobs[medoids[c]])), 1e12);
    sum_a += approach[c];
  }
  const double t = (n * per_job_m + sum_a) / static_cast<double>(k);
  std::vector<double> x(k);
  double sum_x = 0.0;
  for (std::size_t c = 0; c < k; ++c) {
    x[c] = std::max(1.0, (t - approach[c]) / per_job_m);
    sum_x += x[c];
  }
  std::vector<std::size_t> cap(k);
  for (std::size_t c = 0; c < k; ++c) {
    cap[c] = static_cast<std::size_t>(std::ceil(x[c] * n / sum_x));
  }
  return cap;
}

std::size_t medoid_of(const std::vector<Job>& jobs, const std::vector<std::size_t>& members,
                      const TravelCost& cost) {
  std::size_t best = members.front();
  double best_sum = kInf;
  for (std::size_t a : members) {
    double sum = 0.0;
    for (std::size_t b : members) sum += finite(cost.between_jobs_m(jobs[a], jobs[b]));
    if (sum < best_sum) {
      best_sum = sum;
      best = a;
    }
  }
  return best;
}

// An open path through `members` from `from`: nearest neighbour, then 2-opt (reversing a
// segment when that shortens the path; the end is free, so the last edge may vanish).
std::vector<std::size_t> open_tour(const std::vector<Job>& jobs, std::vector<std::size_t> members,
                                   const Point2& from, const TravelCost& cost) {
  std::vector<std::size_t> tour;
  Point2 at = from;
  const Job* last = nullptr;
  while (!members.empty()) {
    std::size_t best = 0;
    double best_c = kInf;
    for (std::size_t m = 0; m < members.size(); ++m) {
      const Job& j = jobs[members[m]];
      const double c = finite(last ? cost.between_jobs_m(*last, j) : cost.to_job_m(at, j));
      if (c < best_c) {
        best_c = c;
        best = m;
      }
    }
    tour.push_back(members[best]);
    last = &jobs[members[best]];
    members.erase(members.begin() + static_cast<std::ptrdiff_t>(best));
  }
  auto d = [&](std::size_t a, std::size_t b) {
    return finite(cost.between_jobs_m(jobs[a], jobs[b]));
  };
  auto d0 = [&](std::size_t b) { return finite(cost.to_job_m(from, jobs[b])); };
  const std::size_t m = tour.size();
  for (int pass = 0; pass < 20; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i + 1 < m; ++i) {
      for (std::size_t j = i + 1; j < m; ++j) {
        // Reverse tour[i..j]: edges (i-1, i) and (j, j+1) become (i-1, j) and (i, j+1).
        const double before = (i == 0 ? d0(tour[i]) : d(tour[i - 1], tour[i])) +
                              (j + 1 < m ? d(tour[j], tour[j + 1]) : 0.0);
        const double after = (i == 0 ? d0(tour[j]) : d(tour[i - 1], tour[j])) +
                             (j + 1 < m ? d(tour[i], tour[j + 1]) : 0.0);
        if (after + 1e-9 < before) {
          std::reverse(tour.begin() + static_cast<std::ptrdiff_t>(i),
                       tour.begin() + static_cast<std::ptrdiff_t>(j + 1));
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  return tour;
}

/// The tours' link posts (link_posts.hpp) as indices into `jobs`: posts are job places.
RoutePosts tour_posts(const std::vector<Job>& jobs, const std::vector<std::vector<std::size_t>>& tours,
                      const Point2& start_m, const TravelCost& cost, const PartitionParams& params,
                      const LinkModel* radio) {
  std::vector<TourEnd> ends(tours.size());
  for (std::size_t c = 0; c < tours.size(); ++c) {
    if (tours[c].empty()) continue;
    ends[c] = {jobs[tours[c].back()], route_cost_m(jobs, tours[c], start_m, cost, params.job_cost_m)};
  }
  std::map<JobId, std::size_t> index_of;
  for (std::size_t i = 0; i < jobs.size(); ++i) index_of.emplace(jobs[i].id, i);
  RoutePosts posts(tours.size());
  const auto chosen = tour_link_posts(start_m, ends, jobs, cost, params.links, radio);
  for (std::size_t c = 0; c < tours.size(); ++c) {
    if (chosen[c]) posts[c] = index_of.at(chosen[c]->id);
  }
  return posts;
}

}  // namespace

std::vector<JobCluster> partition_jobs(const std::vector<Job>& jobs, std::size_t k,
                                       const Point2& start_m, const TravelCost& cost,
                                       const PartitionParams& params, const LinkModel* radio) {
  if (jobs.empty()) return {};
  k = std::clamp<std::size_t>(k, 1, jobs.size());
  std::vector<std::size_t> medoids = seed_medoids(jobs, k, start_m, cost);
  const double spacing_m = mean_spacing_m(jobs, cost);
  const double per_job_m = params.balance_by_time ? params.job_cost_m + spacing_m : 0.0;
  const double max_detour_m = 2.0 * (params.job_cost_m + spacing_m);
  auto assign = [&] {
    return assign_balanced(jobs, medoids,
                           capacities(jobs, medoids, start_m, per_job_m, params, cost),
                           max_detour_m, cost);
  };
  std::vector<std::size_t> cluster = assign();
  for (std::size_t it = 0; it < params.max_iterations; ++it) {
    if (params.cancel && params.cancel()) break;
    std::vector<std::vector<std::size_t>> members(k);
    for (std::size_t i = 0; i < jobs.size(); ++i) members[cluster[i]].push_back(i);
    std::vector<std::size_t> updated(k);
    for (std::size_t c = 0; c < k; ++c) {
      updated[c] = members[c].empty() ? medoids[c] : medoid_of(jobs, members[c], cost);
    }
    if (updated == medoids) break;
    medoids = std::move(updated);
    cluster = assign();
  }
  std::vector<std::vector<std::size_t>> members(k);
  for (std::size_t i = 0; i < jobs.size(); ++i) members[cluster[i]].push_back(i);
  std::vector<std::vector<std::size_t>> tours(k);
  for (std::size_t c = 0; c < k; ++c) tours[c] = open_tour(jobs, members[c], start_m, cost);
  const bool balance = params.balance_by_time && params.balance_routes;
  const bool links = params.links.spacing_m > 0.0;
  RouteBalanceParams rb;
  rb.job_cost_m = params.job_cost_m;
  rb.kicks = params.kicks;
  rb.cancel = params.cancel;
  if (balance) {
    // The regions are compact; now even out their times (partition_routes.hpp). With link
    // posts, a descent first: the posts go toward where its tours end (tour_posts), then
    // the search balances the tours with the walks to their posts.
    RouteBalanceParams first = rb;
    if (links) first.kicks = 0;
    tours = balance_routes(jobs, std::move(tours), start_m, cost, first);
  }
  RoutePosts posts(k);
  if (links) {
    posts = tour_posts(jobs, tours, start_m, cost, params, radio);
    if (balance) tours = balance_routes(jobs, std::move(tours), start_m, cost, rb, &posts);
  }
  std::vector<JobCluster> out(k);
  for (std::size_t c = 0; c < k; ++c) {
    out[c].medoid = jobs[tours[c].empty() ? medoids[c] : medoid_of(jobs, tours[c], cost)];
    for (std::size_t i : tours[c]) out[c].jobs.push_back(jobs[i].id);
    if (posts[c] && !tours[c].empty()) out[c].post = jobs[*posts[c]];
  }
  return out;
}

}  // namespace centibots::dispatch
