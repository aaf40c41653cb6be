#pragma once
// The robot's side of body I/O with sim_world: commands out, odometry / battery / bumper,
// laser and camera in. The robot's device adapters sit on this; a real robot would replace
// it with its own drivers.
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "centibots/services/participant.hpp"

namespace centibots {

struct BodyStateSample {
  double stamp_s = 0.0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;  ///< odometry
  double v_mps = 0.0, w_radps = 0.0;
  double battery_level = 1.0;  ///< charge in [0, 1]
  bool alive = true;
  bool bumped = false;
  bool waypoints_done = true;
  std::uint32_t last_command_sequence = 0;
};

struct LaserSample {
  double stamp_s = 0.0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double angle_min_rad = 0.0, angle_increment_rad = 0.0, range_max_m = 0.0;
  std::vector<float> ranges_m;
};

struct CameraDetectionSample {
  std::uint32_t target_id = 0;
  bool is_ooi = false;
  double range_m = 0.0, bearing_rad = 0.0;
};

struct CameraSample {
  double stamp_s = 0.0;
  std::vector<CameraDetectionSample> detections;
};

class BodyLink {
 public:
  struct Handlers {
    std::function<void(const BodyStateSample&)> on_state;
    std::function<void(const LaserSample&)> on_laser;
    std::function<void(const CameraSample&)> on_camera;
  };
  BodyLink(Participant& participant, int robot_id, Handlers handlers, bool want_laser);
  ~BodyLink();
  BodyLink(const BodyLink&) = delete;
  BodyLink& operator=(const BodyLink&) = delete;

  /// Asks sim_world for a body of this type (repeated until a state arrives).
  void hello(const std::string& robot_type);
  std::uint32_t drive(double v_mps, double w_radps);
  std::uint32_t follow(const std::vector<std::pair<double, double>>& waypoints_m);
  std::uint32_t stop();
  [[nodiscard]] std::optional<BodyStateSample> latest_state() const;
  /// How many sim_world readers the command writer is matched with (0: no sim_world).
  [[nodiscard]] int matched_sim_worlds() const;

 private:
  class Listener;
  std::uint32_t send(int kind, double v, double w, const std::vector<std::pair<double, double>>& wp,
                     const std::string& type);

  Participant& participant_;
  int robot_id_;
  Handlers handlers_;
  mutable std::mutex mutex_;
  std::optional<BodyStateSample> latest_;
  std::uint32_t sequence_ = 0;
  std::vector<std::unique_ptr<Listener>> listeners_;
  dds::DataWriter* command_writer_ = nullptr;
  std::vector<dds::DataReader*> readers_;
};

}  // namespace centibots
