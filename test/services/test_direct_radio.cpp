#include <gtest/gtest.h>

#include <centibots_idl/Radio.h>
#include <centibots_idl/RadioPubSubTypes.h>

#include <mutex>

#include "centibots/common/clock.hpp"
#include "centibots/services/direct_radio.hpp"
#include "centibots/services/topic_names.hpp"
#include "dds_test_support.hpp"

namespace centibots {
namespace {

using testing_support::eventually;

struct Status {
  static constexpr std::uint16_t kKind = 9100;
  static constexpr const char* kName = "Status";
  int robot = 0;
  double x_m = 0, y_m = 0, battery = 0;
  std::vector<int> jobs;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Status, robot, x_m, y_m, battery, jobs)
};

struct Node {
  std::unique_ptr<Participant> participant;
  std::unique_ptr<DirectRadioTransport> transport;
  std::unique_ptr<radio::Radio> radio;
  std::mutex mutex;
  std::vector<std::pair<radio::Envelope, Status>> inbox;

  Node(int address, WallClock& clock) {
    participant = testing_support::private_participant("radio-" + std::to_string(address));
    transport = std::make_unique<DirectRadioTransport>(*participant, address);
    radio = std::make_unique<radio::Radio>(*transport, radio::RadioLimits{}, [&clock] { return clock.now_s(); });
    radio->on<Status>([this](const radio::Envelope& e, const Status& s) {
      std::lock_guard lock(mutex);
      inbox.emplace_back(e, s);
    });
  }
  std::size_t count() {
    std::lock_guard lock(mutex);
    return inbox.size();
  }
};

class DirectRadio : public ::testing::Test {
 protected:
  WallClock clock;
  Node a{1, clock}, b{2, clock}, c{3, clock};
};

TEST_F(DirectRadio, UnicastTypedRoundTripReachesOnlyTheDestination) {
  Status s{7, 1.5, -2.25, 0.8, {3, 5, 8}};
  ASSERT_TRUE(eventually([&] { return b.count() > 0; }, 20.0, [&] { a.radio->send(2, s); }));
  std::lock_guard lock(b.mutex);
  EXPECT_EQ(b.inbox[0].first.source, 1);
  EXPECT_EQ(b.inbox[0].first.destination, 2);
  EXPECT_EQ(b.inbox[0].second.robot, 7);
  EXPECT_DOUBLE_EQ(b.inbox[0].second.y_m, -2.25);
  EXPECT_EQ(b.inbox[0].second.jobs, (std::vector<int>{3, 5, 8}));
  EXPECT_EQ(c.count(), 0U);  // filtered by destination
  EXPECT_EQ(a.count(), 0U);
}

TEST_F(DirectRadio, BroadcastReachesEveryOtherRadio) {
  ASSERT_TRUE(eventually([&] { return b.count() > 0 && c.count() > 0; }, 20.0,
                         [&] { a.radio->send(radio::kBroadcast, Status{1, 0, 0, 1, {}}); }));
  EXPECT_EQ(a.count(), 0U);  // never hears itself, though its reader matches its writer
  EXPECT_GT(a.radio->stats().dropped_own, 0U);
}

TEST_F(DirectRadio, GarbageOnTheTopicIsCountedAndDropped) {
  // A peer that writes raw frames: garbage bodies, unknown kinds, impossible addresses.
  auto* topic = a.participant->topic<msg::RadioFramePubSubType>(topics::kRadioDirect);
  auto* raw = a.participant->make_writer(topic, "radio_writer");
  auto write = [&](int source, int dest, std::uint16_t kind, std::vector<std::uint8_t> body) {
    msg::RadioFrame f;
    f.source(source);
    f.destination(dest);
    f.kind(kind);
    f.body(std::move(body));
    raw->write(&f);
  };
  ASSERT_TRUE(eventually([&] { return b.radio->stats().dropped_malformed > 0; }, 20.0,
                         [&] { write(9, 2, Status::kKind, {0xc1, 0xc1, 0xc1}); }));
  ASSERT_TRUE(eventually([&] { return b.radio->stats().dropped_unknown_kind > 0; }, 20.0,
                         [&] { write(9, 2, 777, {0x90}); }));
  ASSERT_TRUE(eventually([&] { return b.transport->malformed_frames() > 0; }, 20.0,
                         [&] { write(-5, 2, Status::kKind, {0x90}); }));
  // And the radio still works.
  ASSERT_TRUE(eventually([&] { return b.count() > 0; }, 20.0, [&] { c.radio->send(2, Status{3, 0, 0, 1, {}}); }));
  a.participant->delete_writer(raw);
}

}  // namespace
}  // namespace centibots
