#pragma once
// The occupancy grid every component shares: ROS nav_msgs/OccupancyGrid conventions.
// Cell (x, y) is data[y * width + x]; y grows upward (row 0 is the bottom of the map image);
// values are -1 unknown, 0 free .. 100 occupied. origin_m is the world position of the
// lower-left corner of cell (0, 0); the map frame is not rotated (yaw is stored, honoured
// by conversion helpers, and 0 for every map we ship).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace centibots {

struct CellIndex {
  int x = 0;
  int y = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

class OccupancyGrid {
 public:
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, double resolution_m, Eigen::Vector2d origin_m,
                std::int8_t fill = kUnknown)
      : width_(width), height_(height), resolution_m_(resolution_m), origin_m_(origin_m),
        data_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] std::size_t cell_count() const { return data_.size(); }
  /// edge length of one square cell, metres
  [[nodiscard]] double resolution_m() const { return resolution_m_; }
  /// world position of the lower-left corner of cell (0, 0), metres
  [[nodiscard]] const Eigen::Vector2d& origin_m() const { return origin_m_; }
  /// rotation of the map frame, radians (map_server's origin yaw)
  [[nodiscard]] double origin_yaw_rad() const { return origin_yaw_rad_; }
  void set_origin_yaw_rad(double yaw) { origin_yaw_rad_ = yaw; }

  [[nodiscard]] bool in_bounds(CellIndex c) const {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  [[nodiscard]] std::size_t index(CellIndex c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  [[nodiscard]] CellIndex cell_of_index(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width_)),
            static_cast<int>(i / static_cast<std::size_t>(width_))};
  }
  [[nodiscard]] std::int8_t at(CellIndex c) const { return data_[index(c)]; }
  void set(CellIndex c, std::int8_t v) { data_[index(c)] = v; }

  /// Free means known and below the occupied value; unknown is never free.
  [[nodiscard]] bool is_free(CellIndex c) const {
    if (!in_bounds(c)) return false;
    const auto v = at(c);
    return v >= 0 && v < kOccupied / 2;
  }
  [[nodiscard]] bool is_occupied(CellIndex c) const { return in_bounds(c) && at(c) >= kOccupied / 2; }
  [[nodiscard]] bool is_unknown(CellIndex c) const { return in_bounds(c) && at(c) < 0; }

  /// Centre of a cell in world coordinates, metres.
  [[nodiscard]] Eigen::Vector2d cell_center(CellIndex c) const {
    return origin_m_ + Eigen::Vector2d((c.x + 0.5) * resolution_m_, (c.y + 0.5) * resolution_m_);
  }
  /// The cell containing a world point; may be out of bounds (check with in_bounds).
  [[nodiscard]] CellIndex cell_at(const Eigen::Vector2d& p_m) const {
    const Eigen::Vector2d rel = (p_m - origin_m_) / resolution_m_;
    return {static_cast<int>(std::floor(rel.x())), static_cast<int>(std::floor(rel.y()))};
  }

  [[nodiscard]] const std::vector<std::int8_t>& data() const { return data_; }
  std::vector<std::int8_t>& data() { return data_; }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.05;
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();
  double origin_yaw_rad_ = 0.0;
  std::vector<std::int8_t> data_;
};

}  // namespace centibots
