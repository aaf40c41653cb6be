#pragma once
// A robot's battery: energy drained by distance, turning, idle time and radio bytes; charged
// near the command center when charging is on. At 0 the robot is dead (the world stops it and
// silences its radio).
#include <algorithm>
#include <cstdint>

#include "centibots/world/robot_type.hpp"

namespace centibots::world {

/// What one tick cost a robot.
struct BatteryUsage {
  double distance_m = 0.0;
  double turned_rad = 0.0;
  double elapsed_s = 0.0;
  std::uint64_t radio_bytes = 0;  ///< bytes this robot put on the air (sent or relayed)
};

class Battery {
 public:
  explicit Battery(const BatteryConfig& config)
      : config_(config), charge_j_(config.capacity_j * config.initial_level) {}

  /// Joules used by `usage` under this battery's model.
  [[nodiscard]] double energy_j(const BatteryUsage& u) const {
    return config_.drive_j_per_m * u.distance_m + config_.turn_j_per_rad * u.turned_rad +
           config_.idle_w * u.elapsed_s +
           config_.radio_j_per_byte * static_cast<double>(u.radio_bytes);
  }
  void drain(const BatteryUsage& u) { charge_j_ = std::max(0.0, charge_j_ - energy_j(u)); }
  void charge(double power_w, double dt_s) {
    if (empty()) return;  // a dead robot stays dead: its electronics are off
    charge_j_ = std::min(config_.capacity_j, charge_j_ + power_w * dt_s);
  }
  /// Drops the charge to zero (failure injection).
  void deplete() { charge_j_ = 0.0; }

  /// charge in [0, 1]
  [[nodiscard]] double level() const { return charge_j_ / config_.capacity_j; }
  [[nodiscard]] double charge_j() const { return charge_j_; }
  [[nodiscard]] bool empty() const { return charge_j_ <= 0.0; }

 private:
  BatteryConfig config_;
  double charge_j_;
};

}  // namespace centibots::world
