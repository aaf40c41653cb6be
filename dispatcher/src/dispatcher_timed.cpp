// Dispatcher: auction rounds, and the work driven by time (round deadlines, re-queue of the
// jobs of silent robots, replacement of guards).
#include <algorithm>
#include <cmath>
#include <limits>

#include "centibots/dispatch/dispatcher.hpp"
#include "centibots/dispatch/post_assignment.hpp"

namespace centibots::dispatch {

void Dispatcher::on_query(const OpenJobsQuery& m, double now_s, Out& out) {
  if (config_.mode != DispatchMode::auction) {
    out.emplace_back(NoJob{m.robot, NoJobReason::wrong_mode});
    return;
  }
  robots_.heard(m.robot, now_s).client = true;
  if (config_.protect.enabled) roster_.left_post(m.robot);  // as on_request: a guard never asks
  if (resend_held(m.robot, out)) return;
  auto open = offerable(m.robot, now_s);
  if (open.empty()) {
    out.emplace_back(NoJob{m.robot, NoJobReason::queue_empty});
    return;
  }
  if (!round_) {
    round_.emplace(++last_round_, now_s, now_s + config_.auction.timeout_s);
    ++stats_.rounds_opened;
  }
  round_->add_bidder(m.robot);
  OpenJobsOffer offer;
  offer.robot = m.robot;
  offer.round = round_->id();
  offer.closes_at_s = round_->closes_at_s();
  offer.jobs = std::move(open);
  const PreferenceInput in = overheard_preference(m.robot, now_s);
  offer.home_jobs = in.home_jobs;
  offer.stealable = in.stealable;
  out.emplace_back(std::move(offer));
}

void Dispatcher::on_bid(const Bid& m, double now_s, Out& out) {
  robots_.heard(m.robot, now_s);
  auto reject = [&](BidRejectReason reason) {
    ++stats_.bids_rejected;
    if (reason == BidRejectReason::round_closed) ++stats_.late_bids;
    out.emplace_back(BidRejected{m.robot, m.round, reason});
  };
  // A deadline that passed before this bid arrived closes the round first: the bid is late
  // even if tick() has not run yet.
  if (round_ && round_->expired(now_s)) close_round(true, out);
  if (!round_ || m.round != round_->id()) {
    const bool past = m.round >= 1 && m.round <= last_round_;
    return reject(past ? BidRejectReason::round_closed : BidRejectReason::unknown_round);
  }
  switch (round_->add_bid(m)) {
    case BidOutcome::not_a_bidder:
      return reject(BidRejectReason::not_a_bidder);
    case BidOutcome::duplicate:
      return reject(BidRejectReason::duplicate_bid);
    case BidOutcome::accepted:
      break;
  }
  if (round_->all_answered()) close_round(false, out);
}

void Dispatcher::close_round(bool timed_out, Out& out) {
  if (!round_) return;
  ++(timed_out ? stats_.rounds_closed_timeout : stats_.rounds_closed_all_answered);
  const auto allocations = round_->allocate([this](JobId id) { return book_.is_open(id); });
  round_.reset();
  for (const auto& a : allocations) {
    if (resend_held(a.robot, out)) continue;  // it claimed a job while the round was open
    if (a.job) {
      assign(a.robot, *a.job, out);
    } else {
      const bool empty = book_.count(JobState::open) == 0;
      out.emplace_back(
          NoJob{a.robot, empty ? NoJobReason::queue_empty : NoJobReason::bids_exhausted});
    }
  }
}

std::vector<Outgoing> Dispatcher::tick(double now_s) {
  Out out;
  if (round_ && round_->expired(now_s)) close_round(true, out);
  if (rebuild_pending_ && now_s - plan_built_at_s_ >= config_.partition.rebuild_interval_s) {
    ensure_partition(now_s);
  }
  requeue_silent(now_s, out);
  if (config_.protect.enabled) replace_guards(now_s, out);
  return out;
}

void Dispatcher::requeue_silent(double now_s, Out& out) {
  // Paper 4.2: "put jobs back in the queue if a robot is not heard from for an extended
  // period of time". The revocation is sent in case the robot is alive but unheard.
  for (const auto& [id, r] : robots_.all()) {
    // silence_allowed_s is never below requeue_after_s: most robots are decided without it
    // (it walks the book for the robot's jobs: 5 % of the 100-robot twin's run, every tick).
    const double silent_s = now_s - r.last_heard_s;
    if (r.lost || silent_s <= config_.requeue_after_s || silent_s <= silence_allowed_s(id, r)) continue;
    for (JobId job : book_.held_by(id)) {
      if (book_.reopen(job)) {
        ++stats_.requeued_jobs;
        requeued_silent_s_[job] = now_s;
        out.emplace_back(JobRevoked{id, job, RevokeReason::silent});
      }
    }
    plan_.release(id);
    if (RobotRecord* rec = robots_.find(id)) rec->lost = true;
  }
}

double Dispatcher::silence_allowed_s(RobotId robot, const RobotRecord& r) const {
  // Protect stage (ours): a robot sent to a post beyond the base's radio reach is silent
  // from where it left reach until it is back in reach to report its arrival (the robots
  // that relayed during the search are on posts of their own by then; RobotBrain::
  // report_arrival), at worst the drive there and on to the base. Re-queued after
  // requeue_after_s alone, its post went to a second robot who drove out for nothing (the
  // twin, 20 robots: 1 or 2 such posts in 3 of 6 seeds; the first robot's report came back
  // while the second was still on its way).
  double allowed_s = config_.requeue_after_s;
  if (!config_.protect.enabled || !r.has_position || config_.partition.speed_mps <= 0.0) return allowed_s;
  for (JobId id : book_.held_by(robot)) {
    const Job* job = book_.find(id);
    if (job == nullptr || !is_post_job(job->kind)) continue;
    const double drive_m = cost_->to_job_m(r.position_m, *job) + cost_->to_job_m(config_.start_m, *job);
    if (std::isfinite(drive_m)) allowed_s = std::max(allowed_s, config_.requeue_after_s + drive_m / config_.partition.speed_mps);
  }
  return allowed_s;
}

bool Dispatcher::fit_for_a_post(RobotId robot, const RobotRecord& r) const {
  return !r.lost && r.has_position && r.battery >= config_.protect.replace_below_battery &&
         !roster_.is_guarding(robot) && book_.held_by(robot).empty();
}

void Dispatcher::replace_guards(double now_s, Out& out) {
  GuardQueueState queue;
  queue.under_way = [this](JobId id) {
    const auto st = book_.state(id);
    return st == JobState::open || st == JobState::assigned;
  };
  for (const Job& j : book_.open_jobs()) queue.guard_posts_open = queue.guard_posts_open || j.kind == JobKind::guard;
  for (const Job& j : roster_.needs_replacement(robots_, now_s, queue)) {
    if (book_.add(j)) ++stats_.replacements_created;
  }
  // Each open replace job goes at once to the closest idle robot that is fit for the post.
  for (const Job& j : book_.open_jobs()) {
    if (j.kind != JobKind::replace) continue;
    std::optional<RobotId> best;
    double best_c = std::numeric_limits<double>::infinity();
    for (const auto& [id, r] : robots_.all()) {
      const bool fit = fit_for_a_post(id, r) && r.task_status == TaskStatus::idle &&
                       now_s - r.last_heard_s <= config_.protect.guard_silent_after_s && j.replaces != id;
      if (!fit) continue;
      const double c = cost_->to_job_m(r.position_m, j);
      if (c < best_c) {
        best_c = c;
        best = id;
      }
    }
    if (best) assign(*best, j.id, out);
  }
  plan_guard_posts(now_s, std::nullopt, out);
}

void Dispatcher::plan_guard_posts(double now_s, std::optional<RobotId> asking, Out& out) {
  // The open guard posts go at once to the free robots, all planned together (ours,
  // post_assignment.hpp): one request at a time, the first robots to ask took the posts the
  // others were nearest to. Only robots that asked us for work count (a status overheard
  // from another team's robot is no offer to work), and not for a post they just gave back.
  // While other work is open (the protect stage started before the search was over), the
  // strategy ranks the posts with it, request by request, as before. In every mode, as replace
  // jobs are: an auction round would also hand the posts out one bidder at a time.
  std::vector<Job> posts;
  for (const Job& j : book_.open_jobs()) {
    if (!is_post_job(j.kind)) return;
    if (j.kind == JobKind::guard) posts.push_back(j);
  }
  if (posts.empty()) return;
  std::vector<FreeRobot> free;
  for (const auto& [id, r] : robots_.all()) {
    const bool idle = r.task_status == TaskStatus::idle || id == asking;
    const bool fit = fit_for_a_post(id, r) && r.client && idle &&
                     now_s - r.last_heard_s <= config_.protect.plan_heard_within_s;
    if (fit) free.push_back({id, r.position_m});
  }
  const auto gave_up = [&](RobotId robot, JobId job) { return gave_up_recently(robot, job, now_s); };
  for (const auto& [robot, post] : plan_posts(posts, free, *cost_, gave_up)) assign(robot, post, out);
}

}  // namespace centibots::dispatch
