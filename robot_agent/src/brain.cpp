#include "centibots/robot/brain.hpp"

#include <algorithm>
#include <cmath>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/dispatch/strategy.hpp"

namespace centibots::robot {
using dispatch::Job;
using dispatch::JobKind;

RobotBrain::RobotBrain(BrainConfig config, const PathPlanner& planner,
                       std::shared_ptr<const dispatch::TravelCost> cost, Drive& drive,
                       const Body& body, radio::Radio& radio)
    : config_(std::move(config)), planner_(planner), cost_(std::move(cost)), drive_(drive),
      body_(body), radio_(radio),
      chooser_(config_.teams, config_.preferred_team, config_.chooser) {
  register_handlers();
}

std::string_view RobotBrain::mode_name() const {
  switch (mode_) {
    case Mode::kIdle: return "idle";
    case Mode::kWaiting: return "waiting";
    case Mode::kWorking: return "working";
    case Mode::kGuarding: return "guarding";
    case Mode::kReturning: return "returning";
    case Mode::kHeadingHome: return "heading-home";
    case Mode::kCarryingOoi: return "carrying-ooi";
    case Mode::kHome: return "home";
  }
  return "?";
}

dispatch::TeamId RobotBrain::team_of(const radio::Envelope& e) {
  return static_cast<dispatch::TeamId>(e.source - radio::kDispatcherBase);
}
dispatch::Point2 RobotBrain::position() const {
  return {state_.odometry_pose.x_m, state_.odometry_pose.y_m};
}
bool RobotBrain::heard_recently() const {
  return now_s_ - last_heard_s_ < config_.connectivity_wait_s;
}
bool RobotBrain::should_head_back() const {
  // On a link post: out of reach for now, the chain toward the base is still forming. First:
  // a robot that worked its region out of reach reaches its post about when the 2-minute wait
  // below runs out, counted from when it left the base's reach; leaving the post then broke
  // the chain it was sent to complete (20-robot twin, seed 12: 152.4 s, the field done at 134.4).
  if (link_post_ && now_s_ < link_post_until_s_) return false;
  if (!heard_recently()) return true;  // paper 4.2: the 2-minute wait is over
  // Finished work nobody has heard of is worth nothing until it is reported.
  if (config_.report_carry_after_s > 0.0 && !unconfirmed_done_.empty() &&
      now_s_ - last_heard_s_ >= config_.report_carry_after_s)
    return true;
  // An idle robot out of reach is no link for anyone: back into reach, it is one.
  return config_.link_regain_after_s > 0.0 && now_s_ - last_heard_s_ >= config_.link_regain_after_s;
}

void RobotBrain::heard_from(const radio::Envelope& e) {
  last_heard_s_ = now_s_;
  const auto team = team_of(e);
  // The answer confirms what we sent it just before (sent in an earlier step: what we send
  // in this one has not arrived yet). A completion sent long before, out of range, may have
  // been lost although we hear the dispatcher now: send it again while it is in reach.
  std::erase_if(unconfirmed_done_, [&](const PendingDone& p) {
    return p.job.team == team && p.sent_s < now_s_ && now_s_ - p.sent_s <= config_.done_confirm_window_s;
  });
  for (auto& p : unconfirmed_done_) {
    if (p.job.team == team && now_s_ - p.sent_s > config_.done_confirm_window_s) send_done(p);
  }
  std::erase_if(carried_news_, [&](const PendingNews& p) {
    return p.team == team && p.sent_s < now_s_ && now_s_ - p.sent_s <= config_.done_confirm_window_s;
  });
  for (auto& p : carried_news_) {
    if (p.team == team && now_s_ - p.sent_s > config_.done_confirm_window_s) send_news(p);
  }
}

void RobotBrain::send_done(PendingDone& p) {
  // A send the radio refused (no route out of range) does not count as sent.
  const int to = radio::kDispatcherBase + static_cast<int>(p.job.team);
  if (radio_.send(to, JobDoneMsg({config_.robot, p.job.id})) == radio::SendResult::kSent) p.sent_s = now_s_;
}

void RobotBrain::send_news(PendingNews& p) {
  const int to = radio::kDispatcherBase + static_cast<int>(p.team);
  if (radio_.send(to, PostHandoverMsg(p.news)) == radio::SendResult::kSent) p.sent_s = now_s_;
}

void RobotBrain::register_handlers() {
  radio_.on<JobAssignmentMsg>([this](const radio::Envelope& e, const JobAssignmentMsg& m) {
    heard_from(e);
    if (done_.count(m.job.id) != 0) {
      // Our JobDone was lost: the dispatcher re-sent the job. Report again, ask again.
      radio_.send(e.source, JobDoneMsg({m.robot, m.job.id}));
      send_request(team_of(e));
      return;
    }
    // The post to stand on after the tour (garbage: none).
    std::optional<Eigen::Vector2d> post;
    if (m.link_post_m && std::isfinite(m.link_post_m->x_m) && std::isfinite(m.link_post_m->y_m))
      post = Eigen::Vector2d(m.link_post_m->x_m, m.link_post_m->y_m);
    if (job_ && job_->id == m.job.id && mode_ == Mode::kWorking) {
      // The job we are on, again: the dispatcher's plan changed, take its next jobs.
      nearby_known_ = m.nearby_open;
      ahead_ = m.ahead;
      tour_post_ = post;
      return;
    }
    const bool can_work = state_.battery_level >= config_.battery_home_below &&
                          (mode_ == Mode::kHeadingHome || mode_ == Mode::kHome);
    if (mode_ != Mode::kWaiting && mode_ != Mode::kIdle && mode_ != Mode::kReturning && !can_work) {
      // Busy (another dispatcher's job, a post): give it back at once, or it stays booked to
      // us until its dispatcher reclaims it (a guard post pushed unasked, post_assignment.hpp).
      if (!job_ || job_->id != m.job.id) radio_.send(e.source, JobAbandonedMsg({config_.robot, m.job.id}));
      return;
    }
    chooser_.on_job(team_of(e), now_s_);
    nearby_known_ = m.nearby_open;
    ahead_ = m.ahead;
    tour_post_ = post;
    start_job(m.job);
  });
  radio_.on<NoJobMsg>([this](const radio::Envelope& e, const NoJobMsg& m) {
    heard_from(e);
    if (mode_ != Mode::kWaiting) return;
    if (m.reason == dispatch::NoJobReason::bids_exhausted) return send_request(team_of(e));
    if (const auto next = chooser_.on_no_jobs(team_of(e), now_s_)) return send_request(*next);
    mode_ = Mode::kIdle;
    next_request_s_ = now_s_ + config_.request_retry_s;
    // Nothing to do anywhere: clear the corridor (an idle robot in the middle of one blocks
    // the others) by parking against the nearest wall, and wait there, still asking. Not at
    // the start: a hundred robots crowding there jam the doors when the protect stage sends
    // them out again, and spread out they keep the radio network up and are near new jobs.
    // Not when back in reach after driving back as a link (keep_still_): parking may take
    // it out of reach again.
    if (act_ || keep_still_) return;
    if (const auto spot = parking_spot(planner_, state_.odometry_pose.position(), config_.acts)) {
      act_ = std::make_unique<GoTo>(planner_, *spot, config_.acts);
    }
  });
  radio_.on<OpenJobsOfferMsg>([this](const radio::Envelope& e, const OpenJobsOfferMsg& m) {
    heard_from(e);
    if (mode_ != Mode::kWaiting) return;
    dispatch::PreferenceInput in{position(), state_.battery_level, jobs_done_, m.home_jobs,
                                 m.stealable};
    dispatch::PreferenceParams params;
    params.strategy = config_.strategy;
    BidMsg bid;
    bid.robot = config_.robot;
    bid.round = m.round;
    for (const auto& r : dispatch::rank_jobs(in, m.jobs, params, *cost_)) bid.ranked.push_back(r.job);
    radio_.send(e.source, bid);
  });
  radio_.on<BidRejectedMsg>([this](const radio::Envelope& e, const BidRejectedMsg&) {
    heard_from(e);
    if (mode_ == Mode::kWaiting) mode_ = Mode::kIdle;
  });
  radio_.on<ClaimAcceptedMsg>(
      [this](const radio::Envelope& e, const ClaimAcceptedMsg&) { heard_from(e); });
  radio_.on<ClaimRejectedMsg>([this](const radio::Envelope& e, const ClaimRejectedMsg& m) {
    heard_from(e);
    std::erase_if(ahead_, [&](const Job& j) { return j.id == m.job; });
    if (job_ && job_->id == m.job && mode_ == Mode::kWorking) drop_job();
  });
  radio_.on<JobRevokedMsg>([this](const radio::Envelope& e, const JobRevokedMsg& m) {
    heard_from(e);
    // A guard on its post told it was silent or slow (re-queued, taken over by a closer robot)
    // is told so by a dispatcher that had not heard of its arrival (a post beyond reach): it
    // stays, and its report settles it (the job done by it, the other robot told: Dispatcher::
    // record_completion; its status alone does too, Dispatcher::on_status). Leaving, it
    // emptied the post it had just reported (the twin, 20 robots, seed 2: refilled 78 s later).
    const bool stale = m.reason == dispatch::RevokeReason::silent || m.reason == dispatch::RevokeReason::taken_over;
    if (mode_ == Mode::kGuarding && stale) return;
    if (job_ && job_->id == m.job && (mode_ == Mode::kWorking || mode_ == Mode::kGuarding)) {
      // A guard that leaves its post no longer claims it: its completion report would
      // tell the dispatcher it holds a post nobody holds.
      if (mode_ == Mode::kGuarding)
        std::erase_if(unconfirmed_done_, [&](const PendingDone& p) { return p.job.id == m.job; });
      drop_job();
    }
  });
  radio_.on<RelieveMsg>([this](const radio::Envelope& e, const RelieveMsg&) {
    heard_from(e);
    // replace(agent1, agent2) is complete: the relieved guard heads home (paper section 3).
    if (mode_ == Mode::kGuarding) go(Mode::kHeadingHome, config_.start_m);
  });
  radio_.on<MakeWay>([this](const radio::Envelope&, const MakeWay& m) { make_way(m); });
  radio_.on<PostRelief>([this](const radio::Envelope&, const PostRelief& m) { on_post_relief(m); });
  radio_.on<OoiAck>([this](const radio::Envelope&, const OoiAck&) {
    last_heard_s_ = now_s_;
    ooi_acked_ = true;
    if (mode_ == Mode::kCarryingOoi) {
      act_.reset();
      mode_ = Mode::kIdle;
    }
  });
}

void RobotBrain::send_request(dispatch::TeamId team) {
  const int to = radio::kDispatcherBase + static_cast<int>(team);
  for (auto& p : carried_news_) send_news(p);  // first: who holds our old post, then our work
  for (auto& p : unconfirmed_done_) send_done(p);
  mode_ = Mode::kWaiting;
  if (config_.mode == dispatch::DispatchMode::auction) {
    radio_.send(to, OpenJobsQueryMsg({config_.robot}));
    return;
  }
  dispatch::JobRequest r{config_.robot, position(), state_.battery_level, jobs_done_};
  radio_.send(to, JobRequestMsg(r));
}

void RobotBrain::ask_for_work() {
  if (now_s_ < next_request_s_) return;
  next_request_s_ = now_s_ + config_.request_retry_s;
  if (const auto team = chooser_.begin_request(now_s_)) send_request(*team);
}

void RobotBrain::take_tour_post() {
  link_post_ = *tour_post_;
  tour_post_.reset();
  link_post_until_s_ = now_s_ + config_.link_post_hold_s;
  keep_still_ = true;  // no parking away from it
  act_ = std::make_unique<GoTo>(planner_, *link_post_, config_.acts);
  if (event_log_)
    event_log_("tour done: to the link post at (" + std::to_string(std::lround(link_post_->x())) + ", " +
               std::to_string(std::lround(link_post_->y())) + ")");
}

void RobotBrain::start_job(const Job& job) {
  job_ = job;
  keep_still_ = false;
  link_post_.reset();
  const Eigen::Vector2d p(job.position_m.x_m, job.position_m.y_m);
  switch (job.kind) {
    case JobKind::search_for: {
      // A node this robot could neither reach nor see enough of before (a dead robot in the
      // only door): the second try asks for half the view, the third for straight sight of
      // the node only, and from the fourth a sweep within camera range of it is the best
      // there is (logged). Without this the job went round for good.
      ActParams params = config_.acts;
      const auto it = view_refusals_.find(job.id);
      const int refusals = it == view_refusals_.end() ? 0 : it->second;
      if (refusals >= 1) params.search_view_fraction /= 2.0;
      if (refusals >= 2) params.search_view_fraction = 0.0;
      if (refusals >= 3) {
        params.search_needs_sight = false;
        if (event_log_)
          event_log_("job " + std::to_string(job.id) + ": try " + std::to_string(refusals + 1) +
                     ", a sweep within camera range of the node will do");
      }
      act_ = std::make_unique<SearchForAct>(planner_, p, params);
      break;
    }
    case JobKind::guard: act_ = std::make_unique<GuardAct>(planner_, p, config_.acts); break;
    case JobKind::replace:
      act_ = std::make_unique<GuardAct>(planner_, p, config_.acts, job.replaces);
      break;
    case JobKind::video: act_ = std::make_unique<VideoAct>(0.0, config_.acts); break;
    case JobKind::track: act_ = std::make_unique<TrackAct>(job.node, config_.acts); break;
    case JobKind::search_room:
      act_ = std::make_unique<SearchRoomAct>(planner_, std::vector<Eigen::Vector2d>{p}, config_.acts);
      break;
  }
  mode_ = Mode::kWorking;
}

void RobotBrain::drop_job() {
  act_.reset();
  job_.reset();
  drive_.stop();
  mode_ = Mode::kIdle;
  next_request_s_ = now_s_;
}

void RobotBrain::finish_job(bool succeeded) {
  const Job job = *job_;
  const int to = radio::kDispatcherBase + static_cast<int>(job.team);
  if (!succeeded) {
    if (event_log_) {
      const auto p = position();
      const double d = std::hypot(p.x_m - job.position_m.x_m, p.y_m - job.position_m.y_m);
      event_log_("job " + std::to_string(job.id) + " given back " + std::to_string(std::lround(d)) +
                 " m from its node, at (" + std::to_string(std::lround(p.x_m)) + ", " +
                 std::to_string(std::lround(p.y_m)) + "): " +
                 std::string(act_ ? act_->failure() : std::string_view("no act")));
    }
    if (act_ && act_->refused_view())
      ++view_refusals_[job.id];
    radio_.send(to, JobAbandonedMsg({config_.robot, job.id}));
    drop_job();
    return;
  }
  if (job_done_hook_) job_done_hook_(job);
  done_.insert(job.id);
  unconfirmed_done_.push_back({job, -1.0e9});
  send_done(unconfirmed_done_.back());
  ++jobs_done_;
  if (dispatch::is_post_job(job.kind)) {
    mode_ = Mode::kGuarding;  // the act keeps holding the post
    on_post_since_s_ = now_s_;
    announce_until_s_ = now_s_ + config_.relieve_announce_s;
    announce_post();
    return;
  }
  drop_job();
  try_nearby();
}

bool RobotBrain::try_nearby() {
  const auto claim = [&](const Job& j) {
    radio_.send(radio::kDispatcherBase + static_cast<int>(j.team), JobClaimMsg({config_.robot, j.id}));
    std::erase_if(nearby_known_, [&](const Job& k) { return k.id == j.id; });
    std::erase_if(ahead_, [&](const Job& k) { return k.id == j.id; });
    start_job(j);
  };
  // First the next job of our region's planned tour (partition): no round trip, so out of
  // radio range the robot keeps working its region, in the order the dispatcher planned (the
  // closest job first would leave stragglers to drive back to). A claim the dispatcher
  // rejects drops the job.
  std::erase_if(ahead_, [&](const Job& j) { return done_.count(j.id) != 0; });
  if (!ahead_.empty()) {
    const Job next = ahead_.front();
    claim(next);
    return true;
  }
  // Nearby jobs (paper 4.2): take the closest known open job at once and claim it.
  std::vector<Job> open;
  for (const auto& j : nearby_known_)
    if (done_.count(j.id) == 0) open.push_back(j);
  nearby_known_ = open;
  if (const auto pick = dispatch::pick_nearby_job(position(), open, config_.nearby_radius_m, *cost_)) {
    for (const auto& j : open) {
      if (j.id != pick->job) continue;
      claim(j);
      return true;
    }
  }
  return false;
}

void RobotBrain::go(Mode mode, const Eigen::Vector2d& goal_m) {
  act_ = std::make_unique<GoTo>(planner_, goal_m, config_.acts);
  link_post_.reset();
  tour_post_.reset();
  job_.reset();
  mode_ = mode;
  if (mode == Mode::kReturning) returning_since_s_ = now_s_;
}

void RobotBrain::send_status() {
  using dispatch::TaskStatus;
  dispatch::RobotStatus s{config_.robot, position(), state_.battery_level, TaskStatus::idle, {}};
  if (job_) s.current_job = job_->id;
  switch (mode_) {
    case Mode::kWorking:
      s.task_status = act_ && act_->phase() == "travelling" ? TaskStatus::travelling : TaskStatus::working;
      break;
    case Mode::kGuarding: s.task_status = TaskStatus::working; break;
    case Mode::kReturning:
    case Mode::kHeadingHome:
    case Mode::kCarryingOoi: s.task_status = TaskStatus::returning; break;
    default: break;
  }
  radio_.send(radio::kAllBaseServices, RobotStatusMsg(s));
}

void RobotBrain::report_ooi() {
  if (now_s_ < next_ooi_s_) return;
  next_ooi_s_ = now_s_ + config_.ooi_retry_s;
  OoiReport r{config_.robot, {ooi_m_->x(), ooi_m_->y()}, ooi_seen_s_};
  radio_.send(radio::kCommanderAddress, r);
  // No answer for a while: no route to the command center. Carry the news toward it once the
  // work at hand is done (idle or asking): a robot out of radio range works on through its
  // region's tour (JobAssignment::ahead), and a tour dropped there waits for a robot to drive
  // all the way back out for it, the mission's longest tail (issue 5's bench: +30 to +60 s).
  // The protect stage needs the news only when the search is complete (the commander's
  // protect_after_search), and by then this robot heads back to report its completions anyway
  // (report_carry_after_s). A robot already returning, heading home or guarding goes on.
  if (now_s_ - ooi_seen_s_ > config_.ooi_carry_after_s &&
      (mode_ == Mode::kIdle || mode_ == Mode::kWaiting))
    go(Mode::kCarryingOoi, config_.start_m);
}

void RobotBrain::step(double now_s) {
  if (now_s_ == 0.0 && last_heard_s_ == 0.0) last_heard_s_ = now_s;
  now_s_ = now_s;
  state_ = body_.state();
  sightings_ = body_.camera();
  for (const auto& s : sightings_) {
    if (s.is_ooi && !ooi_m_) {
      ooi_m_ = s.position_m;
      ooi_seen_s_ = now_s;
    }
  }
  if (now_s >= next_status_s_) {
    next_status_s_ = now_s + config_.status_period_s;
    send_status();
  }
  if (ooi_m_ && !ooi_acked_) report_ooi();
  // A guard never asks again, so its lost JobDone (no route yet: the backbone is still
  // forming) would never be repeated: re-send unconfirmed completions periodically.
  if ((!unconfirmed_done_.empty() || !carried_news_.empty()) && now_s >= next_done_resend_s_) {
    next_done_resend_s_ = now_s + config_.request_retry_s;
    for (auto& p : carried_news_) send_news(p);
    for (auto& p : unconfirmed_done_) send_done(p);
  }
  // Low battery: give the job back and head home; a guard waits for its replacement.
  if (state_.battery_level < config_.battery_home_below &&
      (mode_ == Mode::kIdle || mode_ == Mode::kWaiting || mode_ == Mode::kWorking)) {
    if (job_) finish_job(false);
    go(Mode::kHeadingHome, config_.start_m);
  }
  if (state_.bumped && act_ && now_s >= next_make_way_s_ &&
      (mode_ == Mode::kWorking || mode_ == Mode::kReturning || mode_ == Mode::kHeadingHome ||
       mode_ == Mode::kCarryingOoi))
    ask_way();
  const ActInput in{now_s, state_, sightings_};
  switch (mode_) {
    case Mode::kIdle:
      if (tour_post_) take_tour_post();
      step_aside(in);
      ask_for_work();
      if (should_head_back()) go(Mode::kReturning, config_.start_m);
      break;
    case Mode::kWaiting:
      if (const auto next = chooser_.poll(now_s)) send_request(*next);
      else if (!chooser_.pending()) mode_ = Mode::kIdle;
      if (should_head_back()) go(Mode::kReturning, config_.start_m);
      break;
    case Mode::kWorking: {
      const auto st = act_->step(in, drive_);
      if (st != ActStatus::kRunning) finish_job(st == ActStatus::kSucceeded);
      break;
    }
    case Mode::kGuarding:
      act_->step(in, drive_);
      if (now_s >= next_announce_s_ && now_s < announce_until_s_) announce_post();
      report_arrival();
      break;
    case Mode::kReturning:
      // Back toward the start while checking connectivity; nearby jobs meanwhile.
      if (last_heard_s_ > returning_since_s_) {
        drop_job();
        keep_still_ = config_.link_regain_after_s > 0.0;
        break;
      }
      if (try_nearby()) break;
      if (act_ && act_->step(in, drive_) != ActStatus::kRunning) act_.reset();
      if (now_s >= next_request_s_) {
        next_request_s_ = now_s + config_.request_retry_s;
        // With every dispatcher in the chooser's back-off (asked out of reach, unanswered),
        // ask the preferred one anyway: being heard is what the robot drives back for, and
        // waiting out the back-off (retry_unreachable_after_s) takes it that much farther in.
        const auto team = chooser_.begin_request(now_s);
        send_request(team ? *team : chooser_.preferred());
        mode_ = Mode::kReturning;
      }
      break;
    case Mode::kHeadingHome:
    case Mode::kCarryingOoi:
      if (mode_ == Mode::kHeadingHome && state_.battery_level >= config_.battery_home_below &&
          now_s >= next_request_s_) {
        next_request_s_ = now_s + 5.0 * config_.request_retry_s;
        if (const auto team = chooser_.begin_request(now_s)) {
          send_request(*team);
          mode_ = Mode::kHeadingHome;
        }
      }
      if (act_ && act_->step(in, drive_) != ActStatus::kRunning) {
        act_.reset();
        mode_ = mode_ == Mode::kCarryingOoi ? Mode::kIdle : Mode::kHome;
      }
      break;
    case Mode::kHome:
      step_aside(in);
      if (state_.battery_level >= config_.battery_home_below) ask_for_work();
      break;
  }
}

void RobotBrain::report_arrival() {
  // A guard whose arrival no dispatcher confirmed (its post beyond the base's radio reach, the
  // robots that relayed its way out gone to posts of their own) is known to nobody there: the
  // dispatcher takes its silence for absence, re-queues its job and sends another robot, who
  // relieves it on the spot, and only then does the news come back (the twin, 20 robots, seed
  // 5: all 16 posts held 17 s into the protect stage, known 170 s into it). It carries the news
  // itself, once: toward the start until a dispatcher answers (at the start, unanswered for as
  // long again, the dispatcher is not there either), then back to its post. Its own
  // hand-over news (from itself to itself) tells the dispatcher the post lies beyond reach, so
  // its silence there from now on says nothing (GuardRoster::handed_over).
  auto* guard = dynamic_cast<GuardAct*>(act_.get());
  if (guard == nullptr || !job_ || config_.report_carry_after_s <= 0.0) return;
  const bool unconfirmed = std::any_of(unconfirmed_done_.begin(), unconfirmed_done_.end(),
                                       [&](const PendingDone& p) { return p.job.id == job_->id; });
  if (guard->state() == GuardAct::Phase::kReporting) {
    const auto ended_s = guard->report_drive_ended_s();
    if (!unconfirmed || (ended_s && now_s_ - *ended_s >= config_.report_carry_after_s)) guard->back_to_post();
    return;
  }
  if (!unconfirmed || guard->report_trips() > 0) return;
  if (now_s_ - on_post_since_s_ < config_.report_carry_after_s ||
      now_s_ - last_heard_s_ < config_.report_carry_after_s)
    return;
  if (!guard->leave_to_report(config_.start_m)) return;
  if (event_log_) event_log_("arrival at the post of job " + std::to_string(job_->id) + " unheard: reporting it");
  carried_news_.push_back({{config_.robot, config_.robot, job_->id, now_s_}, job_->team, -1.0e9});
}

void RobotBrain::announce_post() {
  next_announce_s_ = now_s_ + config_.request_retry_s;
  PostRelief m{config_.robot, job_->id, job_->team, job_->position_m, on_post_since_s_, job_->replaces};
  radio_.send(radio::kNeighbours, m);  // the guard we relieve is next to us
}

void RobotBrain::on_post_relief(const PostRelief& m) {
  // The holder is alive as long as it keeps announcing: news we carry of it stays fresh.
  for (auto& p : carried_news_)
    if (p.news.holder == m.robot && p.news.job == m.job) p.news.seen_at_s = std::max(p.news.seen_at_s, now_s_);
  if (mode_ != Mode::kGuarding || !job_ || m.robot == config_.robot || m.team != job_->team) return;
  // The same post: a replace job copies its guard job's position exactly.
  constexpr double kSamePostM = 0.01;
  if (std::hypot(m.post_m.x_m - job_->position_m.x_m, m.post_m.y_m - job_->position_m.y_m) > kSamePostM) return;
  // replace(agent1, agent2) (paper section 3): the one that came last holds the post (it was
  // sent to, as a replacement or for a guard job re-queued while we were out of reach), the
  // one that came first leaves. Ties go by id, so exactly one of two stays.
  const bool first = on_post_since_s_ < m.on_post_since_s ||
                     (on_post_since_s_ == m.on_post_since_s && config_.robot < m.robot);
  if (!first) return;
  if (event_log_)
    event_log_("relieved at the post of job " + std::to_string(job_->id) + " by robot " + std::to_string(m.robot) +
               " (job " + std::to_string(m.job) + "); carrying the news back");
  // The news says the post is held (by the holder): our own report of reaching it is stale.
  std::erase_if(unconfirmed_done_, [&](const PendingDone& p) { return p.job.id == job_->id; });
  carried_news_.push_back({{config_.robot, m.robot, m.job, now_s_}, job_->team, -1.0e9});
  send_news(carried_news_.back());  // the base may be in reach after all
  // The lists that came with our guard job are long stale (the posts around were taken since):
  // going back we take only what a dispatcher gives us.
  nearby_known_.clear();
  ahead_.clear();
  drive_.stop();
  // Back toward the start while checking connectivity, like a robot that lost it (paper 4.2);
  // home if the battery is low (we may have been replaced for it).
  go(state_.battery_level < config_.battery_home_below ? Mode::kHeadingHome : Mode::kReturning, config_.start_m);
}

void RobotBrain::step_aside(const ActInput& in) {
  if (act_ && act_->step(in, drive_) != ActStatus::kRunning) {
    act_.reset();
    drive_.stop();
  }
}

void RobotBrain::ask_way() {
  const auto* path = act_->planned_path();
  if (config_.make_way.clearance_m <= 0.0 || path == nullptr) return;
  next_make_way_s_ = now_s_ + config_.make_way.ask_period_s;
  MakeWay m;
  m.robot = config_.robot;
  for (const auto& p : way_ahead(path, state_.odometry_pose.position(), config_.make_way))
    m.way_m.push_back({p.x(), p.y()});
  radio_.send(radio::kNeighbours, m);  // the robots in the way are next to us
}

void RobotBrain::make_way(const MakeWay& m) {
  // A robot with nothing to do moves (idle, asking for work, or home), and so does a guard,
  // within reach of its post; a worker has its own way to go.
  const bool free_to_move = mode_ == Mode::kIdle || mode_ == Mode::kWaiting || mode_ == Mode::kHome;
  const bool guarding = mode_ == Mode::kGuarding && act_ && job_;
  if (config_.make_way.clearance_m <= 0.0 || !(free_to_move || guarding)) return;
  if (m.robot == config_.robot || m.way_m.empty() || m.way_m.size() > config_.make_way.max_points) return;
  std::vector<Eigen::Vector2d> way;
  for (const auto& p : m.way_m) {
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return;  // garbage: ignored
    way.emplace_back(p.x_m, p.y_m);
  }
  const Eigen::Vector2d here = state_.odometry_pose.position();
  if (distance_to_way(here, way) >= config_.make_way.clearance_m) return;  // not in its way
  if (guarding) {
    guard_make_way(here, way, m.robot);
    return;
  }
  if (const auto spot = spot_off_way(planner_, here, way, config_.make_way)) {
    act_ = std::make_unique<GoTo>(planner_, *spot, config_.acts);
    if (event_log_) event_log_("making way for robot " + std::to_string(m.robot));
  }
}

void RobotBrain::guard_make_way(const Eigen::Vector2d& here, const std::vector<Eigen::Vector2d>& way,
                                std::uint32_t asker) {
  // A guard parked against the wall beside a door blocks the door (the wall side of its post
  // may be the door's jamb): in the twin's 100-robot protect stage (seed 7) one such guard
  // kept a post behind the door empty from 275 s to 495 s, four robots in turn jammed against
  // it. It moves off the way as an idle robot does, but no farther from its post than a guard
  // stands anyway (ActParams::near_enough_m + guard_park_shift_m), and keeps guarding there.
  MakeWayParams p = config_.make_way;
  p.max_move_m = std::min(p.max_move_m, config_.acts.guard_park_shift_m + p.clearance_m);
  const auto spot = spot_off_way(planner_, here, way, p);
  if (!spot) return;
  const Eigen::Vector2d post(job_->position_m.x_m, job_->position_m.y_m);
  if ((*spot - post).norm() > config_.acts.near_enough_m + config_.acts.guard_park_shift_m) return;
  if (act_->hold_at(*spot) && event_log_) event_log_("guard making way for robot " + std::to_string(asker));
}

}  // namespace centibots::robot
