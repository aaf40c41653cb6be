#pragma once
// radio::Transport over the world's radio medium (World::send / take_delivered): robots'
// radios are their robot's node; every base-station service (commander, dispatchers) sits
// behind the world's base-station node. The radio addresses ride in a small header in
// front of the body, since the medium only knows node ids.
#include <functional>
#include <map>
#include <memory>

#include "centibots/common/radio.hpp"
#include "centibots/world/world.hpp"

namespace centibots::twin {

class WorldRadioHub {
 public:
  WorldRadioHub(world::World& world, world::NodeId base_node) : world_(world), base_node_(base_node) {}
  /// A transport at `address` (a robot id, or a base-station address >= kCommandCenterBase).
  std::unique_ptr<radio::Transport> attach(int address);
  /// Hands every frame the medium delivered so far to its receivers.
  void pump();
  [[nodiscard]] std::uint64_t delivered() const { return delivered_; }

 private:
  class Endpoint;
  bool transmit(const radio::Frame& frame);
  void deliver(int address, const radio::Frame& frame);
  world::World& world_;
  world::NodeId base_node_;
  std::map<int, Endpoint*> endpoints_;
  std::uint64_t delivered_ = 0;
};

}  // namespace centibots::twin
