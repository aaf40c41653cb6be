#include "centibots/robot/messages.hpp"

#include <stdexcept>

namespace centibots::robot {
using nlohmann::json;
namespace {

template <class T>
void put_opt(json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}
template <class T>
void get_opt(const json& j, const char* key, std::optional<T>& v) {
  const auto it = j.find(key);
  if (it != j.end() && !it->is_null()) v = it->template get<T>();
  else v.reset();
}
json pt(const dispatch::Point2& p) { return json::array({p.x_m, p.y_m}); }
dispatch::Point2 pt(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }
}  // namespace

json job_json(const dispatch::Job& b) {
  json j{{"id", b.id}, {"kind", static_cast<int>(b.kind)}, {"p", pt(b.position_m)},
         {"node", b.node}, {"team", b.team}};
  put_opt(j, "replaces", b.replaces);
  return j;
}
dispatch::Job job_of(const json& j) {
  dispatch::Job b;
  b.id = j.at("id").get<dispatch::JobId>();
  const int kind = j.at("kind").get<int>();
  if (kind < 0 || kind > static_cast<int>(dispatch::JobKind::search_room)) throw std::out_of_range("job kind");
  b.kind = static_cast<dispatch::JobKind>(kind);
  b.position_m = pt(j.at("p"));
  b.node = j.at("node").get<dispatch::NodeId>();
  b.team = j.at("team").get<dispatch::TeamId>();
  get_opt(j, "replaces", b.replaces);
  return b;
}
json jobs_json(const std::vector<dispatch::Job>& v) {
  json a = json::array();
  for (const auto& b : v) a.push_back(job_json(b));
  return a;
}
std::vector<dispatch::Job> jobs_of(const json& j) {
  std::vector<dispatch::Job> v;
  for (const auto& e : j) v.push_back(job_of(e));
  return v;
}

void to_json(json& j, const RobotStatusMsg& m) {
  j = json{{"r", m.robot}, {"p", pt(m.position_m)}, {"b", m.battery},
           {"s", static_cast<int>(m.task_status)}};
  put_opt(j, "job", m.current_job);
}
void from_json(const json& j, RobotStatusMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.position_m = pt(j.at("p"));
  m.battery = j.at("b").get<double>();
  m.task_status = static_cast<dispatch::TaskStatus>(j.at("s").get<int>());
  get_opt(j, "job", m.current_job);
}
void to_json(json& j, const JobRequestMsg& m) {
  j = json{{"r", m.robot}, {"done", m.jobs_done}};
  if (m.position_m) j["p"] = pt(*m.position_m);
  put_opt(j, "b", m.battery);
}
void from_json(const json& j, JobRequestMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.jobs_done = j.at("done").get<std::uint32_t>();
  if (j.contains("p")) m.position_m = pt(j.at("p"));
  get_opt(j, "b", m.battery);
}
void to_json(json& j, const OpenJobsQueryMsg& m) { j = json{{"r", m.robot}}; }
void from_json(const json& j, OpenJobsQueryMsg& m) { m.robot = j.at("r").get<dispatch::RobotId>(); }
void to_json(json& j, const BidMsg& m) { j = json{{"r", m.robot}, {"round", m.round}, {"ranked", m.ranked}}; }
void from_json(const json& j, BidMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.round = j.at("round").get<dispatch::RoundId>();
  m.ranked = j.at("ranked").get<std::vector<dispatch::JobId>>();
}

#define CENTIBOTS_ROBOT_JOB_PAIR(Name)                                     \
  void to_json(json& j, const Name& m) { j = json{{"r", m.robot}, {"job", m.job}}; } \
  void from_json(const json& j, Name& m) {                                 \
    m.robot = j.at("r").get<dispatch::RobotId>();                          \
    m.job = j.at("job").get<dispatch::JobId>();                            \
  }
CENTIBOTS_ROBOT_JOB_PAIR(JobDoneMsg)
CENTIBOTS_ROBOT_JOB_PAIR(JobClaimMsg)
CENTIBOTS_ROBOT_JOB_PAIR(JobAbandonedMsg)
CENTIBOTS_ROBOT_JOB_PAIR(ClaimAcceptedMsg)
#undef CENTIBOTS_ROBOT_JOB_PAIR

// The reason goes along: a guard on its post obeys only some (RobotBrain, JobRevokedMsg).
// Without one (an older sender), or an unknown one: silent, as before.
void to_json(json& j, const JobRevokedMsg& m) {
  j = json{{"r", m.robot}, {"job", m.job}, {"why", static_cast<int>(m.reason)}};
}
void from_json(const json& j, JobRevokedMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.job = j.at("job").get<dispatch::JobId>();
  const int why = j.value("why", static_cast<int>(dispatch::RevokeReason::silent));
  const bool known = why >= 0 && why <= static_cast<int>(dispatch::RevokeReason::reminder);
  m.reason = known ? static_cast<dispatch::RevokeReason>(why) : dispatch::RevokeReason::silent;
}

void to_json(json& j, const JobAssignmentMsg& m) {
  j = json{{"r", m.robot}, {"job", job_json(m.job)}, {"nearby", jobs_json(m.nearby_open)}};
  if (!m.ahead.empty()) j["ahead"] = jobs_json(m.ahead);
  if (m.link_post_m) j["link"] = pt(*m.link_post_m);
}
void from_json(const json& j, JobAssignmentMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.job = job_of(j.at("job"));
  m.nearby_open = jobs_of(j.at("nearby"));
  if (j.contains("ahead")) m.ahead = jobs_of(j.at("ahead"));
  if (const auto it = j.find("link"); it != j.end()) m.link_post_m = pt(*it);
  else m.link_post_m.reset();
}
void to_json(json& j, const NoJobMsg& m) { j = json{{"r", m.robot}, {"why", static_cast<int>(m.reason)}}; }
void from_json(const json& j, NoJobMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.reason = static_cast<dispatch::NoJobReason>(j.at("why").get<int>());
}
void to_json(json& j, const OpenJobsOfferMsg& m) {
  j = json{{"r", m.robot}, {"round", m.round}, {"closes", m.closes_at_s},
           {"jobs", jobs_json(m.jobs)}, {"home", m.home_jobs}};
  put_opt(j, "steal", m.stealable);
}
void from_json(const json& j, OpenJobsOfferMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.round = j.at("round").get<dispatch::RoundId>();
  m.closes_at_s = j.at("closes").get<double>();
  m.jobs = jobs_of(j.at("jobs"));
  m.home_jobs = j.at("home").get<std::vector<dispatch::JobId>>();
  get_opt(j, "steal", m.stealable);
}
void to_json(json& j, const BidRejectedMsg& m) {
  j = json{{"r", m.robot}, {"round", m.round}, {"why", static_cast<int>(m.reason)}};
}
void from_json(const json& j, BidRejectedMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.round = j.at("round").get<dispatch::RoundId>();
  m.reason = static_cast<dispatch::BidRejectReason>(j.at("why").get<int>());
}
void to_json(json& j, const ClaimRejectedMsg& m) {
  j = json{{"r", m.robot}, {"job", m.job}, {"why", static_cast<int>(m.reason)}};
  put_opt(j, "holder", m.holder);
}
void from_json(const json& j, ClaimRejectedMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.job = j.at("job").get<dispatch::JobId>();
  m.reason = static_cast<dispatch::ClaimRejectReason>(j.at("why").get<int>());
  get_opt(j, "holder", m.holder);
}
void to_json(json& j, const PostHandoverMsg& m) {
  j = json{{"r", m.robot}, {"by", m.holder}, {"job", m.job}, {"t", m.seen_at_s}};
}
void from_json(const json& j, PostHandoverMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.holder = j.at("by").get<dispatch::RobotId>();
  m.job = j.at("job").get<dispatch::JobId>();
  m.seen_at_s = j.at("t").get<double>();
}
void to_json(json& j, const PostRelief& m) {
  j = json{{"r", m.robot}, {"job", m.job}, {"team", m.team}, {"p", pt(m.post_m)}, {"t", m.on_post_since_s}};
  put_opt(j, "replaces", m.replaces);
}
void from_json(const json& j, PostRelief& m) {
  m.robot = j.at("r").get<std::uint32_t>();
  m.job = j.at("job").get<dispatch::JobId>();
  m.team = j.at("team").get<dispatch::TeamId>();
  m.post_m = pt(j.at("p"));
  m.on_post_since_s = j.at("t").get<double>();
  get_opt(j, "replaces", m.replaces);
}
void to_json(json& j, const RelieveMsg& m) {
  j = json{{"r", m.robot}, {"by", m.replaced_by}, {"post", m.post}};
}
void from_json(const json& j, RelieveMsg& m) {
  m.robot = j.at("r").get<dispatch::RobotId>();
  m.replaced_by = j.at("by").get<dispatch::RobotId>();
  m.post = j.at("post").get<dispatch::JobId>();
}
void to_json(json& j, const OoiReport& m) {
  j = json{{"r", m.robot}, {"p", pt(m.position_m)}, {"t", m.seen_at_s}};
}
void from_json(const json& j, OoiReport& m) {
  m.robot = j.at("r").get<std::uint32_t>();
  m.position_m = pt(j.at("p"));
  m.seen_at_s = j.at("t").get<double>();
}
void to_json(json& j, const MakeWay& m) {
  json way = json::array();
  for (const auto& p : m.way_m) way.push_back(pt(p));
  j = json{{"r", m.robot}, {"w", way}};
}
void from_json(const json& j, MakeWay& m) {
  m.robot = j.at("r").get<std::uint32_t>();
  m.way_m.clear();
  for (const auto& p : j.at("w")) m.way_m.push_back(pt(p));
}
void to_json(json& j, const OoiAck& m) { j = json{{"r", m.robot}}; }
void from_json(const json& j, OoiAck& m) { m.robot = j.at("r").get<std::uint32_t>(); }

radio::SendResult send_outgoing(radio::Radio& radio, const dispatch::Outgoing& message) {
  const int to = static_cast<int>(dispatch::destination(message));
  return std::visit(
      [&](const auto& m) -> radio::SendResult {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, dispatch::JobAssignment>) return radio.send(to, JobAssignmentMsg(m));
        else if constexpr (std::is_same_v<T, dispatch::NoJob>) return radio.send(to, NoJobMsg(m));
        else if constexpr (std::is_same_v<T, dispatch::OpenJobsOffer>) return radio.send(to, OpenJobsOfferMsg(m));
        else if constexpr (std::is_same_v<T, dispatch::BidRejected>) return radio.send(to, BidRejectedMsg(m));
        else if constexpr (std::is_same_v<T, dispatch::ClaimAccepted>) return radio.send(to, ClaimAcceptedMsg(m));
        else if constexpr (std::is_same_v<T, dispatch::ClaimRejected>) return radio.send(to, ClaimRejectedMsg(m));
        else if constexpr (std::is_same_v<T, dispatch::JobRevoked>) return radio.send(to, JobRevokedMsg(m));
        else return radio.send(to, RelieveMsg(m));
      },
      message);
}

void on_incoming(radio::Radio& radio,
                 std::function<void(const radio::Envelope&, const dispatch::Incoming&)> handler) {
  radio.on<RobotStatusMsg>([handler](const radio::Envelope& e, const RobotStatusMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::RobotStatus&>(m)});
  });
  radio.on<JobRequestMsg>([handler](const radio::Envelope& e, const JobRequestMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::JobRequest&>(m)});
  });
  radio.on<OpenJobsQueryMsg>([handler](const radio::Envelope& e, const OpenJobsQueryMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::OpenJobsQuery&>(m)});
  });
  radio.on<BidMsg>([handler](const radio::Envelope& e, const BidMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::Bid&>(m)});
  });
  radio.on<JobDoneMsg>([handler](const radio::Envelope& e, const JobDoneMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::JobDone&>(m)});
  });
  radio.on<JobClaimMsg>([handler](const radio::Envelope& e, const JobClaimMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::JobClaim&>(m)});
  });
  radio.on<JobAbandonedMsg>([handler](const radio::Envelope& e, const JobAbandonedMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::JobAbandoned&>(m)});
  });
  radio.on<PostHandoverMsg>([handler](const radio::Envelope& e, const PostHandoverMsg& m) {
    handler(e, dispatch::Incoming{static_cast<const dispatch::PostHandover&>(m)});
  });
}

}  // namespace centibots::robot
