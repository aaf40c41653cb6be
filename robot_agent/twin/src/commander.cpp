#include "centibots/twin/commander.hpp"

#include <algorithm>
#include <cmath>

namespace centibots::twin {

Commander::Commander(CommanderConfig config, std::shared_ptr<const dispatch::TravelCost> cost,
                     PlacementSource& placements, MissionRecord& record)
    : config_(std::move(config)), cost_(std::move(cost)), placements_(placements), record_(record) {}

bool Commander::search_complete() const {
  return search_ledger_.job_count() > 0 && search_ledger_.done_count() == search_ledger_.job_count();
}

void Commander::stage_change(Stage to, double now_s) {
  stage_ = to;
  static constexpr const char* kNames[] = {"search", "protect", "done"};
  record_.add({now_s, EventKind::kStageChange, {}, {}, {}, kNames[static_cast<int>(to)]});
}

Expected<std::vector<dispatch::TeamJobs>, std::string> Commander::start_search(int robots, double now_s) {
  auto placed = placements_.place("search", robots, std::nullopt);
  if (!placed) return unexpected("search placement: " + placed.error());
  search_jobs_ = dispatch::jobs_from_placements(*placed, dispatch::JobKind::search_for, 0, 0);
  stage_change(Stage::kSearch, now_s);
  auto split = search_ledger_.split(search_jobs_, config_.teams, config_.start_m, *cost_);
  for (auto& tj : split) {
    tj.robots = dispatch::robots_preferring(tj.team, static_cast<std::size_t>(std::max(robots, 0)), config_.teams);
  }
  return split;
}

void Commander::on_completion(dispatch::JobId job) {
  if (search_ledger_.team_of(job)) search_ledger_.record_completion(job);
  if (protect_ledger_.team_of(job)) protect_ledger_.record_completion(job);
}

bool Commander::on_ooi_report(std::uint32_t robot, const dispatch::Point2& ooi_m, double now_s) {
  if (ooi_m_) return false;
  ooi_m_ = ooi_m;
  record_.add({now_s, EventKind::kOoiFound, robot, {}, {}, ""});
  return true;
}

Expected<std::vector<dispatch::TeamJobs>, std::string> Commander::tick(double now_s, int live_robots) {
  if (!search_done_s_ && search_complete()) search_done_s_ = now_s;
  if (stage_ != Stage::kSearch || !config_.protect || !ooi_m_) return std::vector<dispatch::TeamJobs>{};
  if (config_.protect_after_search && !search_complete()) return std::vector<dispatch::TeamJobs>{};
  const int cap = std::max(1, static_cast<int>(std::floor(config_.guard_fraction * live_robots)));
  auto placed = placements_.place("protect", cap, ooi_m_);
  if (!placed) return unexpected("protect placement: " + placed.error());
  // The placement is ordered OOI and backbone first (see the twin's source); cap it.
  if (static_cast<int>(placed->size()) > cap) placed->resize(static_cast<std::size_t>(cap));
  guard_jobs_ = dispatch::jobs_from_placements(*placed, dispatch::JobKind::guard, 0,
                                               config_.protect_first_id);
  stage_change(Stage::kProtect, now_s);
  return protect_ledger_.split(guard_jobs_, config_.teams, config_.start_m, *cost_);
}

std::vector<dispatch::TeamJobs> Commander::dispatcher_died(dispatch::TeamId team) {
  auto moved = search_ledger_.team_died(team, *cost_);
  for (auto& t : protect_ledger_.team_died(team, *cost_)) moved.push_back(std::move(t));
  return moved;
}

void Commander::finish(double now_s) {
  if (stage_ != Stage::kDone) stage_change(Stage::kDone, now_s);
}

}  // namespace centibots::twin
