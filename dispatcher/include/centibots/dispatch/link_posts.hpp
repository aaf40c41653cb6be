#pragma once
// Link posts at the ends of the partition tours (ours; the paper's "link" role and its
// blended behaviour, a robot that searches and then serves as a radio link).
//
// Why: robots work their regions out of the base's radio reach (JobAssignment::ahead), and a
// completion counts only once the dispatcher hears of it. In the 20-robot twin (issue 5's
// bench) the farthest robots' last reports waited 15-33 s, while they drove back into a reach
// of 15-25 m from the start: that lag ended the search. Sending idle robots to relay posts
// when they ask for work (tried, 2026-12-25) came too late: balanced tours end together, so
// no robot is idle before the far ones are done. The posts must be planned with the tours.
//
// How: relay chains run from the start toward the ends of the tours that end farthest out,
// along their shortest paths. Each post is the site on the way farthest out that hears the
// one before by the dispatcher's radio model (link_model.hpp: the building's multi-wall rule,
// as sim_world applies it, 2 m cells and all; exact on the building's map, approximate on a
// map the robots fused, where unknown cells count as walls), and the chain ends where the target
// hears its last post; without a model, each post is within `spacing_m` of travel of the one
// before. Posts are job positions (TG vertices: free, reachable places spread over the
// building). Each post goes to the region whose tour ends nearest to it (within max_walk_m);
// then partition_jobs balances the tours with the walks to their posts counted (a post may
// pass to another tour there, partition_routes.hpp). The region's robot, its tour done,
// drives there and stands as a link.
// Measured (20-robot twin, 14 seeds, managed): by the radio model 138.7 s against 139.5 s
// by 15 m of travel, and 159.3 against 169.8 s with congestion on; 15 m had beaten 10 m
// (140.4 against 145.5 s). An approximate model is worse than none: walls counted between
// the exact places instead of the cells' centres gave 143-152 s, and trusting a
// link only when it holds 0.3 m around both ends, or with 2-6 m of range to spare, left too
// few links for the posts there are (139.6 s; 155-158 s).
#include <cstddef>
#include <optional>
#include <vector>

#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/link_model.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

struct LinkConfig {
  /// Travel between neighbouring posts of a chain; 0 turns link posts off.
  double spacing_m = 0.0;
  /// How far a post may lie off the shortest path to its chain's end (travel detour).
  double detour_m = 3.0;
  /// A robot drives at most this far from its tour's last job to its post.
  double max_walk_m = 15.0;
  /// Lay the chains by the dispatcher's radio model when it has one (Dispatcher::
  /// set_link_model): the next post is the site on the way farthest out that hears the last
  /// one, and the chain ends once the target hears it; spacing_m then only switches posts on.
  /// Off, or without a model: neighbouring posts are spacing_m of travel apart. (The
  /// Dispatcher's switch: the functions below follow the model they are given.)
  bool by_radio = true;
};

/// The chain of posts (indices into `sites`) from `start_m` toward `target`: each the site on
/// the way (detour at most detour_m) farthest from the start that hears the last post by
/// `radio` (none: within spacing_m of travel), until the target hears the last post. Stops
/// early where no site is on the way.
std::vector<std::size_t> link_chain(const Point2& start_m, const Job& target,
                                    const std::vector<Job>& sites, const TravelCost& cost,
                                    const LinkConfig& config, const LinkModel* radio = nullptr);

/// A tour as link_posts sees it: its last job (none: an empty tour) and its planned length
/// (travel-equivalent metres, partition_routes.hpp), when its robot is done.
struct TourEnd {
  std::optional<Job> last;
  double length_m = 0.0;
};

/// One post or none per tour. The chains toward the farthest tour ends are laid first,
/// innermost post first; each post goes to the tour without a post whose robot gets there
/// first (its length plus the walk from its end, the walk within max_walk_m): a chain is of
/// use only once all its posts are held. The chains are laid by `radio` as link_chain's.
std::vector<std::optional<Job>> tour_link_posts(const Point2& start_m, const std::vector<TourEnd>& tours,
                                                const std::vector<Job>& sites, const TravelCost& cost,
                                                const LinkConfig& config, const LinkModel* radio = nullptr);

}  // namespace centibots::dispatch
