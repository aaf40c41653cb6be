#include "centibots/twin/dispatch_events.hpp"

#include <string>
#include <variant>

namespace centibots::twin {

void DispatchEventRecorder::record(MissionRecord& record, double now_s, dispatch::TeamId team,
                                   const std::vector<dispatch::Outgoing>& outs) {
  for (const auto& o : outs) {
    if (const auto* a = std::get_if<dispatch::JobAssignment>(&o)) {
      auto [it, fresh] = last_assigned_.try_emplace(a->robot, a->job.id);
      if (fresh || it->second != a->job.id) {
        it->second = a->job.id;
        record.add({now_s, EventKind::kJobAssigned, a->robot, a->job.id, team,
                    std::string(dispatch::to_string(a->job.kind))});
      }
    } else if (const auto* ca = std::get_if<dispatch::ClaimAccepted>(&o)) {
      if (ca->acknowledges_done) continue;  // the job is done; nothing changed hands
      last_assigned_[ca->robot] = ca->job;
      record.add({now_s, EventKind::kJobAssigned, ca->robot, ca->job, team, "claim"});
    } else if (const auto* rv = std::get_if<dispatch::JobRevoked>(&o)) {
      // A reminder leaves the job book as it was: the job is somebody else's already.
      if (rv->reason == dispatch::RevokeReason::reminder) continue;
      record.add({now_s, EventKind::kJobRequeued, rv->robot, rv->job, team,
                  std::string(dispatch::to_string(rv->reason))});
    } else if (const auto* rl = std::get_if<dispatch::Relieve>(&o)) {
      record.add({now_s, EventKind::kReplacement, rl->robot, rl->post, team, "by " + std::to_string(rl->replaced_by)});
    }
  }
}

}  // namespace centibots::twin
