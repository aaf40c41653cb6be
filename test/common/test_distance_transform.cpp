#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "centibots/common/distance_transform.hpp"

namespace centibots {
namespace {

/// The definition: distance to the nearest source, by looking at every source.
std::vector<float> brute_force(int w, int h, const std::vector<std::uint8_t>& src) {
  std::vector<float> out(src.size(), std::numeric_limits<float>::infinity());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double best = std::numeric_limits<double>::infinity();
      for (int sy = 0; sy < h; ++sy) {
        for (int sx = 0; sx < w; ++sx) {
          if (src[static_cast<std::size_t>(sy * w + sx)] == 0) continue;
          best = std::min(best, std::hypot(double(x - sx), double(y - sy)));
        }
      }
      out[static_cast<std::size_t>(y * w + x)] = static_cast<float>(best);
    }
  }
  return out;
}

TEST(DistanceTransform, EqualsTheBruteForceDistanceOnRandomGrids) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 23);
    const int h = 1 + static_cast<int>(rng() % 17);
    const double density = (trial % 4 == 0) ? 0.01 : 0.2;
    std::bernoulli_distribution source(density);
    std::vector<std::uint8_t> src(static_cast<std::size_t>(w * h));
    for (auto& s : src) s = source(rng) ? 1 : 0;
    const auto got = euclidean_distance_transform(w, h, src);
    const auto want = brute_force(w, h, src);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (std::isinf(want[i])) {
        EXPECT_TRUE(std::isinf(got[i])) << "trial " << trial << " cell " << i;
      } else {
        EXPECT_NEAR(got[i], want[i], 1e-4) << "trial " << trial << " cell " << i << " of " << w << "x" << h;
      }
    }
  }
}

TEST(DistanceTransform, SourcesAreZeroAndNoSourceIsInfinitelyFar) {
  const std::vector<std::uint8_t> one{0, 0, 0, 0, 1, 0, 0, 0, 0};
  const auto d = euclidean_distance_transform(3, 3, one);
  EXPECT_EQ(d[4], 0.0F);
  EXPECT_FLOAT_EQ(d[1], 1.0F);
  EXPECT_FLOAT_EQ(d[0], std::sqrt(2.0F));
  for (float v : euclidean_distance_transform(4, 2, std::vector<std::uint8_t>(8, 0))) EXPECT_TRUE(std::isinf(v));
  EXPECT_TRUE(euclidean_distance_transform(0, 5, {}).empty());
}

TEST(DistanceTransform, RejectsAMaskOfTheWrongSize) {
  EXPECT_THROW(euclidean_distance_transform(3, 3, std::vector<std::uint8_t>(8, 0)), std::invalid_argument);
  EXPECT_THROW(euclidean_distance_transform(-1, 3, {}), std::invalid_argument);
}

}  // namespace
}  // namespace centibots
