// The star of body I/O and relayed radio (topics::receiver_topic): sim_world's writer for one
// receiver matches that receiver's readers and nobody else's, a base service also hears the
// command center's broadcasts, and a receiver that goes away mid-stream costs the others
// nothing.
#include <gtest/gtest.h>

#include <centibots_idl/Body.h>
#include <centibots_idl/BodyPubSubTypes.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/body_link.hpp"
#include "centibots/services/receiver_writers.hpp"
#include "centibots/services/sim_radio.hpp"
#include "centibots/services/topic_names.hpp"
#include "dds_test_support.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::private_participant;

int matched_readers(dds::DataWriter* w) {
  dds::PublicationMatchedStatus status;
  w->get_publication_matched_status(status);
  return status.current_count;
}

struct Robot {
  std::unique_ptr<Participant> participant;
  std::unique_ptr<BodyLink> body;
  std::mutex mutex;
  std::vector<double> stamps;  // of the states received
  explicit Robot(int id) : participant(private_participant("robot-" + std::to_string(id))) {
    BodyLink::Handlers h;
    h.on_state = [this](const BodyStateSample& s) {
      std::lock_guard lock(mutex);
      stamps.push_back(s.stamp_s);
    };
    body = std::make_unique<BodyLink>(*participant, id, std::move(h), /*want_laser*/ false);
  }
  std::size_t received() {
    std::lock_guard lock(mutex);
    return stamps.size();
  }
};

void write_state(ReceiverWriters<msg::BodyStatePubSubType>& writers, int robot, double stamp_s) {
  msg::BodyState m;
  m.robot_id(robot);
  m.stamp_s(stamp_s);
  writers.write(robot, &m);
}

TEST(ReceiverTopics, EachRobotMatchesOnlyItsOwnBodyWriter) {
  auto sim = private_participant("sim");
  ReceiverWriters<msg::BodyStatePubSubType> states(*sim, topics::kBodyState, "body_state_writer");
  Robot one(1), two(2);
  auto* to_one = states.open(1);
  auto* to_two = states.open(2);
  ASSERT_NE(to_one, nullptr);
  ASSERT_NE(to_two, nullptr);
  ASSERT_TRUE(eventually([&] { return matched_readers(to_one) == 1 && matched_readers(to_two) == 1; }));

  // Robot 1's states reach robot 1 only, and with the stamps written.
  ASSERT_TRUE(eventually([&] { return one.received() > 0; }, 20.0, [&] { write_state(states, 1, 1.0); }));
  EXPECT_EQ(two.received(), 0U);
  ASSERT_TRUE(eventually([&] { return two.received() > 0; }, 20.0, [&] { write_state(states, 2, 2.0); }));
  std::lock_guard lock(two.mutex);
  for (double s : two.stamps) EXPECT_EQ(s, 2.0);
  EXPECT_EQ(states.size(), 2U);
}

TEST(ReceiverTopics, ARobotLeavingWhileStatesGoOutCostsTheOthersNothing) {
  auto sim = private_participant("sim");
  ReceiverWriters<msg::BodyStatePubSubType> states(*sim, topics::kBodyState, "body_state_writer");
  auto one = std::make_unique<Robot>(1);
  Robot two(2);
  ASSERT_TRUE(eventually([&] { return matched_readers(states.open(1)) == 1 && matched_readers(states.open(2)) == 1; }));

  // sim_world writes to both without pause while robot 1's participant goes away (a killed
  // process's readers leave the same way, by their lease or their goodbye).
  std::atomic<bool> stop{false};
  std::atomic<int> written{0};
  std::thread writer([&] {
    for (int k = 0; !stop; ++k) {
      write_state(states, 1, k);
      write_state(states, 2, k);
      ++written;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  ASSERT_TRUE(eventually([&] { return one->received() > 10 && two.received() > 10; }));
  one.reset();
  EXPECT_TRUE(eventually([&] { return matched_readers(states.open(1)) == 0; }));
  const auto before = two.received();
  EXPECT_TRUE(eventually([&] { return two.received() > before + 10; }));
  stop = true;
  writer.join();
  EXPECT_GT(written.load(), 0);
}

TEST(ReceiverTopics, ABaseServiceHearsItsOwnDeliveriesAndTheCommandCentersBroadcasts) {
  auto sim = private_participant("sim");
  ReceiverWriters<msg::RadioDeliveryPubSubType> down(*sim, topics::kRadioDownlink, "radio_writer");
  auto base_p = private_participant("commander");
  auto robot_p = private_participant("robot-3");
  SimRadioTransport base(*base_p, radio::kCommanderAddress);
  SimRadioTransport robot(*robot_p, 3);
  std::mutex mutex;
  std::vector<std::pair<int, int>> base_heard, robot_heard;  // (source, destination)
  base.set_receiver([&](const radio::Frame& f) {
    std::lock_guard lock(mutex);
    base_heard.emplace_back(f.source, f.destination);
  });
  robot.set_receiver([&](const radio::Frame& f) {
    std::lock_guard lock(mutex);
    robot_heard.emplace_back(f.source, f.destination);
  });
  ASSERT_TRUE(eventually([&] {
    return matched_readers(down.open(radio::kCommanderAddress)) == 1 &&
           matched_readers(down.open(radio::kAllBaseServices)) == 1 && matched_readers(down.open(3)) == 1;
  }));
  auto deliver = [&](int receiver, int source, int destination) {
    msg::RadioDelivery m;
    m.receiver(receiver);
    m.source(source);
    m.destination(destination);
    down.write(receiver, &m);
  };
  auto count = [&](const std::vector<std::pair<int, int>>& v, std::pair<int, int> what) {
    std::lock_guard lock(mutex);
    return std::count(v.begin(), v.end(), what);
  };
  ASSERT_TRUE(eventually([&] { return count(base_heard, {3, radio::kCommanderAddress}) > 0; }, 20.0,
                         [&] { deliver(radio::kCommanderAddress, 3, radio::kCommanderAddress); }));
  ASSERT_TRUE(eventually([&] { return count(base_heard, {4, radio::kBroadcast}) > 0; }, 20.0,
                         [&] { deliver(radio::kAllBaseServices, 4, radio::kBroadcast); }));
  ASSERT_TRUE(eventually([&] { return count(robot_heard, {radio::kCommanderAddress, 3}) > 0; }, 20.0,
                         [&] { deliver(3, radio::kCommanderAddress, 3); }));
  std::lock_guard lock(mutex);
  for (const auto& [source, destination] : robot_heard) EXPECT_EQ(destination, 3);
  for (const auto& [source, destination] : base_heard) EXPECT_NE(destination, 3);
}

}  // namespace
}  // namespace centibots
