// The behaviour loop on a fake body and a queued in-memory radio, with a real Dispatcher.
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <string>
#include <utility>

#include "centibots/common/inflation.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/dispatch/dispatcher.hpp"
#include "centibots/robot/brain.hpp"
#include "fakes.hpp"

namespace centibots::robot {
namespace {

/// Frames wait in a queue until pump(): no re-entrant handlers.
class QueueBus {
 public:
  class End final : public radio::Transport {
   public:
    End(QueueBus& bus, int a) : bus_(bus), a_(a) {}
    [[nodiscard]] int address() const override { return a_; }
    bool transmit(const radio::Frame& f) override {
      if (!bus_.connected) return false;
      bus_.queue.push_back(f);
      return true;
    }
    void set_receiver(std::function<void(const radio::Frame&)> r) override { rx = std::move(r); }
    std::function<void(const radio::Frame&)> rx;

   private:
    QueueBus& bus_;
    int a_;
  };
  End& attach(int a) { return *ends.emplace(a, std::make_unique<End>(*this, a)).first->second; }
  void pump() {
    while (!queue.empty()) {
      auto f = queue.front();
      queue.pop_front();
      for (auto& [a, e] : ends) {
        const bool base = radio::is_base_station(a);
        if (a == f.source || !e->rx) continue;
        // A robot beyond the base's reach neither hears the base nor is heard by it; robots
        // still hear each other.
        const bool cut = reaches_base && radio::is_base_station(a) != radio::is_base_station(f.source) &&
                         !reaches_base(radio::is_base_station(a) ? f.source : a);
        if (cut) continue;
        if (f.destination == a || radio::is_broadcast(f.destination) ||
            (base && f.destination == radio::kAllBaseServices))
          e->rx(f);
      }
    }
  }
  bool connected = true;
  /// Unset: every robot reaches the base station.
  std::function<bool(int robot)> reaches_base;
  std::deque<radio::Frame> queue;
  std::map<int, std::unique_ptr<End>> ends;
};

struct World {
  double t = 0.0;
  QueueBus bus;
  PathPlanner planner{inflate_obstacles(test::room(true), 0.2)};
  test::FakeRobot bot;
  std::shared_ptr<dispatch::EuclideanTravelCost> cost = std::make_shared<dispatch::EuclideanTravelCost>();
  radio::Radio robot_radio{bus.attach(1), {}, [this] { return t; }};
  radio::Radio disp_radio{bus.attach(radio::kDispatcherBase), {}, [this] { return t; }};
  radio::Radio cmd_radio{bus.attach(radio::kCommanderAddress), {}, [this] { return t; }};
  dispatch::Dispatcher dispatcher{dispatch::DispatcherConfig{}, cost};
  std::unique_ptr<RobotBrain> brain;
  std::vector<dispatch::JobId> done;
  int ooi_reports = 0;
  bool ack_ooi = true;

  /// `door`: the room's wall at x = 5 m has its door (test::room).
  explicit World(BrainConfig c = {}, bool door = true) : planner(inflate_obstacles(test::room(door), 0.2)) {
    bot.s.odometry_pose = {1.0, 1.0, 0.0};
    c.robot = 1;
    c.start_m = {1.0, 1.0};
    brain = std::make_unique<RobotBrain>(c, planner, cost, bot, bot, robot_radio);
    on_incoming(disp_radio, [this](const radio::Envelope&, const dispatch::Incoming& in) {
      if (const auto* d = std::get_if<dispatch::JobDone>(&in)) done.push_back(d->job);
      for (const auto& o : dispatcher.handle(in, t)) send_outgoing(disp_radio, o);
    });
    cmd_radio.on<OoiReport>([this](const radio::Envelope& e, const OoiReport& r) {
      ++ooi_reports;
      if (ack_ooi) cmd_radio.send(e.source, OoiAck{r.robot});
    });
  }
  void run(double seconds) {
    for (double end = t + seconds; t < end; t += 0.1) {
      brain->step(t);
      bus.pump();
      for (const auto& o : dispatcher.tick(t)) send_outgoing(disp_radio, o);
      bus.pump();
      bot.tick(0.1);
    }
  }
};

dispatch::Job job(dispatch::JobId id, double x, double y,
                  dispatch::JobKind k = dispatch::JobKind::search_for) {
  dispatch::Job j;
  j.id = id;
  j.kind = k;
  j.position_m = {x, y};
  return j;
}

TEST(RobotBrain, ManagedModeDoesEveryJobAndReportsIt) {
  World w;
  w.dispatcher.add_jobs({job(1, 3.0, 3.0), job(2, 8.0, 4.0)});
  w.run(60.0);
  EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 2U);
  EXPECT_EQ(w.brain->jobs_done(), 2U);
  // Nothing left: it keeps asking (waiting for an answer, or idle until the retry).
  EXPECT_TRUE(w.brain->mode() == RobotBrain::Mode::kWaiting ||
              w.brain->mode() == RobotBrain::Mode::kIdle)
      << w.brain->mode_name();
}

TEST(RobotBrain, ANodeItCanNeitherReachNorSeeIsGivenBackThriceThenSweptFromNearBy) {
  // The node is 2 m away behind a wall with no door: no path, no sight. The first three
  // tries give the job back (each asking less of the view); the fourth sweeps from here.
  World w({}, false);
  w.bot.s.odometry_pose = {4.0, 1.0, 0.0};
  std::vector<std::string> events;
  w.brain->set_event_log([&](const std::string& e) { events.push_back(e); });
  w.dispatcher.add_jobs({job(1, 6.0, 1.0)});
  w.run(120.0);
  EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 1U);
  EXPECT_EQ(w.dispatcher.stats().abandoned_jobs, 3U);
  int given_back = 0;
  for (const auto& e : events) given_back += e.find("without its view") != std::string::npos;
  EXPECT_EQ(given_back, 3);
}

TEST(RobotBrain, AuctionModeBidsAndWorks) {
  BrainConfig c;
  c.mode = dispatch::DispatchMode::auction;
  World w(c);
  dispatch::DispatcherConfig dc;
  dc.mode = dispatch::DispatchMode::auction;
  w.dispatcher = dispatch::Dispatcher(dc, w.cost);
  w.dispatcher.add_jobs({job(1, 3.0, 3.0), job(2, 4.0, 1.5)});
  w.run(60.0);
  EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 2U);
}

TEST(RobotBrain, GuardJobEndsInGuardingAndRelieveSendsHome) {
  World w;
  w.dispatcher.add_jobs({job(7, 3.0, 3.0, dispatch::JobKind::guard)});
  w.run(20.0);
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  ASSERT_FALSE(w.done.empty());  // re-sent while unconfirmed; the dispatcher records it once
  for (auto id : w.done) EXPECT_EQ(id, 7U);
  EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 1U);
  w.disp_radio.send(1, RelieveMsg({1, 2, 7}));
  w.bus.pump();
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kHeadingHome);
  w.run(20.0);
  EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kGuarding);
  // Home, where with nothing to do it parks against the nearest wall (out of the way).
  EXPECT_LT((w.bot.s.odometry_pose.position() - Eigen::Vector2d(1.0, 1.0)).norm(),
            0.5 + ActParams{}.guard_park_shift_m);
}

TEST(RobotBrain, ConnectivityLossReturnsTowardStart) {
  BrainConfig c;
  c.connectivity_wait_s = 5.0;
  World w(c);
  w.bot.s.odometry_pose = {8.0, 4.0, 0.0};
  w.bus.connected = false;
  w.run(4.0);
  EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kReturning);
  w.run(3.0);
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kReturning);
  w.run(10.0);
  EXPECT_LT(w.bot.s.odometry_pose.position().x(), 5.0);  // went back through the door
  w.bus.connected = true;
  w.dispatcher.add_jobs({job(1, 3.0, 3.0)});
  w.run(30.0);
  EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 1U);
}

TEST(RobotBrain, AnIdleRobotOutOfReachDrivesBackAsALinkAndStaysThere) {
  // Nothing to do and nothing to report, out of reach: with link_regain_after_s it drives
  // back toward the start long before the paper's wait is out; it asks on its way whatever
  // the chooser's back-off, so back in reach it hears a dispatcher within request_retry_s;
  // and then it stays where it heard it (a link for robots farther out) instead of parking.
  // (link_regain_after_s is above the chooser's retry_empty_after_s: an idle robot in reach
  // hears a dispatcher only that often.)
  BrainConfig paper;
  paper.connectivity_wait_s = 120.0;
  BrainConfig c = paper;
  c.link_regain_after_s = 15.0;
  {  // the paper's behaviour: it waits the 2 minutes out where it is
    World w(paper);
    w.bot.s.odometry_pose = {8.0, 4.0, 0.0};
    w.bus.connected = false;
    w.run(16.0);
    EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
    EXPECT_LT((w.bot.s.odometry_pose.position() - Eigen::Vector2d(8.0, 4.0)).norm(), 1e-9);
  }
  // Back in reach at several moments after it turned back (the fake body is home at once):
  // some fall in the chooser's back-off from its unanswered asks.
  for (const double unheard_s : {1.0, 4.0, 7.0, 10.0, 13.0, 16.0, 19.0, 22.0}) {
    SCOPED_TRACE(unheard_s);
    World w(c);
    w.bot.s.odometry_pose = {8.0, 4.0, 0.0};
    w.bus.connected = false;
    w.run(14.0);
    EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kReturning);
    w.run(2.0);
    ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
    w.run(unheard_s);
    ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
    w.bus.connected = true;
    const double back_in_reach_s = w.t;
    while (w.t < back_in_reach_s + 30.0 && w.brain->mode() == RobotBrain::Mode::kReturning) w.run(0.1);
    ASSERT_NE(w.brain->mode(), RobotBrain::Mode::kReturning) << "it never heard the dispatcher";
    EXPECT_LE(w.t - back_in_reach_s, c.request_retry_s + 0.5)
        << "it waited out the chooser's back-off before asking";
    if (unheard_s != 1.0) continue;
    const Eigen::Vector2d heard_at = w.bot.s.odometry_pose.position();
    w.run(30.0);  // NoJob answers meanwhile: idle, in reach, and it does not park
    EXPECT_TRUE(w.brain->mode() == RobotBrain::Mode::kIdle ||
                w.brain->mode() == RobotBrain::Mode::kWaiting) << w.brain->mode_name();
    EXPECT_EQ(w.brain->act(), nullptr);
    EXPECT_LT((w.bot.s.odometry_pose.position() - heard_at).norm(), 1e-9);
    // A job ends the link role: it goes.
    w.dispatcher.add_jobs({job(1, 3.0, 3.0)});
    w.run(30.0);
    EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 1U);
  }
}

TEST(RobotBrain, ItsToursDoneItStandsOnItsLinkPostUnheardThenCarriesItsReportsBack) {
  // Partition with link posts (dispatch/link_posts.hpp): the assignment names where to stand
  // once the region's tour is done. Out of reach, it goes there and stays although nothing is
  // heard for longer than report_carry_after_s and link_regain_after_s (the chain toward the
  // base is still forming), for link_post_hold_s; then it carries its reports back. That holds
  // even when the paper's connectivity wait, counted from when it left the base's reach, runs
  // out on the post (a robot reaches its post about when its 2 minutes are over).
  BrainConfig c;
  c.report_carry_after_s = 5.0;
  c.link_regain_after_s = 15.0;
  c.link_post_hold_s = 40.0;
  dispatch::DispatcherConfig dc;
  dc.mode = dispatch::DispatchMode::managed;
  dc.strategy = dispatch::StrategyKind::partition;
  dc.start_m = {1.0, 1.0};
  dc.partition.regions = 1;
  dc.partition.links.max_walk_m = 10.0;
  for (const auto& [links, wait_s] : {std::pair{false, 120.0}, std::pair{true, 120.0}, std::pair{true, 5.0}}) {
    SCOPED_TRACE(std::to_string(links) + " " + std::to_string(wait_s));
    c.connectivity_wait_s = wait_s;
    World w(c);
    dc.partition.links.spacing_m = links ? 3.5 : 0.0;
    w.dispatcher = dispatch::Dispatcher(dc, w.cost);
    // The tour from the start (1, 1): (3.5, 1.5), (6.5, 3), (8.5, 4.5). The chain toward its
    // end: (3.5, 1.5), (6.5, 3); the one tour gets the innermost post.
    w.dispatcher.add_jobs({job(1, 3.5, 1.5), job(2, 6.5, 3.0), job(3, 8.5, 4.5)});
    w.run(0.5);
    ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kWorking);
    w.bus.connected = false;
    for (int i = 0; i < 1200 && w.brain->jobs_done() < 3; ++i) w.run(0.1);
    ASSERT_EQ(w.brain->jobs_done(), 3U) << "it works its region's tour out of reach";
    w.run(25.0);
    const Eigen::Vector2d post(3.5, 1.5);
    if (!links) {
      EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
      continue;
    }
    EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
    EXPECT_LT((w.bot.s.odometry_pose.position() - post).norm(), 0.5) << "not on its post";
    w.run(20.0);  // the hold is over: back with the reports
    EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
    w.bus.connected = true;
    w.run(10.0);
    EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 3U);
  }
}

TEST(RobotBrain, ABusyRobotGivesBackAJobItWillNotTakeAtOnce) {
  // Another dispatcher pushes a guard post to a robot working for this one: it says so at
  // once, so that dispatcher reopens the post instead of keeping it booked for a robot that
  // never comes. Its own job, sent again, is not given back.
  World w;
  w.dispatcher.add_jobs({job(1, 8.0, 4.0)});
  w.run(0.5);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kWorking);
  radio::Radio other{w.bus.attach(radio::kDispatcherBase + 1), {}, [&w] { return w.t; }};
  std::vector<dispatch::JobId> given_back;
  other.on<JobAbandonedMsg>([&](const radio::Envelope&, const JobAbandonedMsg& m) { given_back.push_back(m.job); });
  dispatch::JobAssignment pushed;
  pushed.robot = 1;
  pushed.job = job(7, 2.0, 2.0);
  pushed.job.kind = dispatch::JobKind::guard;
  pushed.job.team = 1;
  other.send(1, JobAssignmentMsg(pushed));
  w.run(0.3);
  EXPECT_EQ(given_back, (std::vector<dispatch::JobId>{7}));
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kWorking);
  EXPECT_EQ(w.brain->job()->id, 1U);
}

TEST(RobotBrain, LowBatteryGivesJobBackAndHeadsHome) {
  World w;
  w.dispatcher.add_jobs({job(1, 8.0, 4.0)});
  w.run(0.5);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kWorking);
  w.bot.s.battery_level = 0.05;
  w.run(0.1);
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kHeadingHome);
  w.run(5.0);
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kHome);
  EXPECT_TRUE(w.dispatcher.jobs().is_open(1));
}

TEST(RobotBrain, OoiReportedUntilAcknowledged) {
  World w;
  w.bot.seen = {{3, true, 0.0, {2.0, 2.0}}};
  w.run(0.5);
  w.bot.seen.clear();
  w.run(5.0);
  EXPECT_TRUE(w.brain->ooi_reported());
  EXPECT_EQ(w.ooi_reports, 1);
}

TEST(RobotBrain, UnacknowledgedOoiIsCarriedHomeOnceTheWorkAtHandIsDone) {
  BrainConfig c;
  c.ooi_carry_after_s = 3.0;
  World w(c);
  w.ack_ooi = false;
  w.bot.s.odometry_pose = {8.0, 4.0, 0.0};
  w.dispatcher.add_jobs({job(1, 8.0, 4.0)});  // sweeping there when the news must be carried
  w.bot.seen = {{3, true, 0.0, {9.0, 4.0}}};
  w.run(0.5);
  w.bot.seen.clear();
  bool carried = false;
  for (int i = 0; i < 150; ++i) {
    w.run(0.1);
    if (w.brain->mode() == RobotBrain::Mode::kCarryingOoi && !carried) {
      carried = true;
      // The sweep went on (a job dropped out of range waits for a robot to come back for it)
      // and its completion was reported before the robot set off.
      EXPECT_EQ(w.brain->jobs_done(), 1U);
      EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 1U);
    }
  }
  EXPECT_TRUE(carried);
  EXPECT_FALSE(w.brain->ooi_reported());
  EXPECT_GT(w.ooi_reports, 1);
  w.ack_ooi = true;
  w.run(3.0);
  EXPECT_TRUE(w.brain->ooi_reported());
  EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kCarryingOoi);
}

}  // namespace
}  // namespace centibots::robot

namespace centibots::robot {
namespace {

/// The partition strategy with one region (every job is this robot's) and no nearby jobs.
void use_one_partition_region(World& w) {
  dispatch::DispatcherConfig dc;
  dc.strategy = dispatch::StrategyKind::partition;
  dc.partition.regions = 1;
  dc.nearby.enabled = false;
  w.dispatcher = dispatch::Dispatcher(dc, w.cost);
}

TEST(RobotBrain, OutOfRangeItWorksOnThroughItsRegionsNextJobs) {
  World w;
  use_one_partition_region(w);
  w.dispatcher.add_jobs({job(1, 3.0, 3.0), job(2, 4.0, 1.5)});
  w.run(0.5);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kWorking);
  ASSERT_TRUE(w.brain->job().has_value());
  const auto first = w.brain->job()->id;
  w.bus.connected = false;  // out of range from here on: no request can be answered
  for (int i = 0; i < 600 && w.brain->jobs_done() < 2; ++i) w.run(0.1);
  EXPECT_EQ(w.brain->jobs_done(), 2U) << "it did not take its region's next job without asking";
  EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 0U);  // nothing heard yet
  w.bus.connected = true;  // back in range: both completions arrive
  w.run(10.0);
  EXPECT_EQ(w.dispatcher.jobs().count(dispatch::JobState::done), 2U);
  EXPECT_EQ(w.dispatcher.jobs().holder(first), 1U);
}

TEST(RobotBrain, AnAnswerDoesNotConfirmACompletionLostOutOfRangeBeforeIt) {
  World w;
  use_one_partition_region(w);
  w.dispatcher.add_jobs({job(1, 3.0, 3.0), job(2, 8.0, 4.0)});
  w.run(0.5);
  ASSERT_TRUE(w.brain->job().has_value());
  const auto first = w.brain->job()->id;
  w.bus.connected = false;  // its JobDone and the claim of its next job are lost
  for (int i = 0; i < 600 && w.brain->jobs_done() < 1; ++i) w.run(0.1);
  ASSERT_EQ(w.brain->jobs_done(), 1U);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kWorking);  // on its region's next job
  const auto second = w.brain->job()->id;
  w.run(3.0);
  // Back in range, it hears the dispatcher (an answer to something else) before anything
  // it sends: that must not count as the completion having arrived.
  w.bus.connected = true;
  w.disp_radio.send(1, ClaimAcceptedMsg({1, second}));
  w.run(0.5);
  EXPECT_EQ(w.dispatcher.jobs().state(first), dispatch::JobState::done)
      << "the completion lost out of range was not sent again";
}

TEST(RobotBrain, UnreportedCompletionsSendItBackBeforeTheConnectivityWait) {
  for (const double carry_after_s : {0.0, 5.0}) {
    BrainConfig c;
    c.connectivity_wait_s = 120.0;
    c.report_carry_after_s = carry_after_s;
    World w(c);
    w.dispatcher.add_jobs({job(1, 8.0, 4.0)});
    w.run(0.5);
    ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kWorking);
    w.bus.connected = false;  // the JobDone will not get through
    for (int i = 0; i < 600 && w.brain->jobs_done() < 1; ++i) w.run(0.1);
    ASSERT_EQ(w.brain->jobs_done(), 1U);
    w.run(10.0);
    if (carry_after_s > 0.0) {
      EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
    } else {  // the paper's behaviour: it waits the 2 minutes out where it is
      EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kReturning) << w.brain->mode_name();
    }
  }
}

// Making way (make_way.hpp): robot 2, pressed in a jam, asks; robot 1 stands on its way.
MakeWay way_over(std::vector<dispatch::Point2> points) {
  MakeWay m;
  m.robot = 2;
  m.way_m = std::move(points);
  return m;
}

TEST(RobotBrain, AnIdleRobotOnAnothersWayMovesOffIt) {
  World w;
  radio::Radio other{w.bus.attach(2), {}, [&w] { return w.t; }};
  w.run(10.0);  // no jobs: idle, parked against the nearest wall
  ASSERT_EQ(w.brain->mode() == RobotBrain::Mode::kIdle || w.brain->mode() == RobotBrain::Mode::kWaiting, true)
      << w.brain->mode_name();
  const Eigen::Vector2d here = w.bot.s.odometry_pose.position();
  // A way that runs right past it.
  const std::vector<Eigen::Vector2d> way{{here.x() - 1.0, here.y()}, {here.x() + 3.0, here.y()}};
  other.send(radio::kBroadcast, way_over({{way[0].x(), way[0].y()}, {way[1].x(), way[1].y()}}));
  w.bus.pump();
  const auto* go = dynamic_cast<const GoTo*>(w.brain->act());
  ASSERT_NE(go, nullptr) << "it did not start to move";
  const Eigen::Vector2d spot = go->goal();  // the act ends on arrival: keep its goal
  EXPECT_GE(distance_to_way(spot, way), MakeWayParams{}.clearance_m);
  EXPECT_LE((spot - here).norm(), MakeWayParams{}.max_move_m + 0.1);
  w.run(20.0);
  const Eigen::Vector2d now = w.bot.s.odometry_pose.position();
  EXPECT_LT((now - spot).norm(), ActParams{}.goal_tolerance_m + 0.05);
  EXPECT_GE(distance_to_way(now, way), MakeWayParams{}.clearance_m - ActParams{}.goal_tolerance_m);
}

TEST(RobotBrain, MakeWayIsIgnoredByRobotsOffTheWayAndWhenMalformed) {
  World w;
  radio::Radio other{w.bus.attach(2), {}, [&w] { return w.t; }};
  w.run(10.0);
  const Eigen::Vector2d here = w.bot.s.odometry_pose.position();
  const Act* before = w.brain->act();
  // Far from it: nothing to clear.
  other.send(radio::kBroadcast, way_over({{here.x() + 3.0, here.y() + 3.0}, {here.x() + 6.0, here.y() + 3.0}}));
  // Garbage: a NaN point.
  other.send(radio::kBroadcast, way_over({{std::nan(""), here.y()}, {here.x() + 3.0, here.y()}}));
  w.bus.pump();
  EXPECT_EQ(w.brain->act(), before);

}

TEST(RobotBrain, AGuardOnAnothersWayMovesOffItWithinReachOfItsPostAndGuardsOn) {
  World w;
  radio::Radio other{w.bus.attach(2), {}, [&w] { return w.t; }};
  const Eigen::Vector2d post(3.0, 3.0);
  w.dispatcher.add_jobs({job(7, post.x(), post.y(), dispatch::JobKind::guard)});
  w.run(30.0);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  const Eigen::Vector2d parked = w.bot.s.odometry_pose.position();
  // Far from it: it stays.
  other.send(radio::kBroadcast, way_over({{parked.x() + 3.0, parked.y() + 3.0}, {parked.x() + 6.0, parked.y() + 3.0}}));
  w.run(5.0);
  EXPECT_LT((w.bot.s.odometry_pose.position() - parked).norm(), 0.05);
  // Right through where it stands: it parks off the way, near its post, and guards on.
  const std::vector<Eigen::Vector2d> way{{parked.x() - 1.0, parked.y()}, {parked.x() + 1.0, parked.y()}};
  other.send(radio::kBroadcast, way_over({{way[0].x(), way[0].y()}, {way[1].x(), way[1].y()}}));
  w.run(15.0);
  const Eigen::Vector2d now = w.bot.s.odometry_pose.position();
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  EXPECT_GE(distance_to_way(now, way), MakeWayParams{}.clearance_m - ActParams{}.goal_tolerance_m);
  EXPECT_LE((now - post).norm(), ActParams{}.near_enough_m + ActParams{}.guard_park_shift_m);
  ASSERT_TRUE(w.brain->job().has_value());
  EXPECT_EQ(w.brain->job()->id, 7U) << "it still holds its post";
}

// ---- replace(agent1, agent2) beyond the base's radio reach (ours): the relief on the spot.

/// Two robots and a protect-stage dispatcher; the base reaches only the left of the wall at
/// x = 5 m (test::room), the guard post is beyond it at (8, 4).
struct PostBeyondReach {
  double t = 0.0;
  QueueBus bus;
  PathPlanner planner{inflate_obstacles(test::room(true), 0.2)};
  std::shared_ptr<dispatch::EuclideanTravelCost> cost = std::make_shared<dispatch::EuclideanTravelCost>();
  test::FakeRobot bot1, bot2;
  radio::Radio radio1{bus.attach(1), {}, [this] { return t; }};
  radio::Radio radio2{bus.attach(2), {}, [this] { return t; }};
  radio::Radio disp_radio{bus.attach(radio::kDispatcherBase), {}, [this] { return t; }};
  dispatch::Dispatcher dispatcher{config(), cost};
  std::unique_ptr<RobotBrain> brain1, brain2;
  std::vector<std::string> events1;

  static dispatch::DispatcherConfig config() {
    dispatch::DispatcherConfig c;
    c.strategy = dispatch::StrategyKind::closest;
    c.nearby.enabled = false;
    c.requeue_after_s = 1000.0;
    c.protect.enabled = true;
    c.protect.guard_silent_after_s = 10.0;
    c.protect.out_of_reach_recheck_s = 1000.0;
    return c;
  }
  PostBeyondReach() {
    bus.reaches_base = [this](int robot) {
      const auto& b = robot == 1 ? bot1 : bot2;
      return b.s.odometry_pose.x_m < 5.0;
    };
    bot1.s.odometry_pose = {1.0, 1.0, 0.0};
    bot2.s.odometry_pose = {1.0, 2.0, 0.0};
    BrainConfig c;
    c.start_m = {1.0, 1.0};
    c.robot = 1;
    brain1 = std::make_unique<RobotBrain>(c, planner, cost, bot1, bot1, radio1);
    brain1->set_event_log([this](const std::string& e) { events1.push_back(e); });
    c.robot = 2;
    brain2 = std::make_unique<RobotBrain>(c, planner, cost, bot2, bot2, radio2);
    on_incoming(disp_radio, [this](const radio::Envelope&, const dispatch::Incoming& in) {
      for (const auto& o : dispatcher.handle(in, t)) send_outgoing(disp_radio, o);
    });
  }
  void run(double seconds) {
    for (double end = t + seconds; t < end; t += 0.1) {
      brain1->step(t);
      brain2->step(t);
      bus.pump();
      for (const auto& o : dispatcher.tick(t)) send_outgoing(disp_radio, o);
      bus.pump();
      bot1.tick(0.1);
      bot2.tick(0.1);
    }
  }
  /// Runs until `done` holds or `seconds` pass; true when it held.
  template <class F>
  bool run_until(F done, double seconds) {
    for (double end = t + seconds; t < end && !done();) run(0.1);
    return done();
  }
};

TEST(RobotBrain, AReplacementAtAPostBeyondReachRelievesTheGuardWhoCarriesTheNewsBack) {
  PostBeyondReach w;
  constexpr dispatch::JobId kPost = 7;
  w.dispatcher.add_jobs({job(kPost, 8.0, 4.0, dispatch::JobKind::guard)});
  // Robot 1 asks first and gets the post (robot 2 is told there is nothing). Its arrival is
  // heard this once (as if relayed by a robot passing by): the roster has it on the post.
  w.bus.reaches_base = nullptr;
  ASSERT_TRUE(w.run_until([&] { return w.dispatcher.guards().occupant(kPost) == 1U; }, 30.0));
  ASSERT_EQ(w.brain1->mode(), RobotBrain::Mode::kGuarding);
  w.bus.reaches_base = [&w](int robot) { return (robot == 1 ? w.bot1 : w.bot2).s.odometry_pose.x_m < 5.0; };
  // Robot 1 falls silent: after guard_silent_after_s robot 2 is sent to replace it.
  ASSERT_TRUE(w.run_until([&] { return w.brain2->job() && w.brain2->job()->kind == dispatch::JobKind::replace; }, 30.0));
  EXPECT_EQ(w.brain2->job()->replaces, 1U);
  const auto replace_job = w.brain2->job()->id;
  // Robot 2 arrives (its JobDone is never heard) and relieves robot 1 on the spot.
  ASSERT_TRUE(w.run_until([&] { return w.brain1->mode() != RobotBrain::Mode::kGuarding; }, 60.0))
      << "the old guard was not relieved";
  EXPECT_EQ(w.brain2->mode(), RobotBrain::Mode::kGuarding);
  EXPECT_EQ(w.brain1->mode(), RobotBrain::Mode::kReturning) << w.brain1->mode_name();
  ASSERT_EQ(w.events1.size(), 1U);
  EXPECT_NE(w.events1[0].find("relieved"), std::string::npos) << w.events1[0];
  // It goes back toward the start and, in reach, brings the news: the roster learns that
  // robot 2 holds the post although it never heard robot 2 there.
  ASSERT_TRUE(w.run_until([&] { return w.dispatcher.guards().occupant(kPost) == 2U; }, 60.0));
  EXPECT_EQ(w.dispatcher.jobs().state(replace_job), dispatch::JobState::done);
  EXPECT_EQ(w.dispatcher.stats().handovers_heard, 1U);
  EXPECT_FALSE(w.dispatcher.guards().is_guarding(1));
  // Robot 2 holds the post, alone; robot 1 is free for work (it takes the next job).
  w.dispatcher.add_jobs({job(9, 3.0, 3.0)});
  ASSERT_TRUE(w.run_until([&] { return w.dispatcher.jobs().state(9) == dispatch::JobState::done; }, 60.0));
  EXPECT_EQ(w.dispatcher.jobs().holder(9), 1U);
  EXPECT_EQ(w.brain2->mode(), RobotBrain::Mode::kGuarding);
  EXPECT_GT(w.bot2.s.odometry_pose.x_m, 5.0);
  EXPECT_LT(w.bot1.s.odometry_pose.x_m, 5.0);
  // No rotation: the silent holder of a post known to be beyond reach is not replaced again.
  w.run(100.0);
  EXPECT_EQ(w.dispatcher.stats().replacements_created, 1U);
  EXPECT_EQ(w.brain2->mode(), RobotBrain::Mode::kGuarding);
}

TEST(RobotBrain, AReliefFromAnotherPostOrFromANewerGuardIsIgnored) {
  World w;
  radio::Radio other{w.bus.attach(2), {}, [&w] { return w.t; }};
  w.run(5.0);  // idle first: it reaches its post well after t = 1 s
  w.dispatcher.add_jobs({job(7, 3.0, 3.0, dispatch::JobKind::guard)});
  w.run(20.0);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  PostRelief m;
  m.robot = 2;
  m.job = 42;
  m.post_m = {6.0, 3.0};  // another post
  m.on_post_since_s = w.t;
  other.send(radio::kNeighbours, m);
  w.bus.pump();
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  m.post_m = {3.0, 3.0};  // ours, but robot 2 got there before us: robot 2 is the one to go
  m.on_post_since_s = 1.0;
  other.send(radio::kNeighbours, m);
  w.bus.pump();
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  m.team = 3;  // ours and newer, but another team's post
  m.on_post_since_s = w.t;
  other.send(radio::kNeighbours, m);
  w.bus.pump();
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  m.team = 0;  // ours, newer: relieved
  other.send(radio::kNeighbours, m);
  w.bus.pump();
  EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kReturning);
}

TEST(RobotBrain, AGuardThatReachesItsPostAnnouncesItToTheRobotsNextToIt) {
  World w;
  radio::Radio other{w.bus.attach(2), {}, [&w] { return w.t; }};
  std::vector<PostRelief> heard;
  other.on<PostRelief>([&](const radio::Envelope& e, const PostRelief& m) {
    EXPECT_EQ(e.destination, radio::kNeighbours);
    heard.push_back(m);
  });
  w.dispatcher.add_jobs({job(7, 3.0, 3.0, dispatch::JobKind::guard)});
  w.run(20.0 + BrainConfig{}.relieve_announce_s);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  ASSERT_FALSE(heard.empty());
  EXPECT_EQ(heard[0].robot, 1U);
  EXPECT_EQ(heard[0].job, 7U);
  EXPECT_EQ(heard[0].post_m, (dispatch::Point2{3.0, 3.0}));
  // A few times over relieve_announce_s, then no more.
  const auto n = heard.size();
  EXPECT_GE(n, 2U);
  w.run(20.0);
  EXPECT_EQ(heard.size(), n);
}

TEST(RobotBrain, AGuardWhoseArrivalNobodyHeardReportsItInReachOnceAndGoesBack) {
  PostBeyondReach w;
  constexpr dispatch::JobId kPost = 7;
  w.dispatcher.add_jobs({job(kPost, 8.0, 4.0, dispatch::JobKind::guard)});
  ASSERT_TRUE(w.run_until([&] { return w.brain1->mode() == RobotBrain::Mode::kGuarding; }, 30.0));
  EXPECT_FALSE(w.dispatcher.guards().occupant(kPost).has_value());  // beyond reach: unheard
  const Eigen::Vector2d held = w.bot1.s.odometry_pose.position();
  // It leaves its post toward the start, still the post's guard ...
  const auto* guard = dynamic_cast<const GuardAct*>(w.brain1->act());
  ASSERT_NE(guard, nullptr);
  ASSERT_TRUE(w.run_until([&] { return guard->state() == GuardAct::Phase::kReporting; }, 30.0));
  EXPECT_EQ(w.brain1->mode(), RobotBrain::Mode::kGuarding);
  // ... in reach the dispatcher learns it holds the post, beyond reach ...
  ASSERT_TRUE(w.run_until([&] { return w.dispatcher.guards().occupant(kPost) == 1U; }, 60.0));
  EXPECT_LT(w.bot1.s.odometry_pose.x_m, 5.0);
  EXPECT_EQ(w.dispatcher.jobs().state(kPost), dispatch::JobState::done);
  // ... and it goes back to where it stood, and stays.
  ASSERT_TRUE(w.run_until([&] { return guard->state() == GuardAct::Phase::kOnPost; }, 60.0));
  EXPECT_LT((w.bot1.s.odometry_pose.position() - held).norm(), 1.0);
  w.run(100.0);  // silent there far longer than guard_silent_after_s
  EXPECT_EQ(guard->state(), GuardAct::Phase::kOnPost);
  EXPECT_EQ(guard->report_trips(), 1);
  EXPECT_EQ(w.dispatcher.stats().replacements_created, 0U);
  EXPECT_EQ(w.dispatcher.guards().occupant(kPost), 1U);
  EXPECT_NE(w.brain2->mode(), RobotBrain::Mode::kGuarding);  // nobody was sent after it
}

TEST(RobotBrain, AGuardOnItsPostToldItWasSilentOrSlowStays) {
  // The dispatcher decided before it heard of the arrival; only news that the post is
  // another's (done by another, a reminder) sends the guard off.
  World w;
  w.dispatcher.add_jobs({job(7, 3.0, 3.0, dispatch::JobKind::guard)});
  w.run(20.0);
  ASSERT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding);
  for (const auto reason : {dispatch::RevokeReason::silent, dispatch::RevokeReason::taken_over}) {
    w.disp_radio.send(1, JobRevokedMsg({1, 7, reason}));
    w.bus.pump();
    EXPECT_EQ(w.brain->mode(), RobotBrain::Mode::kGuarding) << dispatch::to_string(reason);
  }
  w.disp_radio.send(1, JobRevokedMsg({1, 7, dispatch::RevokeReason::done_by_other}));
  w.bus.pump();
  EXPECT_NE(w.brain->mode(), RobotBrain::Mode::kGuarding);
}

TEST(MakeWay, TheSpotOffAWayThroughADoorIsClearOfItInSightAndNear) {
  const PathPlanner planner{inflate_obstacles(test::room(true), 0.2)};
  const MakeWayParams params;
  // The asker's way through the door of the wall at x = 5 m; the idle robot stands in it.
  const Eigen::Vector2d here{4.3, 3.0};
  const auto path = planner.plan({1.5, 3.0}, {8.5, 3.0});
  ASSERT_TRUE(path.has_value());
  const auto way_points = way_ahead(&path->cells_m, {1.5, 3.0}, params);
  ASSERT_GE(way_points.size(), 5U);
  EXPECT_LT(distance_to_way(here, way_points), params.clearance_m);
  const auto spot = spot_off_way(planner, here, way_points, params);
  ASSERT_TRUE(spot.has_value());
  EXPECT_GE(distance_to_way(*spot, way_points), params.clearance_m);
  EXPECT_LE((*spot - here).norm(), params.max_move_m + 1e-9);
  EXPECT_TRUE(planner.grid().is_free(planner.grid().cell_at(*spot)));
  EXPECT_TRUE(planner.line_of_sight(*planner.free_cell_near(here), planner.grid().cell_at(*spot)));
  // Boxed in: a way that fills every spot within reach leaves none.
  MakeWayParams wide = params;
  wide.clearance_m = 20.0;
  EXPECT_FALSE(spot_off_way(planner, here, way_points, wide).has_value());
}

TEST(MakeWay, DistanceToWayIsToTheNearestSegment) {
  const std::vector<Eigen::Vector2d> way{{0, 0}, {4, 0}, {4, 4}};
  EXPECT_DOUBLE_EQ(distance_to_way({2, 1}, way), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_way({5, 2}, way), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_way({-3, 4}, way), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_way({1, 1}, {{1, 2}}), 1.0);
}

}  // namespace
}  // namespace centibots::robot
