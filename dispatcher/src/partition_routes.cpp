#include "centibots/dispatch/partition_routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace centibots::dispatch {
namespace {

constexpr double kBig = 1e12;  // unreachable: very far, but still comparable and summable
constexpr double kEps = 1e-6;
constexpr std::size_t kStart = std::numeric_limits<std::size_t>::max();  // "the start" as a stop
constexpr std::size_t kNoPost = kStart - 1;  // a route without a link post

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
  /// The walk from a route's last stop to its post (none: nothing to walk).
  [[nodiscard]] double end(std::size_t last, std::size_t post) const {
    return post == kNoPost ? 0.0 : leg(last, post);
  }
  [[nodiscard]] double job_m() const { return job_m_; }
  [[nodiscard]] double route(const std::vector<std::size_t>& r, std::size_t post) const {
    double c = 0.0;
    std::size_t prev = kStart;
    for (std::size_t j : r) {
      c += leg(prev, j) + job_m_;
      prev = j;
    }
    return c + end(prev, post);
  }
  /// No route through job j is shorter than the drive to it and its work: a floor for the
  /// makespan, which no search can go below.
  [[nodiscard]] double makespan_floor() const {
    double f = 0.0;
    for (std::size_t j = 0; j < n_; ++j) f = std::max(f, start_[j] + job_m_);
    return f;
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

/// The cost change of removing position i of r (its neighbours join up).
double removal_delta(const std::vector<std::size_t>& r, std::size_t i, std::size_t post,
                     const Legs& legs) {
  const std::size_t p = before(r, i);
  double d = -legs.leg(p, r[i]) - legs.job_m();
  if (i + 1 < r.size()) d += legs.leg(p, r[i + 1]) - legs.leg(r[i], r[i + 1]);
  else d += legs.end(p, post) - legs.end(r[i], post);
  return d;
}

/// The cost change of inserting job x before position p of r (p == r.size(): at the end).
double insertion_delta(const std::vector<std::size_t>& r, std::size_t p, std::size_t x,
                       std::size_t post, const Legs& legs) {
  const std::size_t prev = before(r, p);
  double d = legs.leg(prev, x) + legs.job_m();
  if (p < r.size()) d += legs.leg(x, r[p]) - legs.leg(prev, r[p]);
  else d += legs.end(x, post) - legs.end(prev, post);
  return d;
}

/// The cost change of putting job x in place of position i of r.
double replace_delta(const std::vector<std::size_t>& r, std::size_t i, std::size_t x,
                     std::size_t post, const Legs& legs) {
  const std::size_t p = before(r, i);
  double d = legs.leg(p, x) - legs.leg(p, r[i]);
  if (i + 1 < r.size()) d += legs.leg(x, r[i + 1]) - legs.leg(r[i], r[i + 1]);
  else d += legs.end(x, post) - legs.end(r[i], post);
  return d;
}

/// Shortens one open route in place: 2-opt (reverse a segment; the end is free but for the
/// walk to the post) and or-opt (move one job elsewhere in the route) until neither helps.
void polish(std::vector<std::size_t>& r, std::size_t post, const Legs& legs) {
  const std::size_t m = r.size();
  for (int pass = 0; pass < 50; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i + 1 < m; ++i) {
      for (std::size_t j = i + 1; j < m; ++j) {
        const std::size_t p = before(r, i);
        const double was = legs.leg(p, r[i]) +
                           (j + 1 < m ? legs.leg(r[j], r[j + 1]) : legs.end(r[j], post));
        const double now = legs.leg(p, r[j]) +
                           (j + 1 < m ? legs.leg(r[i], r[j + 1]) : legs.end(r[i], post));
        if (now + kEps < was) {
          std::reverse(r.begin() + static_cast<std::ptrdiff_t>(i),
                       r.begin() + static_cast<std::ptrdiff_t>(j + 1));
          improved = true;
        }
      }
    }
    // or-opt in O(1) per candidate: remove job i, then insert it into the slot p of the rest
    // (the slot before rest[p]; p == m - 1: at the end, before the walk to the post).
    for (std::size_t i = 0; i < m && m > 1; ++i) {
      const std::size_t x = r[i];
      const double removed = removal_delta(r, i, post, legs);
      auto rest_at = [&](std::size_t p) { return r[p < i ? p : p + 1]; };
      std::size_t best_at = i;
      double best = -kEps;
      for (std::size_t p = 0; p < m; ++p) {
        if (p == i) continue;  // where it was
        const std::size_t u = p == 0 ? kStart : rest_at(p - 1);
        const double inserted =
            p + 1 < m ? legs.leg(u, x) + legs.job_m() + legs.leg(x, rest_at(p)) - legs.leg(u, rest_at(p))
                      : legs.leg(u, x) + legs.job_m() + legs.end(x, post) - legs.end(u, post);
        if (removed + inserted < best) {
          best = removed + inserted;
          best_at = p;
        }
      }
      if (best_at != i) {
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
        r.insert(r.begin() + static_cast<std::ptrdiff_t>(best_at), x);
        improved = true;
      }
    }
    if (!improved) break;
  }
}

/// The routes being balanced: each with its post (kNoPost: none) and its cost.
struct Routes {
  std::vector<std::vector<std::size_t>> stops;
  std::vector<std::size_t> post;
  std::vector<double> cost;
  std::size_t work = 0;  ///< pairs of positions looked at by best_move: the search's effort
  void recost(std::size_t r, const Legs& legs) { cost[r] = legs.route(stops[r], post[r]); }
};

/// The best move between two routes; applied when it lowers the longer of the two.
struct Move {
  enum class Kind : std::uint8_t { none, relocate_ab, relocate_ba, swap, tails, posts } kind = Kind::none;
  std::size_t i = 0, j = 0;  ///< positions in a and b
  double max_m = 0.0, sum_m = 0.0;
  [[nodiscard]] bool better_than(double max_m2, double sum_m2) const {
    return max_m + kEps < max_m2 || (std::abs(max_m - max_m2) <= kEps && sum_m + kEps < sum_m2);
  }
};

/// pre[i]: the cost of r[0, i) from the start; suf[i]: the cost of r[i, end) and the walk to
/// the post, without the leg into r[i] (so a tail can be joined to another route's head in
/// O(1); a tail takes its route's post along).
void prefix_suffix(const std::vector<std::size_t>& r, std::size_t post, const Legs& legs,
                   std::vector<double>& pre, std::vector<double>& suf) {
  const std::size_t m = r.size();
  pre.assign(m + 1, 0.0);
  suf.assign(m + 1, 0.0);
  for (std::size_t i = 0; i < m; ++i) pre[i + 1] = pre[i] + legs.leg(before(r, i), r[i]) + legs.job_m();
  for (std::size_t i = m; i-- > 0;) {
    suf[i] = suf[i + 1] + legs.job_m() + (i + 1 < m ? legs.leg(r[i], r[i + 1]) : legs.end(r[i], post));
  }
}

Move best_move(Routes& rs, std::size_t ra, std::size_t rb, const Legs& legs) {
  const auto& a = rs.stops[ra];
  const auto& b = rs.stops[rb];
  rs.work += (a.size() + 1) * (b.size() + 1);
  const std::size_t qa = rs.post[ra], qb = rs.post[rb];
  const double ca = rs.cost[ra], cb = rs.cost[rb];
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
    const std::size_t qf = dir == 0 ? qa : qb, qt = dir == 0 ? qb : qa;
    const double cf = dir == 0 ? ca : cb;
    const double ct = dir == 0 ? cb : ca;
    if (from.size() < 2) continue;
    for (std::size_t i = 0; i < from.size(); ++i) {
      const double nf = cf + removal_delta(from, i, qf, legs);
      for (std::size_t p = 0; p <= to.size(); ++p) {
        const double nt = ct + insertion_delta(to, p, from[i], qt, legs);
        if (dir == 0) consider(Move::Kind::relocate_ab, i, p, nf, nt);
        else consider(Move::Kind::relocate_ba, p, i, nt, nf);
      }
    }
  }
  // Swap two jobs in place.
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      consider(Move::Kind::swap, i, j, ca + replace_delta(a, i, b[j], qa, legs),
               cb + replace_delta(b, j, a[i], qb, legs));
    }
  }
  // Exchange tails, posts with them: a[0, i) + b[j, end) and b[0, j) + a[i, end) (2-opt*).
  std::vector<double> pa, sa, pb, sb;
  prefix_suffix(a, qa, legs, pa, sa);
  prefix_suffix(b, qb, legs, pb, sb);
  for (std::size_t i = 0; i <= a.size(); ++i) {
    for (std::size_t j = 0; j <= b.size(); ++j) {
      if ((i == 0 && j == 0) || (i == a.size() && j == b.size())) continue;
      const bool a_keeps = i > 0 || j < b.size();
      const bool b_keeps = j > 0 || i < a.size();
      if (!a_keeps || !b_keeps) continue;
      const double na = pa[i] + (j < b.size() ? legs.leg(before(a, i), b[j]) + sb[j]
                                              : legs.end(before(a, i), qb));
      const double nb = pb[j] + (i < a.size() ? legs.leg(before(b, j), a[i]) + sa[i]
                                              : legs.end(before(b, j), qa));
      consider(Move::Kind::tails, i, j, na, nb);
    }
  }
  // Exchange the posts (or hand one over).
  if (qa != qb && !a.empty() && !b.empty()) {
    consider(Move::Kind::posts, 0, 0, ca - legs.end(a.back(), qa) + legs.end(a.back(), qb),
             cb - legs.end(b.back(), qb) + legs.end(b.back(), qa));
  }
  return best;
}

void apply(const Move& m, Routes& rs, std::size_t ra, std::size_t rb) {
  auto& a = rs.stops[ra];
  auto& b = rs.stops[rb];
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
      std::swap(rs.post[ra], rs.post[rb]);
      return;
    }
    case Move::Kind::posts:
      std::swap(rs.post[ra], rs.post[rb]);
      return;
  }
}

/// Pairwise descent: for every pair of routes, longest first, apply the best move that lowers
/// the longer of the two, until a pass changes nothing. Only pairs with a route changed since
/// they were last looked at can have a move (`dirty`), so only those are looked at again.
void descend(Routes& rs, std::vector<char> dirty, const Legs& legs, const RouteBalanceParams& params) {
  const std::size_t k = rs.stops.size();
  std::vector<std::size_t> order(k);
  for (std::size_t round = 0; round < params.max_rounds; ++round) {
    if (params.cancel && params.cancel()) break;
    std::vector<char> changed(k, 0);
    // Longest first: the makespan is the longest route's time.
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return rs.cost[x] != rs.cost[y] ? rs.cost[x] > rs.cost[y] : x < y;
    });
    for (std::size_t oa = 0; oa < k; ++oa) {
      const std::size_t ra = order[oa];
      for (std::size_t ob = oa + 1; ob < k; ++ob) {
        const std::size_t rb = order[ob];
        if (!dirty[ra] && !dirty[rb] && !changed[ra] && !changed[rb]) continue;
        const Move m = best_move(rs, ra, rb, legs);
        if (m.kind == Move::Kind::none) continue;
        apply(m, rs, ra, rb);
        polish(rs.stops[ra], rs.post[ra], legs);
        polish(rs.stops[rb], rs.post[rb], legs);
        rs.recost(ra, legs);
        rs.recost(rb, legs);
        changed[ra] = changed[rb] = 1;
      }
    }
    if (std::find(changed.begin(), changed.end(), 1) == changed.end()) break;
    dirty = std::move(changed);
  }
}

/// The makespan, then the total: what the search lowers.
struct Score {
  double max_m = 0.0, sum_m = 0.0;
  [[nodiscard]] bool better_than(const Score& o) const {
    return max_m + kEps < o.max_m || (std::abs(max_m - o.max_m) <= kEps && sum_m + kEps < o.sum_m);
  }
};
Score score_of(const Routes& rs) {
  return {*std::max_element(rs.cost.begin(), rs.cost.end()),
          std::accumulate(rs.cost.begin(), rs.cost.end(), 0.0)};
}

/// The kick of the iterated local search: 1-3 jobs, the first from the longest route, each
/// to one of the three cheapest insertions in another route, whatever that does to the
/// makespan. Returns which routes it changed.
std::vector<char> kick(Routes& rs, const Legs& legs, std::mt19937_64& rng) {
  const std::size_t k = rs.stops.size();
  std::vector<char> touched(k, 0);
  const std::size_t moves = 1 + rng() % 3;
  struct Slot {
    double delta;
    std::size_t route, at;
  };
  std::vector<Slot> slots;
  for (std::size_t n = 0; n < moves; ++n) {
    const std::size_t from =
        n == 0 ? static_cast<std::size_t>(std::max_element(rs.cost.begin(), rs.cost.end()) - rs.cost.begin())
               : rng() % k;
    if (rs.stops[from].size() < 2) continue;
    const std::size_t i = rng() % rs.stops[from].size();
    const std::size_t x = rs.stops[from][i];
    slots.clear();
    for (std::size_t r = 0; r < k; ++r) {
      if (r == from) continue;
      for (std::size_t p = 0; p <= rs.stops[r].size(); ++p)
        slots.push_back({insertion_delta(rs.stops[r], p, x, rs.post[r], legs), r, p});
    }
    if (slots.empty()) continue;
    const std::size_t pick = std::min<std::size_t>(3, slots.size());
    std::partial_sort(slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(pick), slots.end(),
                      [](const Slot& u, const Slot& v) { return u.delta < v.delta; });
    const Slot& s = slots[rng() % pick];
    rs.stops[from].erase(rs.stops[from].begin() + static_cast<std::ptrdiff_t>(i));
    rs.stops[s.route].insert(rs.stops[s.route].begin() + static_cast<std::ptrdiff_t>(s.at), x);
    for (const std::size_t r : {from, s.route}) {
      polish(rs.stops[r], rs.post[r], legs);
      rs.recost(r, legs);
      touched[r] = 1;
    }
  }
  return touched;
}

}  // namespace

double route_cost_m(const std::vector<Job>& jobs, const std::vector<std::size_t>& route,
                    const Point2& start_m, const TravelCost& cost, double job_cost_m,
                    std::optional<std::size_t> post) {
  double c = 0.0;
  const Job* prev = nullptr;
  for (std::size_t j : route) {
    c += finite(prev ? cost.between_jobs_m(*prev, jobs[j]) : cost.to_job_m(start_m, jobs[j])) +
         job_cost_m;
    prev = &jobs[j];
  }
  if (post && prev) c += finite(cost.between_jobs_m(*prev, jobs[*post]));
  else if (post) c += finite(cost.to_job_m(start_m, jobs[*post]));
  return c;
}

std::vector<std::vector<std::size_t>> balance_routes(
    const std::vector<Job>& jobs, std::vector<std::vector<std::size_t>> routes,
    const Point2& start_m, const TravelCost& cost, const RouteBalanceParams& params,
    RoutePosts* posts) {
  if (routes.size() < 2 || jobs.empty()) return routes;
  const std::size_t k = routes.size();
  const Legs legs(jobs, start_m, cost, params.job_cost_m);
  Routes rs{std::move(routes), std::vector<std::size_t>(k, kNoPost), std::vector<double>(k)};
  if (posts) {
    for (std::size_t r = 0; r < k && r < posts->size(); ++r) {
      if ((*posts)[r]) rs.post[r] = *(*posts)[r];
    }
  }
  for (std::size_t r = 0; r < k; ++r) {
    polish(rs.stops[r], rs.post[r], legs);
    rs.recost(r, legs);
  }
  descend(rs, std::vector<char>(k, 1), legs, params);
  // The kicks' effort in units of the first descent's (a deterministic bound on the time,
  // whatever the number of routes and their lengths).
  const std::size_t budget = static_cast<std::size_t>(params.effort * static_cast<double>(rs.work));
  rs.work = 0;
  Routes best = rs;
  Score best_score = score_of(best);
  const double floor_m = legs.makespan_floor();
  std::mt19937_64 rng(params.seed);
  std::size_t spent = 0;
  for (std::size_t n = 0; n < params.kicks && spent < budget && best_score.max_m > floor_m + kEps; ++n) {
    if (params.cancel && params.cancel()) break;
    rs = best;
    rs.work = 0;
    descend(rs, kick(rs, legs, rng), legs, params);
    spent += rs.work;
    if (const Score s = score_of(rs); s.better_than(best_score)) {
      best = rs;
      best_score = s;
    }
  }
  if (posts) {
    posts->assign(k, std::nullopt);
    for (std::size_t r = 0; r < k; ++r) {
      if (best.post[r] != kNoPost) (*posts)[r] = best.post[r];
    }
  }
  return std::move(best.stops);
}

}  // namespace centibots::dispatch
