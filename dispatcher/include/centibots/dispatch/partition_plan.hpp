#pragma once
// The partition strategy's state inside one dispatcher: the regions (partition.hpp), which
// robot owns which, and which jobs of other regions a robot may steal.
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "centibots/dispatch/partition.hpp"

namespace centibots::dispatch {

/// The partition strategy's state inside a dispatcher: the regions and who owns which.
class PartitionPlan {
 public:
  [[nodiscard]] bool built() const { return !clusters_.empty(); }
  /// The number of regions asked for at the last build (before clamping to the jobs).
  [[nodiscard]] std::size_t regions_requested() const { return requested_; }
  /// (Re)builds the regions. Robots bound before keep a region: `where` gives their current
  /// position (or their job's), and each gets the free region nearest to it (greedy over all
  /// robot-region pairs by travel), so a rebuild does not send robots across the building.
  /// The link posts are laid by `radio` (partition_jobs).
  void build(const std::vector<Job>& jobs, std::size_t k, const Point2& start_m,
             const TravelCost& cost, const PartitionParams& params,
             const std::function<std::optional<Point2>(RobotId)>& where = {},
             const LinkModel* radio = nullptr);
  /// A job that arrives later (hand-over) joins the region of the nearest medoid, at the
  /// cheapest place in its tour.
  void add_job(const Job& job, const TravelCost& cost);
  /// The robot's region, bound on first use: the unowned region farthest from the start, or
  /// when all are owned the one with the most open jobs per owner.
  std::size_t home_of(RobotId robot, const std::function<bool(JobId)>& is_open,
                      const TravelCost& cost);
  /// The open jobs of the robot's region in tour order (binding it if needed).
  std::vector<JobId> home_jobs(RobotId robot, const std::function<bool(JobId)>& is_open,
                               const TravelCost& cost);
  /// Where an owner was last heard and how much of its tour it has presumably worked since
  /// (travel-equivalent metres: its speed times its silence).
  struct OwnerState {
    Point2 at_m;
    double worked_m = 0.0;
  };
  /// The open jobs of other regions the robot may steal: those it can reach before their
  /// owners would, working along their region's tour (`where` locates the owners; regions
  /// without a located owner are free for all). So idle robots take the tail of the longest
  /// tours (dynamic balancing), and do not all converge on the last jobs and jam there.
  /// An owner out of radio range is not idle: it works on through the jobs it carries
  /// (JobAssignment::ahead), so the jobs it has presumably reached meanwhile are not stolen
  /// either, until its whole tour and the drive back to report are overdue by
  /// `overdue_grace_m` (it is then presumed dead, and its region is free for all).
  [[nodiscard]] std::vector<JobId> stealable(
      RobotId robot, const Point2& from_m, const std::vector<Job>& open,
      const std::function<std::optional<OwnerState>(RobotId)>& where, const TravelCost& cost,
      double overdue_grace_m = 0.0) const;
  [[nodiscard]] std::optional<std::size_t> region_of(JobId job) const;
  /// The job leaves its region (and its tour): it is anybody's, free for all to steal.
  void free_job(JobId job);
  /// The robots bound to region c now; `with_released`: when none is, also those released
  /// from it (silent: out of range or dead) who would get it back (release).
  [[nodiscard]] std::vector<RobotId> owners_of(std::size_t c, bool with_released = false) const;
  /// The robot is gone silent (out of range or dead): its region becomes free for a newcomer,
  /// but when the robot is heard again and nobody has taken the region meanwhile, it gets the
  /// region back. Out of radio range is where partition robots work (they carry their next
  /// jobs, JobAssignment::ahead): one that comes back to report must not be sent to the
  /// region farthest from the start as if it were new.
  void release(RobotId robot);
  [[nodiscard]] const std::vector<JobCluster>& clusters() const { return clusters_; }
  /// Where the robot's region's owner stands as a link once its tour is done (link_posts.hpp);
  /// none when its region has no post, or the robot no region.
  [[nodiscard]] std::optional<Point2> link_post(RobotId robot) const;

 private:
  std::vector<JobCluster> clusters_;
  std::vector<std::size_t> owners_;      ///< owner count per cluster
  std::map<RobotId, std::size_t> home_;  ///< robot -> cluster
  std::map<RobotId, std::size_t> away_;  ///< released robot -> the cluster it had
  std::map<JobId, Job> jobs_;
  std::map<JobId, std::size_t> region_of_;
  Point2 start_m_;
  std::size_t requested_ = 0;
  double job_cost_m_ = 0.0;
};

}  // namespace centibots::dispatch
