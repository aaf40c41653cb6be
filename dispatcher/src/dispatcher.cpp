// Dispatcher: construction, managed mode, completions, claims, statuses.
// Auction rounds and timed work (re-queue, guard replacement) are in dispatcher_timed.cpp.
#include "centibots/dispatch/dispatcher.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace centibots::dispatch {

Dispatcher::Dispatcher(DispatcherConfig config, std::shared_ptr<const TravelCost> cost)
    : config_(std::move(config)), cost_(std::move(cost)), roster_(config_.team, config_.protect) {
  if (!cost_) cost_ = std::make_shared<EuclideanTravelCost>();
}

std::size_t Dispatcher::add_jobs(const std::vector<Job>& jobs) {
  std::size_t added = 0;
  for (Job j : jobs) {
    j.team = config_.team;
    if (!book_.add(j)) continue;
    ++added;
    if (plan_.built()) plan_.add_job(j, *cost_);
  }
  return added;
}

std::vector<Outgoing> Dispatcher::handle(const Incoming& message, double now_s) {
  Out out;
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, RobotStatus>)
          on_status(m, now_s, out);
        else if constexpr (std::is_same_v<T, JobRequest>)
          on_request(m, now_s, out);
        else if constexpr (std::is_same_v<T, OpenJobsQuery>)
          on_query(m, now_s, out);
        else if constexpr (std::is_same_v<T, Bid>)
          on_bid(m, now_s, out);
        else if constexpr (std::is_same_v<T, JobDone>)
          on_done(m, now_s, out);
        else if constexpr (std::is_same_v<T, JobClaim>)
          on_claim(m, now_s, out);
        else if constexpr (std::is_same_v<T, JobAbandoned>)
          on_abandoned(m, now_s, out);
        else if constexpr (std::is_same_v<T, PostHandover>)
          on_handover(m, now_s, out);
      },
      message);
  return out;
}

std::vector<Job> Dispatcher::release_unfinished() {
  round_.reset();
  return book_.release_unfinished();
}

std::optional<RoundId> Dispatcher::open_round() const {
  if (!round_) return std::nullopt;
  return round_->id();
}

bool Dispatcher::finished() const {
  return book_.count(JobState::open) == 0 && book_.count(JobState::assigned) == 0;
}

PreferenceParams Dispatcher::params() const {
  PreferenceParams p;
  p.strategy = config_.strategy;
  p.full_charge_range_m = config_.full_charge_range_m;
  if (config_.auction.max_bid_jobs) {
    p.max_ranked = static_cast<std::size_t>(*config_.auction.max_bid_jobs);
  }
  return p;
}

void Dispatcher::ensure_partition(double now_s) {
  if (config_.strategy != StrategyKind::partition) return;
  if (plan_.built() && config_.partition.regions) return;
  // One region per robot that works for this dispatcher (the paper has no a priori number of
  // salesmen, 4.1): the robots the commander expects to prefer this team, or more when more
  // ask. Without an expectation, robots ask one after the other at the start, so the plan is
  // rebuilt while their number grows: at once when it grew by a quarter, otherwise at most
  // once per rebuild_interval_s. Each rebuild re-plans every region, and the first robots
  // are by then on their way to jobs of a plan for a few: an expectation saves both. Robots
  // beyond k share the region with the most open jobs per owner; regions nobody owns (an
  // expected robot that never asks) are free for all to steal (PartitionPlan::stealable).
  const std::size_t clients = std::max<std::size_t>(
      {std::size_t{1}, robots_.active_clients(now_s, config_.requeue_after_s), expected_robots_.value_or(0)});
  std::size_t k = clients;
  if (config_.partition.regions) k = static_cast<std::size_t>(*config_.partition.regions);
  if (plan_.built()) {
    const std::size_t have = plan_.regions_requested();
    const bool grew_a_lot = clients >= have + std::max<std::size_t>(1, have / 4);
    const bool grew_a_while =
        clients > have && now_s - plan_built_at_s_ >= config_.partition.rebuild_interval_s;
    if (!grew_a_lot && !grew_a_while) {
      // Grew a little, too soon: rebuild when the interval is over (tick), not at the next
      // request, which may come only when the robots are spread over the building.
      rebuild_pending_ = rebuild_pending_ || clients > have;
      return;
    }
  }
  // Every unfinished job: the held ones too (a robot on its way to one keeps it, and the
  // region around it is the one that suits that robot; a job left out of every region would
  // be nobody's and done last, by whoever passes).
  auto open = book_.open_jobs();
  if (open.empty()) {
    rebuild_pending_ = false;
    return;
  }
  for (const auto& [job, holder] : book_.assigned_jobs()) {
    if (job.kind != JobKind::replace) open.push_back(job);
  }
  PartitionParams pp;
  pp.max_iterations = static_cast<std::size_t>(config_.partition.max_iterations);
  pp.job_cost_m = config_.partition.job_cost_m;
  pp.kicks = static_cast<std::size_t>(config_.partition.kicks);
  pp.links = config_.partition.links;
  plan_.build(open, k, config_.start_m, *cost_, pp, [this](RobotId robot) { return whereabouts(robot); },
              config_.partition.links.by_radio ? link_model_.get() : nullptr);
  plan_built_at_s_ = now_s;
  rebuild_pending_ = false;
  for (const auto& [id, r] : robots_.all()) stale_ahead_.insert(id);
}

std::optional<Point2> Dispatcher::whereabouts(RobotId robot) const {
  if (const auto held = book_.held_by(robot); !held.empty()) {
    return book_.find(held.front())->position_m;  // where it will be when it asks again
  }
  const RobotRecord* r = robots_.find(robot);
  if (r == nullptr || !r->has_position) return std::nullopt;
  return r->position_m;
}

std::vector<JobId> Dispatcher::home_jobs(RobotId robot, double now_s) {
  if (config_.strategy != StrategyKind::partition) return {};
  ensure_partition(now_s);
  return plan_.home_jobs(
      robot, [this](JobId id) { return book_.is_open(id); }, *cost_);
}

PreferenceInput Dispatcher::overheard_preference(RobotId robot, double now_s) {
  PreferenceInput in;
  in.position_m = config_.start_m;
  if (const RobotRecord* r = robots_.find(robot)) {
    if (r->has_position) in.position_m = r->position_m;
    in.battery = r->battery;
    in.jobs_done = r->jobs_done;
  }
  in.home_jobs = home_jobs(robot, now_s);
  if (config_.strategy == StrategyKind::partition && plan_.built()) {
    in.stealable = plan_.stealable(robot, in.position_m, book_.open_jobs(), owners(now_s), *cost_,
                                   config_.partition.speed_mps * config_.requeue_after_s);
  }
  return in;
}

std::function<std::optional<PartitionPlan::OwnerState>(RobotId)> Dispatcher::owners(
    double now_s) const {
  // Owners are located where they are now (not at their target): an owner still stuck in
  // the crowd at the start must not keep its region from robots already nearby. A silent
  // owner (out of range) is where it was last heard, plus its silence's worth of work along
  // its tour (it carries its region's next jobs). A guard holds its post for good (protect
  // stage): it will work no other job of its region, so it owns none of them.
  return [this, now_s](RobotId other) -> std::optional<PartitionPlan::OwnerState> {
    if (roster_.is_guarding(other)) return std::nullopt;
    const RobotRecord* r = robots_.find(other);
    if (r == nullptr || !r->has_position) return std::nullopt;
    const double silent_s = std::max(0.0, now_s - r->last_heard_s);
    return PartitionPlan::OwnerState{r->position_m, config_.partition.speed_mps * silent_s};
  };
}

std::vector<Job> Dispatcher::nearby_of(const Job& job) const {
  if (!config_.nearby.enabled || config_.nearby.max_jobs <= 0) return {};
  std::vector<std::pair<double, Job>> near;
  // Partition: a nearby job of another region is its owner's, who works it in its tour
  // anyway (taking it as well would do it twice; the own region's next jobs ride along as
  // `ahead`). A region of a single job has no tour to keep: its job is anybody's nearby job
  // (paper 4.2), e.g. while its owner is still stuck in the crowd at the start.
  const bool partition = config_.strategy == StrategyKind::partition && plan_.built();
  const auto region = partition ? plan_.region_of(job.id) : std::nullopt;
  for (const Job& other : book_.open_jobs()) {
    if (other.id == job.id) continue;
    if (partition) {
      const auto theirs = plan_.region_of(other.id);
      if (theirs && theirs != region && plan_.clusters()[*theirs].jobs.size() > 1) continue;
    }
    const double c = cost_->between_jobs_m(job, other);
    if (std::isfinite(c) && c <= config_.nearby.radius_m) near.emplace_back(c, other);
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.id < b.second.id;
  });
  if (near.size() > static_cast<std::size_t>(config_.nearby.max_jobs)) {
    near.resize(static_cast<std::size_t>(config_.nearby.max_jobs));
  }
  std::vector<Job> jobs;
  for (auto& [c, j] : near) jobs.push_back(j);
  return jobs;
}

std::vector<Job> Dispatcher::ahead_of(RobotId robot, const Job& job) {
  const int limit = config_.partition.ahead_jobs;
  if (config_.strategy != StrategyKind::partition || limit <= 0 || !plan_.built()) return {};
  if (job.kind != JobKind::search_for) return {};
  auto region = plan_.home_jobs(
      robot, [this, &job](JobId id) { return id == job.id || book_.is_open(id); }, *cost_);
  // Continue the tour from the assigned job (a stolen job is not in it: from the start then).
  if (const auto at = std::find(region.begin(), region.end(), job.id); at != region.end()) {
    std::rotate(region.begin(), at, region.end());
  }
  std::vector<Job> ahead;
  for (JobId id : region) {
    if (id == job.id) continue;
    ahead.push_back(*book_.find(id));
    if (ahead.size() >= static_cast<std::size_t>(limit)) break;
  }
  return ahead;
}

void Dispatcher::assign(RobotId robot, JobId job, Out& out) {
  if (!book_.assign(job, robot)) return;
  ++stats_.assignments;
  const Job& j = *book_.find(job);
  out.emplace_back(JobAssignment{robot, j, nearby_of(j), ahead_of(robot, j), link_post_of(robot, j)});
}

bool Dispatcher::resend_held(RobotId robot, Out& out) {
  const auto held = book_.held_by(robot);
  if (held.empty()) return false;
  const Job& j = *book_.find(held.front());
  out.emplace_back(JobAssignment{robot, j, nearby_of(j), ahead_of(robot, j), link_post_of(robot, j)});
  return true;
}

namespace {
/// A robot this near its link post stands on it: it stops within its goal tolerance (0.3 m)
/// of the post as its odometry has it, and odometry drifts.
constexpr double kOnLinkPostM = 2.0;
}  // namespace

bool Dispatcher::on_link_post(RobotId robot) const {
  if (config_.strategy != StrategyKind::partition || !plan_.built()) return false;
  const auto post = plan_.link_post(robot);
  const RobotRecord* r = robots_.find(robot);
  if (!post || r == nullptr || !r->has_position || !book_.held_by(robot).empty()) return false;
  return euclidean_m(r->position_m, *post) <= kOnLinkPostM;
}

void Dispatcher::keep_link_post(RobotId robot, std::vector<Job>& candidates, double now_s) const {
  const double silent_after_s = config_.partition.link_holds_for_silent_owner_after_s;
  if (silent_after_s <= 0.0 || !on_link_post(robot)) return;
  const auto silent = [&](RobotId other) {
    const RobotRecord* r = robots_.find(other);
    return other != robot && r != nullptr && now_s - r->last_heard_s > silent_after_s;
  };
  std::erase_if(candidates, [&](const Job& j) {
    if (const auto it = requeued_silent_s_.find(j.id);
        it != requeued_silent_s_.end() && now_s - it->second < config_.requeue_after_s)
      return true;
    const auto region = plan_.region_of(j.id);
    if (!region) return false;
    const auto owners = plan_.owners_of(*region, /*with_released=*/true);
    return std::any_of(owners.begin(), owners.end(), silent);
  });
}

std::optional<Point2> Dispatcher::link_post_of(RobotId robot, const Job& job) const {
  // The plan is built and binds robots in the partition strategy only.
  if (job.kind != JobKind::search_for) return std::nullopt;
  return plan_.link_post(robot);
}

void Dispatcher::refresh_region(const RobotStatus& m, Out& out) {
  // The plan was rebuilt since this robot got its job and its region's next jobs (the first
  // requests come in a burst, each growing the plan). A robot whose job is where its
  // region's tour begins gets it again with the tour's next jobs; any other job goes back
  // (to its region's owner) and the robot starts its own tour: a job from an older plan,
  // kept, would have it drive to the middle of its tour first and back again.
  const auto held = book_.held_by(m.robot);
  if (held.empty()) return;
  const Job& job = *book_.find(held.front());
  if (job.kind != JobKind::search_for) return;
  const auto tour = plan_.home_jobs(
      m.robot, [this, &job](JobId id) { return id == job.id || book_.is_open(id); }, *cost_);
  if (tour.empty() || tour.front() == job.id || !book_.is_open(tour.front())) {
    resend_held(m.robot, out);
    return;
  }
  if (!book_.reopen(job.id)) return;
  ++stats_.reassigned_jobs;
  out.emplace_back(JobRevoked{m.robot, job.id, RevokeReason::replanned});
  // The job is open again: its region's owners may have got their next jobs without it.
  if (const auto c = plan_.region_of(job.id)) {
    for (RobotId owner : plan_.owners_of(*c)) {
      if (owner != m.robot) stale_ahead_.insert(owner);
    }
  }
  // Its tour's first job is what it would ask or bid for first: it gets it at once (in
  // auction mode too, without a round for one robot's own first choice).
  assign(m.robot, tour.front(), out);
}

void Dispatcher::reclaim_disowned(const RobotStatus& m, double now_s, Out& out) {
  for (JobId job : book_.held_by(m.robot)) {
    if (m.current_job == job) {
      disowned_since_s_.erase(job);
      continue;
    }
    // The status may predate the assignment still in flight: only a lasting omission counts,
    // timed per holder (an earlier holder's omission says nothing about this one).
    auto [it, fresh] = disowned_since_s_.try_emplace(job, m.robot, now_s);
    if (!fresh && it->second.first != m.robot) it->second = {m.robot, now_s};
    if (now_s - it->second.second < config_.reclaim_unclaimed_after_s) continue;
    disowned_since_s_.erase(job);
    if (book_.reopen(job)) {
      ++stats_.reclaimed_jobs;
      out.emplace_back(JobRevoked{m.robot, job, RevokeReason::disowned});
    }
  }
}

void Dispatcher::on_status(const RobotStatus& m, double now_s, Out& out) {
  const bool was_lost = robots_.find(m.robot) != nullptr && robots_.find(m.robot)->lost;
  robots_.update(m, now_s);
  if (!was_lost) reclaim_disowned(m, now_s, out);
  if (stale_ahead_.erase(m.robot) != 0) refresh_region(m, out);
  if (!m.current_job) return;
  const bool busy = m.task_status == TaskStatus::travelling || m.task_status == TaskStatus::working;
  if (!busy) return;
  const auto state = book_.state(*m.current_job);
  // The robot works on a job somebody else holds or has done: our JobRevoked was lost (it was
  // out of range when the job was taken over). Tell it again, or two robots end up on one
  // guard post and another post stays empty.
  const bool someone_else = (state == JobState::assigned || state == JobState::done) &&
                            book_.holder(*m.current_job) != m.robot;
  if (someone_else && config_.protect.enabled) {
    const Job* job = book_.find(*m.current_job);
    const bool post = job != nullptr && is_post_job(job->kind);
    // A guard on its post (working) whose job went to another robot while it was out of
    // reach: it got there, the other is still on its way. Its status beat its JobDone here;
    // it completes the job (the other is told), rather than leave a post it holds.
    if (post && state == JobState::assigned && m.task_status == TaskStatus::working) {
      on_done(JobDone{m.robot, *m.current_job}, now_s, out);
      return;
    }
    // Carried news made it the post's holder (PostHandover): the book's holder is stale.
    if (post && roster_.holds(m.robot, *m.current_job)) return;
    // On a post beyond reach, held by another as far as carried news tells: it relieved that
    // one since (GuardRoster::heard_on_post).
    if (post && state == JobState::done && m.task_status == TaskStatus::working &&
        roster_.heard_on_post(*job, m.robot, now_s))
      return;
  }
  if (someone_else) {
    out.emplace_back(JobRevoked{m.robot, *m.current_job, RevokeReason::reminder});
    return;
  }
  // A robot we gave up on is back and still on the job we re-queued: give it back to it if
  // nobody took it meanwhile.
  if (was_lost && state == JobState::open && book_.assign(*m.current_job, m.robot)) {
    ++stats_.assignments;
  }
}

void Dispatcher::on_request(const JobRequest& m, double now_s, Out& out) {
  if (config_.mode == DispatchMode::auction) {
    out.emplace_back(NoJob{m.robot, NoJobReason::wrong_mode});
    return;
  }
  RobotRecord& r = robots_.heard(m.robot, now_s);
  r.client = true;
  // A guard never asks for work: one that asks has left its post (relieved on the spot, its
  // news lost; or it gave the post up). Its post is vacant, not its for good.
  if (config_.protect.enabled) roster_.left_post(m.robot);
  // Managed: the request carries the freshest position. Auction-as-managed: the request may
  // be tiny and the dispatcher ranks from what it overheard (paper 4.2); a position in the
  // request is used only when no status was ever heard.
  const bool use_request = config_.mode == DispatchMode::managed || !r.has_position;
  if (use_request && m.position_m) {
    r.position_m = *m.position_m;
    r.has_position = true;
  }
  if (use_request && m.battery) r.battery = *m.battery;
  r.jobs_done = std::max(r.jobs_done, m.jobs_done);
  if (resend_held(m.robot, out)) return;
  // Protect stage: open guard posts are planned for all free robots at once, this one too.
  if (config_.protect.enabled) {
    plan_guard_posts(now_s, m.robot, out);
    if (!book_.held_by(m.robot).empty()) return;
  }

  PreferenceInput in = overheard_preference(m.robot, now_s);
  auto candidates = offerable(m.robot, now_s);
  if (in.stealable) {
    for (const Job& j : overtakeable(m.robot, in.position_m, now_s)) {
      candidates.push_back(j);
      in.stealable->push_back(j.id);
    }
  }
  keep_link_post(m.robot, candidates, now_s);
  const auto choice = choose_job(in, candidates, params(), *cost_);
  if (!choice) {
    out.emplace_back(NoJob{m.robot, NoJobReason::queue_empty});
    return;
  }
  if (const auto holder = book_.holder(choice->job);
      holder && *holder != m.robot && book_.reopen(choice->job)) {
    ++stats_.reassigned_jobs;
    out.emplace_back(JobRevoked{*holder, choice->job, RevokeReason::taken_over});
  }
  assign(m.robot, choice->job, out);
}

std::vector<Job> Dispatcher::overtakeable(RobotId robot, const Point2& from_m, double now_s) const {
  // The departure from a common start is staggered by the crowd: a robot that got a far job
  // at t = 0 may still be at the start when others are done nearby. Its job goes to a robot
  // that is clearly closer; the holder asks again and gets work near where it really is.
  // Not a job this robot gave back a moment ago: it took a guard post straight back from the
  // robot the post plan had just given it to (review, H3).
  std::vector<Job> out;
  for (const auto& [job, holder] : book_.assigned_jobs()) {
    if (holder == robot || job.kind == JobKind::replace || gave_up_recently(robot, job.id, now_s)) continue;
    const RobotRecord* h = robots_.find(holder);
    if (h == nullptr || !h->has_position) continue;
    const double mine = cost_->to_job_m(from_m, job);
    if (2.0 * mine < cost_->to_job_m(h->position_m, job)) out.push_back(job);
  }
  return out;
}

void Dispatcher::on_done(const JobDone& m, double now_s, Out& out) {
  robots_.heard(m.robot, now_s);
  const Job* job = book_.find(m.job);
  if (job == nullptr) {
    ++stats_.unknown_completions;
    return;
  }
  if (!record_completion(m.job, m.robot, now_s, out)) {
    if (book_.holder(m.job) == m.robot) {
      // Our earlier answer did not reach it, or it has had none since (a guard never asks
      // again): acknowledge, or it keeps re-sending the report forever.
      ++stats_.repeated_reports;
      out.emplace_back(ClaimAccepted{m.robot, m.job, /*acknowledges_done=*/true});
    } else {
      ++stats_.duplicate_completions;
    }
    return;
  }
  if (config_.protect.enabled) {
    if (job->kind == JobKind::guard) roster_.post_taken(*job, m.robot, now_s);
    if (job->kind == JobKind::replace) {
      if (auto relieve = roster_.replacement_arrived(*job, m.robot, now_s)) out.emplace_back(*relieve);
    }
  }
}

bool Dispatcher::record_completion(JobId job, RobotId doer, double now_s, Out& out) {
  const auto holder = book_.holder(job);
  if (!book_.complete(job, doer, now_s)) return false;
  if (RobotRecord* r = robots_.find(doer)) ++r->jobs_done;
  if (holder && *holder != doer) out.emplace_back(JobRevoked{*holder, job, RevokeReason::done_by_other});
  return true;
}

void Dispatcher::on_handover(const PostHandover& m, double now_s, Out& out) {
  robots_.heard(m.robot, now_s);
  const Job* job = book_.find(m.job);
  if (!config_.protect.enabled || job == nullptr || !is_post_job(job->kind)) {
    ++stats_.unknown_completions;
    return;
  }
  ++stats_.handovers_heard;
  // The holder did the job (got to the post): recorded as its completion, the first report
  // winning as for JobDone, but the holder itself is not heard now (only seen at seen_at_s).
  record_completion(m.job, m.holder, now_s, out);
  roster_.handed_over(*job, m.robot, m.holder, m.seen_at_s);
}

void Dispatcher::on_claim(const JobClaim& m, double now_s, Out& out) {
  robots_.heard(m.robot, now_s).client = true;
  const auto state = book_.state(m.job);
  auto reject = [&](ClaimRejectReason reason, std::optional<RobotId> holder) {
    ++stats_.claims_rejected;
    out.emplace_back(ClaimRejected{m.robot, m.job, reason, holder});
  };
  if (!state) return reject(ClaimRejectReason::unknown_job, std::nullopt);
  if (*state == JobState::done) return reject(ClaimRejectReason::already_done, std::nullopt);
  if (*state == JobState::handed_over) return reject(ClaimRejectReason::taken, std::nullopt);
  if (*state == JobState::assigned) {
    const auto holder = book_.holder(m.job);
    if (holder != m.robot) return reject(ClaimRejectReason::taken, holder);
  } else {
    book_.assign(m.job, m.robot);
  }
  ++stats_.claims_accepted;
  out.emplace_back(ClaimAccepted{m.robot, m.job});
}

std::vector<Job> Dispatcher::offerable(RobotId robot, double now_s) const {
  auto open = book_.open_jobs();
  std::erase_if(open, [&](const Job& j) { return gave_up_recently(robot, j.id, now_s); });
  return open;
}

bool Dispatcher::gave_up_recently(RobotId robot, JobId job, double now_s) const {
  const auto it = gave_up_.find(job);
  return it != gave_up_.end() && it->second.first == robot && now_s - it->second.second < config_.requeue_after_s;
}

void Dispatcher::on_abandoned(const JobAbandoned& m, double now_s, [[maybe_unused]] Out& out) {
  robots_.heard(m.robot, now_s);
  if (book_.holder(m.job) == m.robot && book_.reopen(m.job)) {
    ++stats_.abandoned_jobs;
    if (config_.strategy == StrategyKind::partition && config_.mode == DispatchMode::managed &&
        plan_.built()) {
      // Given back (it could not get there: a jammed door, a wedge): as its region's owner
      // it would get the same job at once and fail the same way, again and again. The job
      // leaves the region (anybody's now, the nearest robot's first) and this robot is not
      // offered it again for a while. (Managed mode: in auction mode the robots' own bids
      // spread such a job over many robots that then jam on the same way; measured worse.)
      plan_.free_job(m.job);
      gave_up_[m.job] = {m.robot, now_s};
    }
  }
}

}  // namespace centibots::dispatch
