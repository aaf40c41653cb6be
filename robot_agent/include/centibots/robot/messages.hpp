#pragma once
// The robot's radio messages: the dispatch library's message structs wrapped with a kind and
// a name for common/radio.hpp (kinds in radio_kinds.hpp), plus the OOI report and its ack.
#include <nlohmann/json.hpp>

#include "centibots/common/radio.hpp"
#include "centibots/common/radio_kinds.hpp"
#include "centibots/dispatch/messages.hpp"

namespace centibots::robot {

#define CENTIBOTS_ROBOT_WIRE(Name, Base, Kind)                    \
  struct Name : Base {                                            \
    static constexpr std::uint16_t kKind = radio::kinds::Kind;    \
    static constexpr const char* kName = #Name;                   \
    Name() = default;                                             \
    explicit Name(const Base& b) : Base(b) {}                     \
  };                                                              \
  void to_json(nlohmann::json& j, const Name& m);                 \
  void from_json(const nlohmann::json& j, Name& m);

CENTIBOTS_ROBOT_WIRE(RobotStatusMsg, dispatch::RobotStatus, kRobotStatus)
CENTIBOTS_ROBOT_WIRE(JobRequestMsg, dispatch::JobRequest, kJobRequest)
CENTIBOTS_ROBOT_WIRE(OpenJobsQueryMsg, dispatch::OpenJobsQuery, kOpenJobsQuery)
CENTIBOTS_ROBOT_WIRE(BidMsg, dispatch::Bid, kBid)
CENTIBOTS_ROBOT_WIRE(JobDoneMsg, dispatch::JobDone, kJobDone)
CENTIBOTS_ROBOT_WIRE(JobClaimMsg, dispatch::JobClaim, kJobClaim)
CENTIBOTS_ROBOT_WIRE(JobAbandonedMsg, dispatch::JobAbandoned, kJobAbandoned)
CENTIBOTS_ROBOT_WIRE(PostHandoverMsg, dispatch::PostHandover, kPostHandover)
CENTIBOTS_ROBOT_WIRE(JobAssignmentMsg, dispatch::JobAssignment, kJobAssignment)
CENTIBOTS_ROBOT_WIRE(NoJobMsg, dispatch::NoJob, kNoJob)
CENTIBOTS_ROBOT_WIRE(OpenJobsOfferMsg, dispatch::OpenJobsOffer, kOpenJobsOffer)
CENTIBOTS_ROBOT_WIRE(BidRejectedMsg, dispatch::BidRejected, kBidRejected)
CENTIBOTS_ROBOT_WIRE(ClaimAcceptedMsg, dispatch::ClaimAccepted, kClaimAccepted)
CENTIBOTS_ROBOT_WIRE(ClaimRejectedMsg, dispatch::ClaimRejected, kClaimRejected)
CENTIBOTS_ROBOT_WIRE(JobRevokedMsg, dispatch::JobRevoked, kJobRevoked)
CENTIBOTS_ROBOT_WIRE(RelieveMsg, dispatch::Relieve, kRelieve)
#undef CENTIBOTS_ROBOT_WIRE

/// The camera saw the OOI (robot -> commander); retried until acknowledged.
struct OoiReport {
  static constexpr std::uint16_t kKind = radio::kinds::kOoiReport;
  static constexpr const char* kName = "OoiReport";
  std::uint32_t robot = 0;
  dispatch::Point2 position_m;
  double seen_at_s = 0.0;
};
struct OoiAck {
  static constexpr std::uint16_t kKind = radio::kinds::kOoiAck;
  static constexpr const char* kName = "OoiAck";
  std::uint32_t robot = 0;
};
/// A robot pressed against a body on its way asks the robots nearby to clear it
/// (make_way.hpp): `way_m` is where it is, then points along its planned path ahead.
struct MakeWay {
  static constexpr std::uint16_t kKind = radio::kinds::kMakeWay;
  static constexpr const char* kName = "MakeWay";
  std::uint32_t robot = 0;
  std::vector<dispatch::Point2> way_m;
};
/// replace(agent1, agent2) done on the spot (ours): a robot that has reached a guard post tells
/// the robots next to it (radio::kNeighbours, one hop, no route to the base needed) that it
/// holds the post now. A guard still holding that post that got there earlier is relieved:
/// it leaves and carries the news back (dispatch::PostHandover).
struct PostRelief {
  static constexpr std::uint16_t kKind = radio::kinds::kPostRelief;
  static constexpr const char* kName = "PostRelief";
  std::uint32_t robot = 0;  ///< the new guard
  dispatch::JobId job = 0;  ///< the job it came on (guard or replace)
  dispatch::TeamId team = 0;
  dispatch::Point2 post_m;
  double on_post_since_s = 0.0;  ///< when it reached the post
  std::optional<std::uint32_t> replaces;  ///< Job::replaces, for the logs
};
void to_json(nlohmann::json& j, const MakeWay& m);
void from_json(const nlohmann::json& j, MakeWay& m);
void to_json(nlohmann::json& j, const PostRelief& m);
void from_json(const nlohmann::json& j, PostRelief& m);
void to_json(nlohmann::json& j, const OoiReport& m);
void from_json(const nlohmann::json& j, OoiReport& m);
void to_json(nlohmann::json& j, const OoiAck& m);
void from_json(const nlohmann::json& j, OoiAck& m);

/// Jobs as the messages encode them (also used on the wired network).
nlohmann::json job_json(const dispatch::Job& job);
dispatch::Job job_of(const nlohmann::json& j);
nlohmann::json jobs_json(const std::vector<dispatch::Job>& jobs);
std::vector<dispatch::Job> jobs_of(const nlohmann::json& j);

/// Sends a dispatcher's outgoing message to its robot (dispatch::destination).
radio::SendResult send_outgoing(radio::Radio& radio, const dispatch::Outgoing& message);
/// Registers handlers for every robot -> dispatcher message; each is handed over as Incoming.
void on_incoming(radio::Radio& radio,
                 std::function<void(const radio::Envelope&, const dispatch::Incoming&)> handler);

}  // namespace centibots::robot
