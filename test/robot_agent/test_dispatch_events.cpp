// DispatchEventRecorder: what a dispatcher's answers mean for the run record. Only changes of
// hands are events: repeats, acknowledgements of a done job and reminders are not.
#include <gtest/gtest.h>

#include "centibots/twin/dispatch_events.hpp"

namespace centibots::twin {
namespace {

using dispatch::ClaimAccepted;
using dispatch::JobAssignment;
using dispatch::JobRevoked;
using dispatch::Outgoing;
using dispatch::RevokeReason;

JobAssignment assignment(dispatch::RobotId robot, dispatch::JobId job) {
  JobAssignment a;
  a.robot = robot;
  a.job.id = job;
  return a;
}

TEST(DispatchEventRecorder, RecordsChangesOfHandsOnly) {
  MissionRecord record;
  DispatchEventRecorder r;
  r.record(record, 1.0, 0, {assignment(1, 5)});
  r.record(record, 2.0, 0, {assignment(1, 5)});  // repeated until the robot says it has it
  // Robot 1 reported job 4 done again; the answer is an acknowledgement, nothing is handed out.
  r.record(record, 3.0, 0, {ClaimAccepted{1, 4, /*acknowledges_done=*/true}});
  r.record(record, 4.0, 0, {assignment(1, 5)});
  r.record(record, 5.0, 0, {ClaimAccepted{1, 6}});  // a real claim
  r.record(record, 6.0, 0, {JobRevoked{2, 7, RevokeReason::reminder}});
  r.record(record, 7.0, 0, {JobRevoked{1, 6, RevokeReason::silent}});
  ASSERT_EQ(record.events().size(), 3U);
  EXPECT_EQ(record.events()[0].kind, EventKind::kJobAssigned);
  EXPECT_EQ(record.events()[0].job, 5U);
  EXPECT_EQ(record.events()[1].kind, EventKind::kJobAssigned);
  EXPECT_EQ(record.events()[1].job, 6U);
  EXPECT_EQ(record.events()[1].detail, "claim");
  EXPECT_EQ(record.events()[2].kind, EventKind::kJobRequeued);
  EXPECT_EQ(record.events()[2].robot, 1U);
  EXPECT_EQ(record.events()[2].detail, "silent");
}

}  // namespace
}  // namespace centibots::twin
