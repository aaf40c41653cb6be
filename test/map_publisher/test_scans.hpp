#pragma once
// Synthetic scans for the mapping tests: a robot in a square room of known walls.
#include <cmath>

#include "centibots/mapping/scan_message.hpp"

namespace centibots::mapping::testing {

/// A 360-degree scan from (x, y) inside the axis-aligned box [0, size]^2, exact ranges.
inline ScanMessage box_scan(std::uint32_t robot, std::uint32_t seq, double x, double y,
                            double size_m, int beams = 360, double max_range_m = 8.0) {
  ScanMessage s;
  s.robot = robot;
  s.sequence = seq;
  s.x_m = x;
  s.y_m = y;
  s.angle_min_rad = -M_PI;
  s.angle_increment_rad = 2.0 * M_PI / beams;
  s.max_range_m = max_range_m;
  for (int i = 0; i < beams; ++i) {
    const double a = s.angle_min_rad + i * s.angle_increment_rad;
    const double dx = std::cos(a), dy = std::sin(a);
    double t = 1e9;
    if (dx > 1e-12) t = std::min(t, (size_m - x) / dx);
    if (dx < -1e-12) t = std::min(t, -x / dx);
    if (dy > 1e-12) t = std::min(t, (size_m - y) / dy);
    if (dy < -1e-12) t = std::min(t, -y / dy);
    t = std::min(t, max_range_m);
    s.ranges_mm.push_back(static_cast<std::uint16_t>(std::lround(t * 1000.0)));
  }
  return s;
}

}  // namespace centibots::mapping::testing
