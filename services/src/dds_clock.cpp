#include "centibots/services/dds_clock.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Clock.h>
#include <centibots_idl/ClockPubSubTypes.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "centibots/services/topic_names.hpp"

namespace centibots {

class ProcessClock::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(SimClockFollower& f) : follower_(f) {}
  void on_data_available(dds::DataReader* reader) override {
    msg::SimClock m;
    dds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) follower_.on_sample(m.sim_time_s(), m.real_time_factor(), m.paused());
    }
  }

 private:
  SimClockFollower& follower_;
};

ProcessClock::ProcessClock(Participant& participant, ClockSource source) : participant_(participant) {
  if (source == ClockSource::kWall) {
    clock_ = std::make_unique<WallClock>();
    return;
  }
  // sim_world publishes the clock every 0.5 wall s (its clock_period_wall_s): extrapolating
  // for up to two periods rides over one late or lost sample without stalling sleepers.
  constexpr double kMaxExtrapolationWallS = 1.0;
  auto follower = std::make_unique<SimClockFollower>(
      source == ClockSource::kSim ? SimClockFollower::Mode::kSimOnly : SimClockFollower::Mode::kAuto,
      kMaxExtrapolationWallS);
  follower_ = follower.get();
  clock_ = std::move(follower);
  listener_ = std::make_unique<Listener>(*follower_);
  auto* topic = participant_.topic<msg::SimClockPubSubType>(topics::kSimClock);
  reader_ = participant_.make_reader(topic, "clock_reader", listener_.get(), 1);
}

ProcessClock::~ProcessClock() {
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    participant_.delete_reader(reader_);
  }
}

SimClockPublisher::SimClockPublisher(Participant& participant) : participant_(participant) {
  auto* topic = participant_.topic<msg::SimClockPubSubType>(topics::kSimClock);
  writer_ = participant_.make_writer(topic, "clock_writer");
}

SimClockPublisher::~SimClockPublisher() { participant_.delete_writer(writer_); }

void SimClockPublisher::publish(double sim_time_s, double real_time_factor, double target_factor,
                                bool paused, unsigned long long tick) {
  msg::SimClock m;
  m.sim_time_s(sim_time_s);
  m.real_time_factor(real_time_factor);
  m.target_factor(target_factor);
  m.paused(paused);
  m.tick(tick);
  writer_->write(&m);
}

// ---- SimClockWatcher

class SimClockWatcher::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(SimClockWatcher& w) : w_(w) {}
  void on_data_available(dds::DataReader* reader) override {
    msg::SimClock m;
    dds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        w_.on_sample({m.sim_time_s(), m.real_time_factor(), m.target_factor(), m.paused(), m.tick()});
      }
    }
  }

 private:
  SimClockWatcher& w_;
};

SimClockWatcher::SimClockWatcher(Participant& participant) : participant_(participant) {
  listener_ = std::make_unique<Listener>(*this);
  auto* topic = participant_.topic<msg::SimClockPubSubType>(topics::kSimClock);
  reader_ = participant_.make_reader(topic, "clock_reader", listener_.get(), 1);
}

SimClockWatcher::~SimClockWatcher() {
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    participant_.delete_reader(reader_);
  }
}

void SimClockWatcher::on_sample(const SimClockSample& s) {
  std::lock_guard lock(mutex_);
  latest_ = s;
  ++received_;
}

std::optional<SimClockSample> SimClockWatcher::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

std::uint64_t SimClockWatcher::samples_received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

// ---- SimControlSender / SimControlReceiver
// QoS in centibots_qos.xml: a control request must not be lost, and a late joiner must not
// replay an old pause.
constexpr const char* kControlWriterProfile = "sim_control_writer";
constexpr const char* kControlReaderProfile = "sim_control_reader";

SimControlSender::SimControlSender(Participant& participant) : participant_(participant) {
  auto* topic = participant_.topic<msg::SimControlPubSubType>(topics::kSimControl);
  writer_ = participant_.make_writer(topic, kControlWriterProfile);
}

SimControlSender::~SimControlSender() { participant_.delete_writer(writer_); }

bool SimControlSender::wait_for_sim_world(double timeout_s, const std::atomic<bool>& stop) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!stop.load()) {
    dds::PublicationMatchedStatus status;
    if (writer_->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK &&
        status.current_count > 0) {
      return true;
    }
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

bool SimControlSender::send(const SimControlCommand& c, double ack_timeout_s) {
  msg::SimControl m;
  switch (c.kind) {
    case SimControlCommand::Kind::kPause: m.command(msg::SIM_PAUSE); break;
    case SimControlCommand::Kind::kResume: m.command(msg::SIM_RESUME); break;
    case SimControlCommand::Kind::kSetFactor: m.command(msg::SIM_SET_FACTOR); break;
  }
  m.as_fast_as_possible(c.kind == SimControlCommand::Kind::kSetFactor && !c.real_time_factor);
  m.real_time_factor(c.real_time_factor.value_or(0.0));
  m.sequence_number(++sequence_number_);
  if (!writer_->write(&m)) return false;
  const auto ns = static_cast<std::int64_t>(ack_timeout_s * 1e9);
  return writer_->wait_for_acknowledgments(
             eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                            static_cast<std::uint32_t>(ns % 1000000000))) ==
         ReturnCode_t::RETCODE_OK;
}

class SimControlReceiver::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(SimControlReceiver& r) : r_(r) {}
  void on_data_available(dds::DataReader* reader) override {
    msg::SimControl m;
    dds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      SimControlCommand c;
      bool ok = true;
      switch (m.command()) {
        case msg::SIM_PAUSE: c.kind = SimControlCommand::Kind::kPause; break;
        case msg::SIM_RESUME: c.kind = SimControlCommand::Kind::kResume; break;
        case msg::SIM_SET_FACTOR:
          c.kind = SimControlCommand::Kind::kSetFactor;
          if (!m.as_fast_as_possible()) {
            ok = std::isfinite(m.real_time_factor()) && m.real_time_factor() > 0.0;
            c.real_time_factor = m.real_time_factor();
          }
          break;
        default: ok = false;
      }
      if (!ok) {
        ++r_.malformed_;  // a peer sent garbage: count it, keep the clock as it is
        continue;
      }
      if (r_.on_command_) r_.on_command_(c);
    }
  }

 private:
  SimControlReceiver& r_;
};

SimControlReceiver::SimControlReceiver(Participant& participant, OnCommand on_command)
    : participant_(participant), on_command_(std::move(on_command)) {
  listener_ = std::make_unique<Listener>(*this);
  auto* topic = participant_.topic<msg::SimControlPubSubType>(topics::kSimControl);
  reader_ = participant_.make_reader(topic, kControlReaderProfile, listener_.get(), 1);
}

SimControlReceiver::~SimControlReceiver() {
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    participant_.delete_reader(reader_);
  }
}

}  // namespace centibots
