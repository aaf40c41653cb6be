#include "body_server.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Body.h>
#include <centibots_idl/BodyPubSubTypes.h>

#include <cmath>

#include "centibots/services/topic_names.hpp"

namespace centibots {

class BodyServer::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(BodyServer& s) : s_(s) {}
  void on_data_available(dds::DataReader* reader) override { s_.on_data(reader); }

 private:
  BodyServer& s_;
};

BodyServer::BodyServer(Participant& participant)
    : participant_(participant),
      state_(participant, topics::kBodyState, "body_state_writer"),
      laser_(participant, topics::kBodyLaser, "body_state_writer"),
      camera_(participant, topics::kBodyCamera, "body_state_writer") {
  listener_ = std::make_unique<Listener>(*this);
  commands_ = participant_.make_reader(participant_.topic<msg::BodyCommandPubSubType>(topics::kBodyCommand),
                                       "body_command_reader", listener_.get());
  truth_ = participant_.make_writer(participant_.topic<msg::GroundTruthMsgPubSubType>(topics::kGroundTruth),
                                    "ground_truth_writer");
}

BodyServer::~BodyServer() {
  if (commands_ != nullptr) {
    commands_->set_listener(nullptr);
    participant_.delete_reader(commands_);
  }
  participant_.delete_writer(truth_);
}

void BodyServer::open(int robot_id, bool with_laser) {
  state_.open(robot_id);
  camera_.open(robot_id);
  if (with_laser) laser_.open(robot_id);
}

void BodyServer::on_data(dds::DataReader* commands) {
  msg::BodyCommand m;
  dds::SampleInfo info;
  while (commands->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    BodyCommandIn c;
    c.robot_id = m.robot_id();
    c.robot_type = m.robot_type();
    c.v_mps = m.v_mps();
    c.w_radps = m.w_radps();
    c.sequence_number = m.sequence_number();
    bool ok = m.robot_id() >= 0 && std::isfinite(c.v_mps) && std::isfinite(c.w_radps);
    switch (m.kind()) {
      case msg::BODY_HELLO: c.kind = BodyCommandIn::Kind::kHello; break;
      case msg::BODY_VELOCITY: c.kind = BodyCommandIn::Kind::kVelocity; break;
      case msg::BODY_WAYPOINTS: c.kind = BodyCommandIn::Kind::kWaypoints; break;
      case msg::BODY_STOP: c.kind = BodyCommandIn::Kind::kStop; break;
      default: ok = false;
    }
    for (const auto& p : m.waypoints()) {
      ok = ok && std::isfinite(p.x_m()) && std::isfinite(p.y_m());
      c.waypoints_m.emplace_back(p.x_m(), p.y_m());
    }
    std::lock_guard lock(mutex_);
    if (!ok) {
      ++malformed_;  // a peer sent garbage: count it, keep serving everyone else
      continue;
    }
    queue_.push_back(std::move(c));
  }
}

std::vector<BodyCommandIn> BodyServer::take_commands() {
  std::lock_guard lock(mutex_);
  std::vector<BodyCommandIn> out;
  out.swap(queue_);
  return out;
}

void BodyServer::publish_state(const world::RobotState& s, double stamp_s, std::uint32_t last_command_sequence) {
  msg::BodyState m;
  m.robot_id(static_cast<int>(s.id));
  m.stamp_s(stamp_s);
  m.odom_x_m(s.odometry_pose.x_m);
  m.odom_y_m(s.odometry_pose.y_m);
  m.odom_yaw_rad(s.odometry_pose.yaw_rad);
  m.v_mps(s.velocity.v_mps);
  m.w_radps(s.velocity.w_radps);
  m.battery_level(s.battery_level);
  m.alive(s.alive);
  m.bumped(s.bumped);
  m.waypoints_done(s.waypoints_done);
  m.last_command_sequence(last_command_sequence);
  state_.write(static_cast<int>(s.id), &m);
}

void BodyServer::publish_laser(int robot_id, const world::LaserScan& scan) {
  msg::LaserScanMsg m;
  m.robot_id(robot_id);
  m.stamp_s(scan.stamp_s);
  m.pose_x_m(scan.pose.x_m);
  m.pose_y_m(scan.pose.y_m);
  m.pose_yaw_rad(scan.pose.yaw_rad);
  m.angle_min_rad(scan.angle_min_rad);
  m.angle_increment_rad(scan.angle_increment_rad);
  m.range_max_m(scan.max_range_m);
  m.ranges_m(scan.ranges_m);
  laser_.write(robot_id, &m);
}

void BodyServer::publish_camera(int robot_id, const world::CameraFrame& frame) {
  msg::CameraMsg m;
  m.robot_id(robot_id);
  m.stamp_s(frame.stamp_s);
  for (const auto& d : frame.detections) {
    msg::DetectionMsg dm;
    dm.target_id(d.target);
    dm.is_ooi(d.is_ooi);
    dm.range_m(d.range_m);
    dm.bearing_rad(d.bearing_rad);
    m.detections().push_back(dm);
  }
  camera_.write(robot_id, &m);
}

bool BodyServer::ground_truth_wanted() const {
  dds::PublicationMatchedStatus status;
  return truth_->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK && status.current_count > 0;
}

void BodyServer::publish_ground_truth(const world::GroundTruth& truth, const std::optional<world::Target>& ooi) {
  msg::GroundTruthMsg m;
  m.stamp_s(truth.time_s);
  for (const auto& r : truth.robots) {
    msg::RobotTruth t;
    t.robot_id(static_cast<int>(r.id));
    t.x_m(r.pose.x_m);
    t.y_m(r.pose.y_m);
    t.yaw_rad(r.pose.yaw_rad);
    t.battery_level(r.battery_level);
    t.alive(r.alive);
    m.robots().push_back(t);
  }
  for (const auto& [a, b] : truth.links) {
    msg::RadioLink l;
    l.a(static_cast<int>(a));
    l.b(static_cast<int>(b));
    m.links().push_back(l);
  }
  m.frames_sent(truth.radio_total.frames_sent);
  m.frames_received(truth.radio_total.frames_received);
  m.frames_dropped(truth.radio_total.dropped_total());
  m.has_ooi(ooi.has_value());
  if (ooi) {
    m.ooi_x_m(ooi->position_m.x());
    m.ooi_y_m(ooi->position_m.y());
  }
  truth_->write(&m);
}

}  // namespace centibots
