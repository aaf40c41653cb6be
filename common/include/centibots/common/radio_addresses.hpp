#pragma once
// Radio-plane addresses. Robots use their robot id; base-station services sit at the command
// center, behind its base-station radio(s), with addresses from kCommandCenterBase up.
#include "centibots/common/radio.hpp"  // kBroadcast

namespace centibots::radio {

inline constexpr int kCommandCenterBase = 100000;
inline constexpr int kCommanderAddress = kCommandCenterBase;
inline constexpr int kMapPublisherAddress = kCommandCenterBase + 1;
inline constexpr int kSpareAddress = kCommandCenterBase + 2;
/// Dispatcher of team T: kDispatcherBase + T.
inline constexpr int kDispatcherBase = kCommandCenterBase + 100;

/// Receiver of a broadcast that reached the command center's base station: every
/// base-station service hears it.
inline constexpr int kAllBaseServices = -2;

/// A broadcast to the sender's radio neighbours only, relayed by nobody: a robot asking the
/// robots around it to make way (ours). Flooded over the whole mesh, every such request of a
/// jam of 30 robots reached all 100, and sim_world's relay dropped thousands of frames a
/// minute, statuses and assignments among them (a 100-robot run, 2026-12-17).
inline constexpr int kNeighbours = -3;

/// A destination a frame may carry: an address (>= 0) or one of the broadcasts above.
inline constexpr bool is_destination(int address) { return address >= kNeighbours; }
/// Every robot in reach hears it (all of the mesh, or the neighbours only).
inline constexpr bool is_broadcast(int address) { return address == kBroadcast || address == kNeighbours; }

inline constexpr bool is_base_station(int address) { return address >= kCommandCenterBase; }

}  // namespace centibots::radio
