#pragma once
// What a dispatcher's outgoing messages mean for the run record (issue 7's recorder): a job
// assigned (once per robot and job, not at every repeat of the same assignment), a claim
// accepted, a job taken back (re-queued), a guard relieved by its replacement. One
// definition for the twin and the dispatcher process, so both records say the same.
#include <map>
#include <vector>

#include "centibots/dispatch/messages.hpp"
#include "centibots/twin/mission_record.hpp"

namespace centibots::twin {

class DispatchEventRecorder {
 public:
  void record(MissionRecord& record, double now_s, dispatch::TeamId team,
              const std::vector<dispatch::Outgoing>& outs);

 private:
  /// The job each robot was last assigned: a dispatcher repeats an assignment until the
  /// robot acknowledges it, and the record keeps the first.
  std::map<dispatch::RobotId, dispatch::JobId> last_assigned_;
};

}  // namespace centibots::twin
