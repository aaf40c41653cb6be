#pragma once
// The command center's mission logic (paper section 4): search on SPARE's search placement,
// split among the team dispatchers; when the OOI report arrives (and, by default, once every
// search job is done), protect on SPARE's protect placement with the OOI and the backbone
// known. DDS-free and sans-IO: the caller feeds it reports and completions and sends the
// team job lists it returns (the twin wires it in-process; the commander process over DDS).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/expected.hpp"
#include "centibots/dispatch/hierarchy.hpp"
#include "centibots/twin/mission_record.hpp"

namespace centibots::twin {

/// Where placements come from (spare in-process in the twin, the spare service otherwise).
class PlacementSource {
 public:
  virtual ~PlacementSource() = default;
  /// `robots` is SPARE's N_R*; ooi_m is set for the protect mission.
  virtual Expected<std::vector<dispatch::Placement>, std::string> place(
      const std::string& mission, int robots, const std::optional<dispatch::Point2>& ooi_m) = 0;
};

/// The default cap on the guard posts, a fraction of the live robots (CommanderConfig::
/// guard_fraction): the mission config and the twin's take theirs from it.
inline constexpr double kDefaultGuardFraction = 0.8;

struct CommanderConfig {
  std::vector<dispatch::TeamId> teams{0};
  dispatch::Point2 start_m;
  /// Start protecting only once every search job is done (else: as soon as the OOI is known).
  bool protect_after_search = true;
  bool protect = true;
  /// Guard posts are capped at this fraction of the live robots, so idle robots remain to
  /// replace dying guards.
  double guard_fraction = kDefaultGuardFraction;
  /// Protect-stage job ids start here (apart from the search ids).
  dispatch::JobId protect_first_id = 100000;
};

class Commander {
 public:
  enum class Stage : std::uint8_t { kSearch, kProtect, kDone };
  Commander(CommanderConfig config, std::shared_ptr<const dispatch::TravelCost> cost,
            PlacementSource& placements, MissionRecord& record);
  /// Places the search jobs and splits them among the teams: what each team must add.
  Expected<std::vector<dispatch::TeamJobs>, std::string> start_search(int robots, double now_s);
  /// A dispatcher recorded a completion (forwarded or overheard).
  void on_completion(dispatch::JobId job);
  /// The OOI report; true the first time (the caller acknowledges every report anyway).
  bool on_ooi_report(std::uint32_t robot, const dispatch::Point2& ooi_m, double now_s);
  /// Time passes: the stage change to protect when due; returns the guard jobs per team.
  Expected<std::vector<dispatch::TeamJobs>, std::string> tick(double now_s, int live_robots);
  /// A team's dispatcher is gone: its unfinished jobs for the live teams.
  std::vector<dispatch::TeamJobs> dispatcher_died(dispatch::TeamId team);
  void finish(double now_s);

  [[nodiscard]] Stage stage() const { return stage_; }
  [[nodiscard]] bool search_complete() const;
  [[nodiscard]] const std::optional<dispatch::Point2>& ooi() const { return ooi_m_; }
  [[nodiscard]] const std::vector<dispatch::Job>& search_jobs() const { return search_jobs_; }
  [[nodiscard]] const std::vector<dispatch::Job>& guard_jobs() const { return guard_jobs_; }
  [[nodiscard]] std::optional<double> search_completed_at_s() const { return search_done_s_; }

 private:
  void stage_change(Stage to, double now_s);
  CommanderConfig config_;
  std::shared_ptr<const dispatch::TravelCost> cost_;
  PlacementSource& placements_;
  MissionRecord& record_;
  Stage stage_ = Stage::kSearch;
  dispatch::TeamLedger search_ledger_;
  dispatch::TeamLedger protect_ledger_;
  std::vector<dispatch::Job> search_jobs_;
  std::vector<dispatch::Job> guard_jobs_;
  std::optional<dispatch::Point2> ooi_m_;
  std::optional<double> search_done_s_;
};

}  // namespace centibots::twin
