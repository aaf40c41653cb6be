#include <gtest/gtest.h>

#include "centibots/common/radio.hpp"
#include "centibots/common/radio_bus.hpp"

namespace centibots::radio {
namespace {

struct Ping {
  static constexpr std::uint16_t kKind = 9001;
  static constexpr const char* kName = "Ping";
  int n = 0;
  std::string text;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Ping, n, text)
};

struct Harness {
  InMemoryBus bus;
  double now = 0.0;
  std::unique_ptr<InMemoryBus::Endpoint> ea = bus.attach(1), eb = bus.attach(2), ec = bus.attach(3);
  Radio a{*ea, {}, [this] { return now; }};
  Radio b{*eb, {}, [this] { return now; }};
  Radio c{*ec, {}, [this] { return now; }};
};

TEST(Radio, TypedUnicastReachesOnlyItsDestination) {
  Harness h;
  std::vector<Ping> at_b, at_c;
  h.b.on<Ping>([&](const Envelope& e, const Ping& p) {
    EXPECT_EQ(e.source, 1);
    at_b.push_back(p);
  });
  h.c.on<Ping>([&](const Envelope&, const Ping& p) { at_c.push_back(p); });
  EXPECT_EQ(h.a.send(2, Ping{7, "hello"}), SendResult::kSent);
  ASSERT_EQ(at_b.size(), 1U);
  EXPECT_EQ(at_b[0].n, 7);
  EXPECT_EQ(at_b[0].text, "hello");
  EXPECT_TRUE(at_c.empty());
}

TEST(Radio, BroadcastReachesEveryoneButTheSender) {
  Harness h;
  int got = 0;
  h.a.on<Ping>([&](const Envelope&, const Ping&) { ADD_FAILURE() << "sender heard itself"; });
  h.b.on<Ping>([&](const Envelope& e, const Ping&) { got += e.destination == kBroadcast; });
  h.c.on<Ping>([&](const Envelope& e, const Ping&) { got += e.destination == kBroadcast; });
  h.a.send(kBroadcast, Ping{1, ""});
  EXPECT_EQ(got, 2);
}

TEST(Radio, MalformedAndUnknownFramesAreCountedAndDropped) {
  Harness h;
  std::vector<std::string> logged;
  Radio logging_b(*h.eb, {}, [&] { return h.now; }, [&](const std::string& s) { logged.push_back(s); });
  int handled = 0;
  logging_b.on<Ping>([&](const Envelope&, const Ping&) { ++handled; });
  h.a.send_raw(2, Ping::kKind, {0xc1, 0xff, 0x00});                           // not MessagePack
  h.a.send_raw(2, Ping::kKind, nlohmann::json::to_msgpack(nlohmann::json{{"n", "x"}}));  // wrong type
  h.a.send_raw(2, 4242, {0x01});                                              // unknown kind
  EXPECT_EQ(handled, 0);
  const auto s = logging_b.stats();
  EXPECT_EQ(s.dropped_malformed, 2U);
  EXPECT_EQ(s.dropped_unknown_kind, 1U);
  EXPECT_EQ(s.received, 0U);
  EXPECT_EQ(logged.size(), 3U);
  h.a.send(2, Ping{3, "ok"});  // still works after garbage
  EXPECT_EQ(handled, 1);
}

TEST(Radio, IgnoredKindsAreCountedNotLoggedAndOtherUnknownKindsStillAre) {
  // A base service overhears the robots' one-hop traffic (BaseRadios): that is no error, but
  // a kind nobody declared must still reach the log.
  Harness h;
  std::vector<std::string> logged;
  Radio logging_b(*h.eb, {}, [&] { return h.now; }, [&](const std::string& s) { logged.push_back(s); });
  logging_b.ignore(4242);
  for (int i = 0; i < 3; ++i) h.a.send_raw(2, 4242, {0x01});
  auto s = logging_b.stats();
  EXPECT_EQ(s.dropped_overheard, 3U);
  EXPECT_EQ(s.dropped_unknown_kind, 0U);
  EXPECT_TRUE(logged.empty());
  h.a.send_raw(2, 4243, {0x01});
  s = logging_b.stats();
  EXPECT_EQ(s.dropped_unknown_kind, 1U);
  EXPECT_EQ(logged.size(), 1U);
  // A handler for an ignored kind takes precedence: the radio now speaks it.
  logging_b.ignore(Ping::kKind);
  int handled = 0;
  logging_b.on<Ping>([&](const Envelope&, const Ping&) { ++handled; });
  h.a.send(2, Ping{1, ""});
  EXPECT_EQ(handled, 1);
  EXPECT_EQ(logging_b.stats().dropped_overheard, 3U);
}

TEST(Radio, OversizeFramesAreRefusedAtSend) {
  InMemoryBus bus;
  auto e = bus.attach(1);
  Radio r(*e, RadioLimits{.max_body_bytes = 16, .max_frames_per_s = 100, .burst_frames = 10}, [] { return 0.0; });
  EXPECT_EQ(r.send(2, Ping{1, std::string(100, 'x')}), SendResult::kOversize);
  EXPECT_EQ(r.stats().refused_oversize, 1U);
}

TEST(Radio, RateLimitRefillsWithTime) {
  InMemoryBus bus;
  auto e = bus.attach(1);
  double now = 0.0;
  Radio r(*e, RadioLimits{.max_body_bytes = 4096, .max_frames_per_s = 10, .burst_frames = 5}, [&] { return now; });
  int sent = 0;
  for (int i = 0; i < 20; ++i) sent += r.send(2, Ping{i, ""}) == SendResult::kSent;
  EXPECT_EQ(sent, 5);
  now = 0.5;  // 5 more tokens
  sent = 0;
  for (int i = 0; i < 20; ++i) sent += r.send(2, Ping{i, ""}) == SendResult::kSent;
  EXPECT_EQ(sent, 5);
  EXPECT_EQ(r.stats().refused_rate, 30U);
}

TEST(Radio, AThrowingHandlerIsCountedNotFatal) {
  Harness h;
  h.b.on<Ping>([](const Envelope&, const Ping&) { throw std::runtime_error("bug"); });
  h.a.send(2, Ping{});
  EXPECT_EQ(h.b.stats().handler_errors, 1U);
}

}  // namespace
}  // namespace centibots::radio
