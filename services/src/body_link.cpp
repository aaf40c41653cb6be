#include "centibots/services/body_link.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Body.h>
#include <centibots_idl/BodyPubSubTypes.h>

#include "centibots/services/topic_names.hpp"

namespace centibots {

class BodyLink::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(std::function<void(dds::DataReader*)> f) : f_(std::move(f)) {}
  void on_data_available(dds::DataReader* r) override { f_(r); }

 private:
  std::function<void(dds::DataReader*)> f_;
};

namespace {
template <class Sample, class F>
void drain(dds::DataReader* r, F&& f) {
  Sample m;
  dds::SampleInfo info;
  while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) f(m);
  }
}
}  // namespace

BodyLink::BodyLink(Participant& participant, int robot_id, Handlers handlers, bool want_laser)
    : participant_(participant), robot_id_(robot_id), handlers_(std::move(handlers)) {
  command_writer_ = participant_.make_writer(participant_.topic<msg::BodyCommandPubSubType>(topics::kBodyCommand),
                                             "body_command_writer");

  // Each body's samples come on the robot's own topics (topics::receiver_topic).
  auto add_reader = [&](dds::Topic* topic, std::function<void(dds::DataReader*)> on_data) {
    listeners_.push_back(std::make_unique<Listener>(std::move(on_data)));
    readers_.push_back(participant_.make_reader(topic, "body_state_reader", listeners_.back().get(), 1));
  };
  add_reader(participant_.topic<msg::BodyStatePubSubType>(topics::receiver_topic(topics::kBodyState, robot_id)),
             [this](dds::DataReader* r) {
               drain<msg::BodyState>(r, [this](const msg::BodyState& m) {
                 if (m.robot_id() != robot_id_) return;
                 BodyStateSample s{m.stamp_s(), m.odom_x_m(), m.odom_y_m(), m.odom_yaw_rad(), m.v_mps(), m.w_radps(),
                                   m.battery_level(), m.alive(), m.bumped(), m.waypoints_done(),
                                   m.last_command_sequence()};
                 {
                   std::lock_guard lock(mutex_);
                   latest_ = s;
                 }
                 if (handlers_.on_state) handlers_.on_state(s);
               });
             });
  add_reader(participant_.topic<msg::CameraMsgPubSubType>(topics::receiver_topic(topics::kBodyCamera, robot_id)),
             [this](dds::DataReader* r) {
               drain<msg::CameraMsg>(r, [this](const msg::CameraMsg& m) {
                 if (m.robot_id() != robot_id_ || !handlers_.on_camera) return;
                 CameraSample s{m.stamp_s(), {}};
                 for (const auto& d : m.detections()) {
                   s.detections.push_back({d.target_id(), d.is_ooi(), d.range_m(), d.bearing_rad()});
                 }
                 handlers_.on_camera(s);
               });
             });
  if (want_laser) {
    add_reader(participant_.topic<msg::LaserScanMsgPubSubType>(topics::receiver_topic(topics::kBodyLaser, robot_id)),
               [this](dds::DataReader* r) {
                 drain<msg::LaserScanMsg>(r, [this](const msg::LaserScanMsg& m) {
                   if (m.robot_id() != robot_id_ || !handlers_.on_laser) return;
                   handlers_.on_laser(LaserSample{m.stamp_s(), m.pose_x_m(), m.pose_y_m(), m.pose_yaw_rad(),
                                                  m.angle_min_rad(), m.angle_increment_rad(), m.range_max_m(),
                                                  m.ranges_m()});
                 });
               });
  }
}

BodyLink::~BodyLink() {
  for (auto* r : readers_) {
    if (r != nullptr) {
      r->set_listener(nullptr);
      participant_.delete_reader(r);
    }
  }
  participant_.delete_writer(command_writer_);
}

std::uint32_t BodyLink::send(int kind, double v, double w, const std::vector<std::pair<double, double>>& wp,
                             const std::string& type) {
  msg::BodyCommand m;
  std::uint32_t seq = 0;
  {
    std::lock_guard lock(mutex_);
    seq = ++sequence_;
  }
  m.robot_id(robot_id_);
  m.kind(static_cast<msg::BodyCommandKind>(kind));
  m.robot_type(type);
  m.v_mps(v);
  m.w_radps(w);
  for (const auto& [x, y] : wp) {
    msg::Point2 p;
    p.x_m(x);
    p.y_m(y);
    m.waypoints().push_back(p);
  }
  m.sequence_number(seq);
  command_writer_->write(&m);
  return seq;
}

void BodyLink::hello(const std::string& robot_type) { send(msg::BODY_HELLO, 0, 0, {}, robot_type); }
std::uint32_t BodyLink::drive(double v_mps, double w_radps) { return send(msg::BODY_VELOCITY, v_mps, w_radps, {}, ""); }
std::uint32_t BodyLink::follow(const std::vector<std::pair<double, double>>& waypoints_m) {
  return send(msg::BODY_WAYPOINTS, 0, 0, waypoints_m, "");
}
std::uint32_t BodyLink::stop() { return send(msg::BODY_STOP, 0, 0, {}, ""); }

std::optional<BodyStateSample> BodyLink::latest_state() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

}  // namespace centibots

namespace centibots {
int BodyLink::matched_sim_worlds() const {
  dds::PublicationMatchedStatus status;
  command_writer_->get_publication_matched_status(status);
  return status.current_count;
}
}  // namespace centibots
