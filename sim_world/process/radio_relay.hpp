#pragma once
// sim_world's end of the radio plane: frames from every radio come up on one reader, go
// through the world's radio medium (range, walls, multi-hop, channel capacity, loss) and
// the survivors go down to their receivers, each on its own topic (topics::receiver_topic).
// Base-station services (addresses from radio::kCommandCenterBase) all sit behind the
// command center's base-station node.
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "centibots/common/radio.hpp"
#include "centibots/services/participant.hpp"
#include "centibots/services/receiver_writers.hpp"
#include "centibots/world/world.hpp"
#include <centibots_idl/BodyPubSubTypes.h>  // RadioDelivery

namespace centibots {

struct RelayStats {
  std::uint64_t frames_in = 0;
  std::uint64_t frames_out = 0;
  std::uint64_t malformed = 0;
  std::uint64_t refused_by_medium = 0;
  /// Delivered by the medium but dropped because the downlink writer fell this far behind.
  std::uint64_t dropped_overload = 0;
};

class RadioRelay {
 public:
  RadioRelay(Participant& participant, world::NodeId base_station_node);
  ~RadioRelay();
  RadioRelay(const RadioRelay&) = delete;
  RadioRelay& operator=(const RadioRelay&) = delete;

  /// Creates the downlink writer of radio `address` ahead of its first delivery (a robot's,
  /// at its hello), so its reader has matched by then.
  void open(int address) { downlink_.open(address); }
  /// Hands every frame received since the last call to the world's medium.
  void push_uplink(world::World& world);
  /// Delivers what the medium delivered up to the world's current time. The DDS writes
  /// happen on the relay's writer thread: under load a write costs milliseconds, and a flood
  /// written from the simulation thread stopped the sim clock (measured: 9 ticks in 187 s at
  /// 200 pinging robots). Past kMaxQueued frames the oldest are dropped and counted.
  void deliver(world::World& world);
  [[nodiscard]] RelayStats stats() const;

 private:
  class Listener;
  /// The listener's reader: uplink_ is not yet set when radios already send while
  /// create_datareader runs (the listener may fire before it returns).
  void on_data(dds::DataReader* uplink);

  Participant& participant_;
  world::NodeId base_node_;
  std::unique_ptr<Listener> listener_;
  dds::DataReader* uplink_ = nullptr;
  ReceiverWriters<msg::RadioDeliveryPubSubType> downlink_;
  void write_loop();
  static constexpr std::size_t kMaxQueued = 4096;  // as deep as the uplink reader
  mutable std::mutex mutex_;
  std::vector<radio::Frame> queue_;
  RelayStats stats_;
  struct Outgoing;
  std::deque<std::unique_ptr<Outgoing>> outgoing_;
  std::condition_variable outgoing_cv_;
  bool stop_ = false;
  std::thread writer_thread_;  // last: joined before the writer it uses goes
};

/// The frame envelope travels inside the medium's opaque payload (its bytes take air time,
/// as a real header would): source and destination addresses, kind, sequence, send time.
std::vector<std::uint8_t> pack_envelope(const radio::Frame& f);
bool unpack_envelope(const std::vector<std::uint8_t>& payload, radio::Frame& out);

}  // namespace centibots
