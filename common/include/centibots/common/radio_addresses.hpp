#pragma once
// Radio-plane addresses. Robots use their robot id; base-station services sit at the command
// center, behind its base-station radio(s), with addresses from kCommandCenterBase up.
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

inline constexpr bool is_base_station(int address) { return address >= kCommandCenterBase; }

}  // namespace centibots::radio
