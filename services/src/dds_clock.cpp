#include "centibots/services/dds_clock.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Clock.h>
#include <centibots_idl/ClockPubSubTypes.h>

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
  auto follower = std::make_unique<SimClockFollower>(
      source == ClockSource::kSim ? SimClockFollower::Mode::kSimOnly : SimClockFollower::Mode::kAuto);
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

}  // namespace centibots
