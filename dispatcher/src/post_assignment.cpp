#include "centibots/dispatch/post_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace centibots::dispatch {
namespace {

using Matrix = std::vector<std::vector<double>>;

/// Size of a maximum matching of rows to columns over the edges that cost at most limit_m
/// (Kuhn's augmenting paths; a few hundred robots and posts at most).
std::size_t matching_size(const Matrix& c, std::size_t cols, double limit_m) {
  std::vector<std::optional<std::size_t>> row_of(cols);
  std::vector<char> seen(cols);
  std::function<bool(std::size_t)> augment = [&](std::size_t r) {
    for (std::size_t j = 0; j < cols; ++j) {
      if (seen[j] || !(c[r][j] <= limit_m)) continue;
      seen[j] = 1;
      if (!row_of[j] || augment(*row_of[j])) {
        row_of[j] = r;
        return true;
      }
    }
    return false;
  };
  std::size_t n = 0;
  for (std::size_t r = 0; r < c.size(); ++r) {
    std::fill(seen.begin(), seen.end(), 0);
    n += augment(r) ? 1 : 0;
  }
  return n;
}

/// Min-sum assignment of every row to a distinct column, rows <= columns (the Hungarian
/// method with potentials, O(rows^2 columns)). Returns the column of each row.
std::vector<std::size_t> min_sum(const Matrix& a, std::size_t cols) {
  const std::size_t n = a.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(cols + 1, 0.0);
  std::vector<std::size_t> p(cols + 1, 0), way(cols + 1, 0);  // p[j]: row (1-based) of column j
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(cols + 1, inf);
    std::vector<char> used(cols + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = p[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= cols; ++j) {
        if (used[j]) continue;
        const double cur = a[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= cols; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<std::size_t> col_of(n, 0);
  for (std::size_t j = 1; j <= cols; ++j) {
    if (p[j] != 0) col_of[p[j] - 1] = j - 1;
  }
  return col_of;
}

}  // namespace

std::vector<std::optional<std::size_t>> bottleneck_assignment(const Matrix& cost_m) {
  const std::size_t rows = cost_m.size();
  std::vector<std::optional<std::size_t>> out(rows);
  if (rows == 0) return out;
  const std::size_t cols = cost_m.front().size();
  if (cols == 0) return out;
  if (rows > cols) {
    // More rows than columns: assign the columns to rows instead.
    Matrix t(cols, std::vector<double>(rows));
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t j = 0; j < cols; ++j) t[j][r] = cost_m[r][j];
    const auto by_col = bottleneck_assignment(t);
    for (std::size_t j = 0; j < cols; ++j)
      if (by_col[j]) out[*by_col[j]] = j;
    return out;
  }
  std::vector<double> levels;
  for (const auto& row : cost_m)
    for (double c : row)
      if (std::isfinite(c)) levels.push_back(c);
  if (levels.empty()) return out;
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  // The most rows that can be matched at all, then the least longest edge that still
  // matches that many (binary search over the distinct costs).
  const std::size_t most = matching_size(cost_m, cols, levels.back());
  std::size_t lo = 0;
  std::size_t hi = levels.size() - 1;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (matching_size(cost_m, cols, levels[mid]) == most) hi = mid;
    else lo = mid + 1;
  }
  const double limit_m = levels[lo];
  // Min-sum over the edges within the limit; every other edge costs more than any sum of
  // allowed ones, so the fewest possible are used (exactly rows - most), and dropped.
  const double big = (limit_m + 1.0) * static_cast<double>(rows + 1);
  Matrix a(rows, std::vector<double>(cols));
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t j = 0; j < cols; ++j) a[r][j] = cost_m[r][j] <= limit_m ? cost_m[r][j] : big;
  const auto col_of = min_sum(a, cols);
  for (std::size_t r = 0; r < rows; ++r)
    if (cost_m[r][col_of[r]] <= limit_m) out[r] = col_of[r];
  return out;
}

std::vector<std::pair<RobotId, JobId>> plan_posts(const std::vector<Job>& posts,
                                                 const std::vector<FreeRobot>& robots,
                                                 const TravelCost& cost,
                                                 const std::function<bool(RobotId, JobId)>& excluded) {
  std::vector<std::pair<RobotId, JobId>> out;
  if (posts.empty() || robots.empty()) return out;
  // Robot by robot (a travel-cost oracle may cache the robot's nearest graph vertex).
  Matrix c(posts.size(), std::vector<double>(robots.size()));
  for (std::size_t j = 0; j < robots.size(); ++j)
    for (std::size_t r = 0; r < posts.size(); ++r)
      c[r][j] = excluded && excluded(robots[j].id, posts[r].id) ? std::numeric_limits<double>::infinity()
                                                                 : cost.to_job_m(robots[j].position_m, posts[r]);
  const auto plan = bottleneck_assignment(c);
  for (std::size_t r = 0; r < posts.size(); ++r)
    if (plan[r]) out.emplace_back(robots[*plan[r]].id, posts[r].id);
  return out;
}

}  // namespace centibots::dispatch
