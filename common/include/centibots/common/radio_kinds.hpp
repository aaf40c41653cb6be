#pragma once
// The radio message catalogue: every typed message on the radio plane has one kind here,
// so that two components never reuse a number (names live in one place).
#include <cstdint>

namespace centibots::radio::kinds {

// 1..99: diagnostics
inline constexpr std::uint16_t kPing = 1;
// 100..199: robot status and mission (robot_agent, commander)
inline constexpr std::uint16_t kRobotStatus = 100;
inline constexpr std::uint16_t kOoiReport = 101;
inline constexpr std::uint16_t kOoiAck = 102;
inline constexpr std::uint16_t kMakeWay = 103;  // robot -> robots nearby (robot/make_way.hpp)
inline constexpr std::uint16_t kPostRelief = 104;  // robot -> robots nearby (robot/messages.hpp)
// 200..299: dispatching (dispatcher library)
inline constexpr std::uint16_t kDispatchBase = 200;
// robot -> dispatcher (robot_agent/include/centibots/robot/messages.hpp)
inline constexpr std::uint16_t kJobRequest = 201;
inline constexpr std::uint16_t kOpenJobsQuery = 202;
inline constexpr std::uint16_t kBid = 203;
inline constexpr std::uint16_t kJobDone = 204;
inline constexpr std::uint16_t kJobClaim = 205;
inline constexpr std::uint16_t kJobAbandoned = 206;
inline constexpr std::uint16_t kPostHandover = 207;
// dispatcher -> robot
inline constexpr std::uint16_t kJobAssignment = 210;
inline constexpr std::uint16_t kNoJob = 211;
inline constexpr std::uint16_t kOpenJobsOffer = 212;
inline constexpr std::uint16_t kBidRejected = 213;
inline constexpr std::uint16_t kClaimAccepted = 214;
inline constexpr std::uint16_t kClaimRejected = 215;
inline constexpr std::uint16_t kJobRevoked = 216;
inline constexpr std::uint16_t kRelieve = 217;
// 300..399: mapping (mappers and map_publisher, map_publisher/include/centibots/mapping/)
inline constexpr std::uint16_t kMappingBase = 300;
inline constexpr std::uint16_t kMappingScan = 301;           // mapping::ScanMessage
inline constexpr std::uint16_t kMappingFrontierClaim = 302;  // mapping::FrontierClaim
inline constexpr std::uint16_t kMappingScanAck = 303;        // mapping::ScanAck
inline constexpr std::uint16_t kMappingMapperDone = 304;     // mapping::MapperDone
inline constexpr std::uint16_t kMappingMapperDoneAck = 305;  // mapping::MapperDoneAck
inline constexpr std::uint16_t kMappingScanDigest = 306;     // mapping::ScanDigest
inline constexpr std::uint16_t kMappingScanBatch = 307;      // mapping::ScanBatch

// 400..499: the command center's wired network (twin/wired_messages.hpp)
inline constexpr std::uint16_t kMapRequest = 401;
inline constexpr std::uint16_t kMapOffer = 402;
inline constexpr std::uint16_t kPlacementRequest = 403;
inline constexpr std::uint16_t kPlacementReply = 404;
inline constexpr std::uint16_t kTeamJobList = 405;
inline constexpr std::uint16_t kDispatcherReport = 406;
inline constexpr std::uint16_t kMappingStatusRequest = 407;  // twin::MappingStatusRequest
inline constexpr std::uint16_t kMappingStatus = 408;         // twin::MappingStatus

}  // namespace centibots::radio::kinds
