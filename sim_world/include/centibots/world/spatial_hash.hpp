#pragma once
// A uniform grid of buckets over the map (a dense "spatial hash") holding small integer items
// (robot indices). With buckets about one robot diameter wide, a neighbour query touches 3x3
// buckets, so collision checks and neighbour searches cost O(1) per robot and a whole tick
// grows linearly with the number of robots. Positions outside the map fall in the edge buckets.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace centibots::world {

class SpatialHash {
 public:
  SpatialHash(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& extent_m, double cell_m)
      : origin_m_(origin_m),
        cell_m_(cell_m),
        per_m_(1.0 / cell_m),
        nx_(std::max(1, static_cast<int>(std::ceil(extent_m.x() / cell_m)))),
        ny_(std::max(1, static_cast<int>(std::ceil(extent_m.y() / cell_m)))),
        max_x_(nx_ - 1),
        max_y_(ny_ - 1),
        buckets_(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_)) {}

  [[nodiscard]] double cell_m() const { return cell_m_; }

  void insert(int item, const Eigen::Vector2d& p) {
    grow(item);
    place(item, bucket_of(p));
  }
  void remove(int item) {
    const auto u = static_cast<std::size_t>(item);
    if (u >= bucket_.size() || bucket_[u] < 0) return;
    auto& b = buckets_[static_cast<std::size_t>(bucket_[u])];
    const int slot = slot_[u];
    b[static_cast<std::size_t>(slot)] = b.back();
    slot_[static_cast<std::size_t>(b.back())] = slot;
    b.pop_back();
    bucket_[u] = -1;
  }
  /// Cheap when the item stays in its bucket.
  void move(int item, const Eigen::Vector2d& p) {
    const int nb = bucket_of(p);
    if (bucket_[static_cast<std::size_t>(item)] == nb) return;
    remove(item);
    place(item, nb);
  }
  [[nodiscard]] bool contains(int item) const {
    const auto u = static_cast<std::size_t>(item);
    return u < bucket_.size() && bucket_[u] >= 0;
  }

  /// Calls f(item) for every item in the buckets overlapping the square [p - r, p + r]:
  /// a superset of the items within r of p; the caller tests exact distance.
  template <class F>
  void for_each_near(const Eigen::Vector2d& p, double r, F&& f) const {
    (void)find_near(p, r, [&](int item) {
      f(item);
      return false;
    });
  }
  /// The first item, in for_each_near's order, for which `pred(item)` holds; -1 for none.
  /// Stops at that item (a collision check needs one obstacle, not all of them).
  template <class Pred>
  [[nodiscard]] int find_near(const Eigen::Vector2d& p, double r, Pred&& pred) const {
    const int x0 = clamp_x(p.x() - r);
    const int x1 = clamp_x(p.x() + r);
    const int y0 = clamp_y(p.y() - r);
    const int y1 = clamp_y(p.y() + r);
    for (int y = y0; y <= y1; ++y) {
      const std::vector<int>* row = &buckets_[static_cast<std::size_t>(y * nx_)];
      for (int x = x0; x <= x1; ++x) {
        for (const int item : row[x]) {
          if (pred(item)) return item;
        }
      }
    }
    return -1;
  }

 private:
  // Clamping before the conversion makes truncation agree with floor (the coordinate is
  // then >= 0) and keeps far-off positions defined; a multiplication instead of a division
  // (exact for the world's 0.5 m buckets). Every collision query computes four of these.
  int clamp_x(double x) const {
    return static_cast<int>(std::clamp((x - origin_m_.x()) * per_m_, 0.0, max_x_));
  }
  int clamp_y(double y) const {
    return static_cast<int>(std::clamp((y - origin_m_.y()) * per_m_, 0.0, max_y_));
  }
  int bucket_of(const Eigen::Vector2d& p) const { return clamp_y(p.y()) * nx_ + clamp_x(p.x()); }
  void grow(int item) {
    const auto need = static_cast<std::size_t>(item) + 1;
    if (bucket_.size() < need) {
      bucket_.resize(need, -1);
      slot_.resize(need, -1);
    }
  }
  void place(int item, int b) {
    auto& bucket = buckets_[static_cast<std::size_t>(b)];
    bucket_[static_cast<std::size_t>(item)] = b;
    slot_[static_cast<std::size_t>(item)] = static_cast<int>(bucket.size());
    bucket.push_back(item);
  }

  Eigen::Vector2d origin_m_;
  double cell_m_;
  double per_m_;  ///< 1 / cell_m_
  int nx_;
  int ny_;
  double max_x_;  ///< nx_ - 1 and ny_ - 1, the last bucket coordinates
  double max_y_;
  std::vector<std::vector<int>> buckets_;
  std::vector<int> bucket_;  ///< bucket of each item, -1 when absent
  std::vector<int> slot_;    ///< position of each item inside its bucket
};

}  // namespace centibots::world
