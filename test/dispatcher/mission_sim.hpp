#pragma once
// A tiny kinematic mission loop for tests: robots drive straight lines at a fixed speed,
// rotate at each job, and talk to one Dispatcher with no radio delay. Optional congestion:
// a robot slows down in proportion to the robots around it (a crude traffic-jam model).
// It exercises the sans-IO contract end to end; the real twin uses sim_world instead.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "centibots/dispatch/dispatcher.hpp"
#include "centibots/dispatch/strategy.hpp"

namespace centibots::dispatch::testing {

struct SimParams {
  std::size_t robots = 5;
  DispatcherConfig config;
  double speed_mps = 1.0;
  double rotation_s = 5.0;
  double dt_s = 0.25;
  bool congestion = false;
  double congestion_radius_m = 1.0;
  std::vector<RobotId> killed;  ///< these robots stop at kill_at_s (no more messages)
  double kill_at_s = 0.0;
  double max_time_s = 5000.0;
};

struct SimResult {
  bool all_done = false;
  double completion_s = 0.0;
  DispatchStats stats;
  std::vector<CompletionRecord> completions;
};

inline SimResult run_mission(const std::vector<Job>& jobs, const SimParams& p) {
  struct Bot {
    Point2 at;
    std::optional<Job> job;
    double rotate_until_s = -1.0;
    double wait_until_s = 0.0;
    bool waiting = false;  ///< asked, no answer yet
    std::optional<Bid> pending_bid;
    std::uint32_t jobs_done = 0;
    bool dead = false;
  };
  Dispatcher d(p.config, std::make_shared<EuclideanTravelCost>());
  d.add_jobs(jobs);
  std::map<RobotId, Bot> bots;
  for (RobotId r = 0; r < p.robots; ++r) bots[r].at = p.config.start_m;
  PreferenceParams prefs;
  prefs.strategy = p.config.strategy;

  double t = 0.0;
  auto route = [&](const std::vector<Outgoing>& out) {
    for (const auto& m : out) {
      Bot& b = bots[destination(m)];
      if (const auto* a = std::get_if<JobAssignment>(&m)) {
        b.job = a->job;
        b.waiting = false;
        b.rotate_until_s = -1.0;
      } else if (std::get_if<NoJob>(&m) || std::get_if<BidRejected>(&m)) {
        b.waiting = false;
        b.wait_until_s = t + 1.0;
      } else if (const auto* o = std::get_if<OpenJobsOffer>(&m)) {
        PreferenceInput in{b.at, 1.0, b.jobs_done, o->home_jobs, o->stealable};
        Bid bid{destination(m), o->round, {}};
        for (const auto& r : rank_jobs(in, o->jobs, prefs, EuclideanTravelCost{})) {
          bid.ranked.push_back(r.job);
        }
        b.pending_bid = bid;
      } else if (const auto* rv = std::get_if<JobRevoked>(&m)) {
        if (b.job && b.job->id == rv->job) {
          b.job.reset();
          b.wait_until_s = t;
        }
      }
    }
  };
  for (; t <= p.max_time_s; t += p.dt_s) {
    for (auto& [id, b] : bots) {
      if (b.dead) continue;
      if (t >= p.kill_at_s && std::find(p.killed.begin(), p.killed.end(), id) != p.killed.end()) {
        b.dead = true;
        continue;
      }
      if (std::fmod(t, 1.0) < p.dt_s / 2) {
        RobotStatus s{id, b.at, 1.0, b.job ? TaskStatus::travelling : TaskStatus::idle,
                      b.job ? std::optional<JobId>(b.job->id) : std::nullopt};
        route(d.handle(s, t));
      }
      if (b.pending_bid) {
        Bid bid = *b.pending_bid;
        b.pending_bid.reset();
        route(d.handle(bid, t));
      } else if (!b.job && !b.waiting && t >= b.wait_until_s) {
        b.waiting = true;
        if (p.config.mode == DispatchMode::auction) {
          route(d.handle(OpenJobsQuery{id}, t));
        } else {
          route(d.handle(JobRequest{id, b.at, 1.0, b.jobs_done}, t));
        }
      } else if (b.job && b.rotate_until_s < 0.0) {
        double v = p.speed_mps;
        if (p.congestion) {
          int near = 0;
          for (const auto& [oid, o] : bots) {
            near +=
                (oid != id && !o.dead && euclidean_m(o.at, b.at) < p.congestion_radius_m) ? 1 : 0;
          }
          v /= 1.0 + near;
        }
        const double left = euclidean_m(b.at, b.job->position_m);
        const double step = v * p.dt_s;
        if (left <= step) {
          b.at = b.job->position_m;
          b.rotate_until_s = t + p.rotation_s;
        } else {
          b.at.x_m += (b.job->position_m.x_m - b.at.x_m) * step / left;
          b.at.y_m += (b.job->position_m.y_m - b.at.y_m) * step / left;
        }
      } else if (b.job && t >= b.rotate_until_s) {
        const JobId done = b.job->id;
        b.job.reset();
        ++b.jobs_done;
        route(d.handle(JobDone{id, done}, t));
      }
    }
    route(d.tick(t));
    if (d.jobs().count(JobState::done) == d.jobs().size()) {
      return SimResult{true, t, d.stats(), d.jobs().completions()};
    }
  }
  return SimResult{false, t, d.stats(), d.jobs().completions()};
}

}  // namespace centibots::dispatch::testing
