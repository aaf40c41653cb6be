#include "centibots/dispatch/partition_routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace centibots::dispatch {
namespace {

constexpr double kBig = 1e12;  // unreachable: very far, but still comparable and summable
constexpr double kEps = 1e-6;
constexpr std::size_t kStart = std::numeric_limits<std::size_t>::max();  // "the start" as a stop

double finite(double c) { return std::isfinite(c) ? std::min(c, kBig) : kBig; }

/// Travel between stops (jobs or the start), looked up once: every move below is evaluated
/// in O(1) from its neighbours.
class Legs {
 public:
  Legs(const std::vector<Job>& jobs, const Point2& start_m, const TravelCost& cost, double job_m)
      : n_(jobs.size()), job_m_(job_m), start_(n_), between_(n_ * n_) {
    for (std::size_t a = 0; a < n_; ++a) {
      start_[a] = finite(cost.to_job_m(start_m, jobs[a]));
      for (std::size_t b = 0; b < n_; ++b) {
        between_[a * n_ + b] = a == b ? 0.0 : finite(cost.between_jobs_m(jobs[a], jobs[b]));
      }
    }
  }
  [[nodiscard]] double leg(std::size_t from, std::size_t to) const {
    return from == kStart ? start_[to] : between_[from * n_ + to];
  }
  [[nodiscard]] double job_m() const { return job_m_; }
  [[nodiscard]] double route(const std::vector<std::size_t>& r) const {
    double c = 0.0;
    std::size_t prev = kStart;
    for (std::size_t j : r) {
      c += leg(prev, j) + job_m_;
      prev = j;
    }
    return c;
  }

 private:
  std::size_t n_;
  double job_m_;
  std::vector<double> start_;
  std::vector<double> between_;
};

std::size_t before(const std::vector<std::size_t>& r, std::size_t i) {
  return i == 0 ? kStart : r[i - 1];
}

/// Shortens one open route in place: 2-opt (reverse a segment; the end is free) and or-opt
/// (move one job elsewhere in the route) until neither helps.
void polish(std::vector<std::size_t>& r, const Legs& legs) {
  const std::size_t m = r.size();
  for (int pass = 0; pass < 50; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i + 1 < m; ++i) {
      for (std::size_t j = i + 1; j < m; ++j) {
        const std::size_t p = before(r, i);
        const double was = legs.leg(p, r[i]) + (j + 1 < m ? legs.leg(r[j], r[j + 1]) : 0.0);
        const double now = legs.leg(p, r[j]) + (j + 1 < m ? legs.leg(r[i], r[j + 1]) : 0.0);
        if (now + kEps < was) {
          std::reverse(r.begin() + static_cast<std::ptrdiff_t>(i),
                       r.begin() + static_cast<std::ptrdiff_t>(j + 1));
          improved = true;
        }
      }
    }
    for (std::size_t i = 0; i < m && m > 1; ++i) {
      const double base = legs.route(r);
      std::vector<std::size_t> rest = r;
      const std::size_t x = rest[i];
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      std::size_t best_at = i;
      double best = base;
      for (std::size_t p = 0; p <= rest.size(); ++p) {
        if (p == i) continue;
        std::vector<std::size_t> t = rest;
        t.insert(t.begin() + static_cast<std::ptrdiff_t>(p), x);
        if (const double c = legs.route(t); c + kEps < best) {
          best = c;
          best_at = p;
        }
      }
      if (best_at != i) {
        rest.insert(rest.begin() + static_cast<std::ptrdiff_t>(best_at), x);
        r = std::move(rest);
        improved = true;
      }
    }
    if (!improved) break;
  }
}

/// The best move between two routes; applied when it lowers the longer of the two.
struct Move {
  enum class Kind : std::uint8_t { none, relocate_ab, relocate_ba, swap, tails } kind = Kind::none;
  std::size_t i = 0, j = 0;  ///< positions in a and b
  double max_m = 0.0, sum_m = 0.0;
  [[nodiscard]] bool better_than(double max_m2, double sum_m2) const {
    return max_m + kEps < max_m2 || (std::abs(max_m - max_m2) <= kEps && sum_m + kEps < sum_m2);
  }
};

/// The cost change of removing position i of r (its neighbours join up).
double removal_delta(const std::vector<std::size_t>& r, std::size_t i, const Legs& legs) {
  const std::size_t p = before(r, i);
  const bool has_next = i + 1 < r.size();
  double d = -legs.leg(p, r[i]) - legs.job_m();
  if (has_next) d += legs.leg(p, r[i + 1]) - legs.leg(r[i], r[i + 1]);
  return d;
}

/// The cost change of inserting job x before position p of r (p == r.size(): at the end).
double insertion_delta(const std::vector<std::size_t>& r, std::size_t p, std::size_t x,
                       const Legs& legs) {
  const std::size_t prev = before(r, p);
  double d = legs.leg(prev, x) + legs.job_m();
  if (p < r.size()) d += legs.leg(x, r[p]) - legs.leg(prev, r[p]);
  return d;
}

/// The cost change of putting job x in place of position i of r.
double replace_delta(const std::vector<std::size_t>& r, std::size_t i, std::size_t x,
                     const Legs& legs) {
  const std::size_t p = before(r, i);
  double d = legs.leg(p, x) - legs.leg(p, r[i]);
  if (i + 1 < r.size()) d += legs.leg(x, r[i + 1]) - legs.leg(r[i], r[i + 1]);
  return d;
}

/// pre[i]: the cost of r[0, i) from the start; suf[i]: the cost of r[i, end) without the leg
/// into r[i] (so a tail can be joined to another route's head in O(1)).
void prefix_suffix(const std::vector<std::size_t>& r, const Legs& legs, std::vector<double>& pre,
                   std::vector<double>& suf) {
  const std::size_t m = r.size();
  pre.assign(m + 1, 0.0);
  suf.assign(m + 1, 0.0);
  for (std::size_t i = 0; i < m; ++i) pre[i + 1] = pre[i] + legs.leg(before(r, i), r[i]) + legs.job_m();
  for (std::size_t i = m; i-- > 0;) {
    suf[i] = suf[i + 1] + legs.job_m() + (i + 1 < m ? legs.leg(r[i], r[i + 1]) : 0.0);
  }
}

Move best_move(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b, double ca,
               double cb, const Legs& legs) {
  Move best;
  best.max_m = std::max(ca, cb);
  best.sum_m = ca + cb;
  auto consider = [&](Move::Kind kind, std::size_t i, std::size_t j, double na, double nb) {
    const double mx = std::max(na, nb);
    if (mx + kEps >= std::max(ca, cb)) return;  // must lower the longer route
    Move m{kind, i, j, mx, na + nb};
    if (m.better_than(best.max_m, best.sum_m)) best = m;
  };
  // Relocate one job (a route that has jobs keeps at least one).
  for (int dir = 0; dir < 2; ++dir) {
    const auto& from = dir == 0 ? a : b;
    const auto& to = dir == 0 ? b : a;
    const double cf = dir == 0 ? ca : cb;
    const double ct = dir == 0 ? cb : ca;
    if (from.size() < 2) continue;
    for (std::size_t i = 0; i < from.size(); ++i) {
      const double nf = cf + removal_delta(from, i, legs);
      for (std::size_t p = 0; p <= to.size(); ++p) {
        const double nt = ct + insertion_delta(to, p, from[i], legs);
        if (dir == 0) consider(Move::Kind::relocate_ab, i, p, nf, nt);
        else consider(Move::Kind::relocate_ba, p, i, nt, nf);
      }
    }
  }
  // Swap two jobs in place.
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      consider(Move::Kind::swap, i, j, ca + replace_delta(a, i, b[j], legs),
               cb + replace_delta(b, j, a[i], legs));
    }
  }
  // Exchange tails: a[0, i) + b[j, end) and b[0, j) + a[i, end) (2-opt*).
  std::vector<double> pa, sa, pb, sb;
  prefix_suffix(a, legs, pa, sa);
  prefix_suffix(b, legs, pb, sb);
  for (std::size_t i = 0; i <= a.size(); ++i) {
    for (std::size_t j = 0; j <= b.size(); ++j) {
      if ((i == 0 && j == 0) || (i == a.size() && j == b.size())) continue;
      const bool a_keeps = i > 0 || j < b.size();
      const bool b_keeps = j > 0 || i < a.size();
      if (!a_keeps || !b_keeps) continue;
      const double na = pa[i] + (j < b.size() ? legs.leg(before(a, i), b[j]) + sb[j] : 0.0);
      const double nb = pb[j] + (i < a.size() ? legs.leg(before(b, j), a[i]) + sa[i] : 0.0);
      consider(Move::Kind::tails, i, j, na, nb);
    }
  }
  return best;
}

void apply(const Move& m, std::vector<std::size_t>& a, std::vector<std::size_t>& b) {
  switch (m.kind) {
    case Move::Kind::none:
      return;
    case Move::Kind::relocate_ab: {
      const std::size_t x = a[m.i];
      a.erase(a.begin() + static_cast<std::ptrdiff_t>(m.i));
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(m.j), x);
      return;
    }
    case Move::Kind::relocate_ba: {
      const std::size_t x = b[m.j];
      b.erase(b.begin() + static_cast<std::ptrdiff_t>(m.j));
      a.insert(a.begin() + static_cast<std::ptrdiff_t>(m.i), x);
      return;
    }
    case Move::Kind::swap:
      std::swap(a[m.i], b[m.j]);
      return;
    case Move::Kind::tails: {
      std::vector<std::size_t> na(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(m.i));
      na.insert(na.end(), b.begin() + static_cast<std::ptrdiff_t>(m.j), b.end());
      std::vector<std::size_t> nb(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(m.j));
      nb.insert(nb.end(), a.begin() + static_cast<std::ptrdiff_t>(m.i), a.end());
      a = std::move(na);
      b = std::move(nb);
      return;
    }
  }
}

}  // namespace

double route_cost_m(const std::vector<Job>& jobs, const std::vector<std::size_t>& route,
                    const Point2& start_m, const TravelCost& cost, double job_cost_m) {
  double c = 0.0;
  const Job* prev = nullptr;
  for (std::size_t j : route) {
    c += finite(prev ? cost.between_jobs_m(*prev, jobs[j]) : cost.to_job_m(start_m, jobs[j])) +
         job_cost_m;
    prev = &jobs[j];
  }
  return c;
}

std::vector<std::vector<std::size_t>> balance_routes(
    const std::vector<Job>& jobs, std::vector<std::vector<std::size_t>> routes,
    const Point2& start_m, const TravelCost& cost, const RouteBalanceParams& params) {
  if (routes.size() < 2 || jobs.empty()) return routes;
  const Legs legs(jobs, start_m, cost, params.job_cost_m);
  std::vector<double> c(routes.size());
  for (std::size_t r = 0; r < routes.size(); ++r) {
    polish(routes[r], legs);
    c[r] = legs.route(routes[r]);
  }
  std::vector<std::size_t> order(routes.size());
  for (std::size_t round = 0; round < params.max_rounds; ++round) {
    if (params.cancel && params.cancel()) break;
    bool improved = false;
    // Longest first: the makespan is the longest route's time.
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return c[x] != c[y] ? c[x] > c[y] : x < y;
    });
    for (std::size_t oa = 0; oa < order.size(); ++oa) {
      const std::size_t ra = order[oa];
      for (std::size_t ob = oa + 1; ob < order.size(); ++ob) {
        const std::size_t rb = order[ob];
        const Move m = best_move(routes[ra], routes[rb], c[ra], c[rb], legs);
        if (m.kind == Move::Kind::none) continue;
        apply(m, routes[ra], routes[rb]);
        polish(routes[ra], legs);
        polish(routes[rb], legs);
        c[ra] = legs.route(routes[ra]);
        c[rb] = legs.route(routes[rb]);
        improved = true;
      }
    }
    if (!improved) break;
  }
  return routes;
}

}  // namespace centibots::dispatch
