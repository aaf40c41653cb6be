#include "centibots/common/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace centibots {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One dimension of Felzenszwalb and Huttenlocher (2012), algorithm DT(f): the squared
/// distance d[q] = min_p ((q - p)^2 + f[p]) over n samples, via the lower envelope of the
/// parabolas rooted at every finite f[p]. `v` (roots) and `z` (envelope boundaries) are
/// scratch space of n and n + 1 entries.
void transform_1d(const double* f, double* d, int n, std::vector<int>& v, std::vector<double>& z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;  // no parabola: never the nearest
    const double fq = f[q] + static_cast<double>(q) * q;
    double s = -kInf;
    while (k >= 0) {
      const int p = v[static_cast<std::size_t>(k)];
      s = (fq - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[static_cast<std::size_t>(k)]) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = k == 0 ? -kInf : s;
    z[static_cast<std::size_t>(k) + 1] = kInf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(j) + 1] < q) ++j;
    const int p = v[static_cast<std::size_t>(j)];
    d[q] = static_cast<double>(q - p) * (q - p) + f[p];
  }
}

}  // namespace

std::vector<float> euclidean_distance_transform(int width, int height, const std::vector<std::uint8_t>& is_source) {
  if (width < 0 || height < 0) throw std::invalid_argument("euclidean_distance_transform: negative size");
  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(height);
  if (is_source.size() != w * h) {
    throw std::invalid_argument("euclidean_distance_transform: " + std::to_string(is_source.size()) +
                                " values for a " + std::to_string(width) + " x " + std::to_string(height) + " grid");
  }
  // First along each row: with binary sources that is the distance to the nearest source in
  // the row, two linear scans. Its squares are stored transposed, so that the second pass
  // (the lower envelope of parabolas, along the original columns) reads contiguous memory.
  const std::size_t longest = std::max(w, h);
  std::vector<double> out(longest);
  std::vector<int> v(longest);
  std::vector<double> z(longest + 1);
  std::vector<double> row_squared(w * h);  // [x * h + y]
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = &is_source[y * w];
    double nearest = kInf;  // distance to the nearest source so far
    for (std::size_t x = 0; x < w; ++x) {
      nearest = src[x] != 0 ? 0.0 : nearest + 1.0;
      row_squared[x * h + y] = nearest;
    }
    nearest = kInf;
    for (std::size_t x = w; x-- > 0;) {
      nearest = src[x] != 0 ? 0.0 : nearest + 1.0;
      double& d = row_squared[x * h + y];
      d = std::min(d, nearest);
      d = d * d;
    }
  }
  std::vector<float> distance(w * h);
  for (std::size_t x = 0; x < w; ++x) {
    transform_1d(&row_squared[x * h], out.data(), height, v, z);
    for (std::size_t y = 0; y < h; ++y) distance[y * w + x] = static_cast<float>(std::sqrt(out[y]));
  }
  return distance;
}

}  // namespace centibots
