// Link posts at the ends of the partition tours (link_posts.hpp): the relay chains, which
// tour stands on which post, and the post riding along with a partition assignment.
#include <gtest/gtest.h>

#include <memory>
#include <set>

#include "centibots/dispatch/dispatcher.hpp"
#include "centibots/dispatch/link_posts.hpp"
#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;
using testing::of_type;
using testing::request;
const EuclideanTravelCost kEuclid;

/// Sites every metre along the x axis from x = 1 to x = n.
std::vector<Job> corridor(int n) {
  std::vector<Job> sites;
  for (int i = 1; i <= n; ++i) sites.push_back(job_at(static_cast<JobId>(i), i, 0.0));
  return sites;
}

LinkConfig spaced(double spacing_m) {
  LinkConfig c;
  c.spacing_m = spacing_m;
  return c;
}

TEST(LinkChain, PostsAlongTheWayEachWithinSpacingOfTheLastUpToTheTarget) {
  const auto sites = corridor(40);
  const Job target = sites.back();
  const auto chain = link_chain({0, 0}, target, sites, kEuclid, spaced(7.5));
  ASSERT_FALSE(chain.empty());
  Point2 last{0, 0};
  double last_from = 0.0;
  for (const std::size_t i : chain) {
    const Job& post = sites[i];
    EXPECT_NE(post.id, target.id);
    EXPECT_LE(kEuclid.between_m(last, post.position_m), 7.5 + 1e-9);
    EXPECT_GT(post.position_m.x_m, last_from) << "every post gets farther from the start";
    last = post.position_m;
    last_from = post.position_m.x_m;
  }
  EXPECT_LE(kEuclid.between_m(last, target.position_m), 7.5 + 1e-9) << "the target is in reach of the last";
  // Farthest progress per hop: no more posts than the distance needs.
  EXPECT_EQ(chain.size(), 5U);  // 7, 14, 21, 28, 35 then 40 is within 7.5
}

/// A radio that hears 12 m in the open but only 4 m across the wall at x = 20.
class WallAtTwenty final : public LinkModel {
 public:
  [[nodiscard]] bool hears(const Point2& a, const Point2& b) const override {
    const bool across = (a.x_m < 20.0) != (b.x_m < 20.0);
    return kEuclid.between_m(a, b) <= (across ? 4.0 : 12.0);
  }
};

TEST(LinkChain, ByARadioModelEveryPostHearsTheOneBeforeAndTheTargetTheLast) {
  const auto sites = corridor(40);
  const Job target = sites.back();
  const WallAtTwenty radio;
  const LinkConfig c = spaced(7.5);  // switches posts on; the radio decides the hops
  const auto chain = link_chain({0, 0}, target, sites, kEuclid, c, &radio);
  ASSERT_FALSE(chain.empty());
  Point2 last{0, 0};
  bool crossed_short = false;
  for (const std::size_t i : chain) {
    EXPECT_TRUE(radio.hears(last, sites[i].position_m)) << "post at x = " << sites[i].position_m.x_m;
    EXPECT_GT(sites[i].position_m.x_m, last.x_m);
    crossed_short = crossed_short || (last.x_m < 20.0 && sites[i].position_m.x_m >= 20.0);
    last = sites[i].position_m;
  }
  EXPECT_TRUE(radio.hears(last, target.position_m));
  EXPECT_TRUE(crossed_short);
  // 12, then 19 (the last before the wall: 23 would be 4 m across it only from 19), 23, 35,
  // then 40 is heard: four posts where 7.5 m of travel needs five.
  std::vector<double> xs;
  for (const std::size_t i : chain) xs.push_back(sites[i].position_m.x_m);
  EXPECT_EQ(xs, (std::vector<double>{12, 19, 23, 35}));
  // by_radio is the dispatcher's switch; link_chain follows the model it is given.
  EXPECT_EQ(link_chain({0, 0}, target, sites, kEuclid, c, nullptr).size(), 5U);
}

TEST(LinkChain, SitesOffTheWayAreNeverPostsAndAGapEndsTheChain) {
  auto sites = corridor(12);
  for (int i = 1; i <= 12; ++i) sites.push_back(job_at(static_cast<JobId>(100 + i), i, 8.0));  // a parallel row
  const Job target = job_at(50, 40.0, 0.0);  // beyond a gap: no site from 12 to 40
  const auto chain = link_chain({0, 0}, target, sites, kEuclid, spaced(6.0));
  ASSERT_FALSE(chain.empty());
  for (const std::size_t i : chain) {
    EXPECT_DOUBLE_EQ(sites[i].position_m.y_m, 0.0) << "a post off the way (detour " << 3.0 << " m)";
    EXPECT_LE(sites[i].position_m.x_m, 12.0);
  }
  EXPECT_TRUE(link_chain({0, 0}, target, sites, kEuclid, spaced(0.0)).empty()) << "0 spacing: off";
}

TEST(TourLinkPosts, EachPostToOneTourTheOneThereFirstWithinItsWalk) {
  const auto sites = corridor(40);
  std::vector<TourEnd> tours(4);
  tours[0] = {sites[39], 60.0};  // the far tour, ends at x = 40
  tours[1] = {sites[9], 50.0};   // ends at x = 10
  tours[2] = {sites[10], 20.0};  // ends at x = 11: the shortest, done first
  tours[3] = {sites[29], 45.0};  // ends at x = 30
  LinkConfig c = spaced(10.0);
  c.max_walk_m = 6.0;
  const auto posts = tour_link_posts({0, 0}, tours, sites, kEuclid, c);
  ASSERT_EQ(posts.size(), tours.size());
  std::set<JobId> held;
  for (std::size_t r = 0; r < posts.size(); ++r) {
    if (!posts[r]) continue;
    EXPECT_TRUE(held.insert(posts[r]->id).second) << "two tours on one post";
    EXPECT_LE(kEuclid.between_jobs_m(*tours[r].last, *posts[r]), c.max_walk_m + 1e-9);
  }
  // The chain toward x = 40: posts at 10, 20, 30. The post at 10 is 0 m from tour 1's end and
  // 1 m from tour 2's, which is done 30 m sooner: tour 2 takes it; tour 1 ends too far from 20.
  ASSERT_TRUE(posts[2]);
  EXPECT_DOUBLE_EQ(posts[2]->position_m.x_m, 10.0);
  EXPECT_FALSE(posts[1]);
  c.spacing_m = 0.0;
  for (const auto& p : tour_link_posts({0, 0}, tours, sites, kEuclid, c)) EXPECT_FALSE(p);
}

TEST(PartitionLinks, AnAssignmentCarriesItsRegionsLinkPostAndOnlyWithLinksOn) {
  DispatcherConfig c;
  c.mode = DispatchMode::managed;
  c.strategy = StrategyKind::partition;
  c.partition.regions = 2;
  std::vector<Job> jobs;
  for (JobId i = 1; i <= 30; ++i) jobs.push_back(job_at(i, static_cast<double>(i), 0.0));
  {
    Dispatcher off(c, testing::euclid());
    off.add_jobs(jobs);
    for (RobotId r = 1; r <= 2; ++r) {
      const auto a = of_type<JobAssignment>(off.handle(request(r, 0, 0), 0.0));
      ASSERT_EQ(a.size(), 1U);
      EXPECT_FALSE(a[0].link_post_m);
    }
  }
  c.partition.links.spacing_m = 8.0;
  c.partition.links.max_walk_m = 20.0;
  Dispatcher d(c, testing::euclid());
  d.add_jobs(jobs);
  std::set<double> posts_x;
  for (RobotId r = 1; r <= 2; ++r) {
    const auto a = of_type<JobAssignment>(d.handle(request(r, 0, 0), 0.0));
    ASSERT_EQ(a.size(), 1U);
    if (!a[0].link_post_m) continue;
    EXPECT_TRUE(posts_x.insert(a[0].link_post_m->x_m).second) << "two robots on one post";
    // A post is a job's place, on the way from the start toward the far end.
    EXPECT_DOUBLE_EQ(a[0].link_post_m->y_m, 0.0);
    EXPECT_GT(a[0].link_post_m->x_m, 0.0);
    EXPECT_LT(a[0].link_post_m->x_m, 30.0);
    // Asking again (the answer was lost) re-sends the same post.
    const auto again = of_type<JobAssignment>(d.handle(request(r, 0, 0), 1.0));
    ASSERT_EQ(again.size(), 1U);
    EXPECT_EQ(again[0].link_post_m, a[0].link_post_m);
  }
  EXPECT_FALSE(posts_x.empty()) << "no link toward the far region";
}

/// A radio that hears everywhere: no tour end needs a link.
class HearsEverywhere final : public LinkModel {
 public:
  [[nodiscard]] bool hears(const Point2&, const Point2&) const override { return true; }
};

/// Partition, managed, two regions, a link post every 8 m of travel within a 20 m walk.
DispatcherConfig two_regions_with_links() {
  DispatcherConfig c;
  c.mode = DispatchMode::managed;
  c.strategy = StrategyKind::partition;
  c.partition.regions = 2;
  c.partition.links.spacing_m = 8.0;
  c.partition.links.max_walk_m = 20.0;
  return c;
}

/// Jobs 1..30 at x = 1..30 m along the x axis.
std::vector<Job> thirty_jobs_along_x() {
  std::vector<Job> jobs;
  for (JobId i = 1; i <= 30; ++i) jobs.push_back(job_at(i, static_cast<double>(i), 0.0));
  return jobs;
}

/// The link posts (job ids; 0: none) of the regions a dispatcher plans at its first two
/// requests, with `model` set (or none) and partition.links.by_radio as given.
std::vector<JobId> planned_posts(bool by_radio, std::shared_ptr<const LinkModel> model) {
  DispatcherConfig c = two_regions_with_links();
  c.partition.links.by_radio = by_radio;
  Dispatcher d(c, testing::euclid());
  if (model) d.set_link_model(std::move(model));
  d.add_jobs(thirty_jobs_along_x());
  for (RobotId r = 1; r <= 2; ++r) EXPECT_EQ(of_type<JobAssignment>(d.handle(request(r, 0, 0), 0.0)).size(), 1U);
  std::vector<JobId> posts;
  for (const auto& region : d.partition().clusters()) posts.push_back(region.post ? region.post->id : 0);
  return posts;
}

TEST(PartitionLinks, ByRadioSwitchesBetweenTheLinkModelAndTravelSpacing) {
  const auto by_travel = planned_posts(true, nullptr);  // no model: travel spacing either way
  ASSERT_EQ(by_travel.size(), 2U);
  ASSERT_NE(by_travel, (std::vector<JobId>{0, 0})) << "no link toward the far region by 8 m of travel";
  const auto everywhere = std::make_shared<HearsEverywhere>();
  // Off: the model is there but the posts are laid by travel, as without one.
  EXPECT_EQ(planned_posts(false, everywhere), by_travel);
  // On: by the model, which hears the far tour end from the start: no post is needed.
  EXPECT_EQ(planned_posts(true, everywhere), (std::vector<JobId>{0, 0}));
}

/// What a robot standing on its region's link post is offered when it asks again, its own
/// region done, while the other region's owner has been silent since 0.5 s (at work out of
/// reach, or dead), with PartitionConfig::link_holds_for_silent_owner_after_s as given.
std::vector<Outgoing> link_robot_asks_with_the_far_owner_silent(double holds_after_s) {
  DispatcherConfig c = two_regions_with_links();
  c.partition.link_holds_for_silent_owner_after_s = holds_after_s;
  Dispatcher d(c, testing::euclid());
  const std::vector<Job> jobs = thirty_jobs_along_x();
  d.add_jobs(jobs);
  std::optional<RobotId> link;
  std::optional<Point2> post;
  for (RobotId r = 1; r <= 2; ++r) {
    const auto a = of_type<JobAssignment>(d.handle(request(r, 0, 0), 0.0));
    EXPECT_EQ(a.size(), 1U);
    if (!a.empty() && a[0].link_post_m) {
      link = r;
      post = a[0].link_post_m;
    }
  }
  EXPECT_TRUE(link) << "no link toward the far region";
  if (!link) return {};
  const RobotId far = *link == 1 ? 2 : 1;
  d.handle(testing::status(far, 0, 0), 0.5);  // then silent
  // The link robot does its region's jobs and stands on its post.
  const auto region = d.partition().region_of(of_type<JobAssignment>(d.handle(request(*link, 0, 0), 1.0))[0].job.id);
  EXPECT_TRUE(region);
  for (const Job& j : jobs) {
    if (d.partition().region_of(j.id) == region) d.handle(JobDone{*link, j.id}, 2.0);
  }
  d.handle(testing::status(*link, post->x_m, post->y_m), 9.5);
  return d.handle(request(*link, post->x_m, post->y_m), 10.0);
}

TEST(PartitionLinks, ARobotOnItsLinkPostIsNotSentAfterASilentOwnersJobs) {
  // Its region's jobs in reach of nobody but it, the far owner is presumably at work out of
  // reach: its reports come back through this post. Off, the link robot steals its jobs.
  const auto held = link_robot_asks_with_the_far_owner_silent(5.0);
  EXPECT_TRUE(of_type<JobAssignment>(held).empty());
  EXPECT_EQ(of_type<NoJob>(held).size(), 1U);
  const auto off = link_robot_asks_with_the_far_owner_silent(0.0);
  EXPECT_EQ(of_type<JobAssignment>(off).size(), 1U);
  // Silent for less than the setting (9.5 s): the owner may just be between two reports.
  EXPECT_EQ(of_type<JobAssignment>(link_robot_asks_with_the_far_owner_silent(20.0)).size(), 1U);
}

TEST(PartitionLinks, ConfigIsReadAndBadValuesAreNamed) {
  ConfigErrors errors;
  const auto c = read_dispatcher_config(
      YAML::Load("{strategy: partition, partition: {links: {spacing_m: 10, detour_m: 2, max_walk_m: 20, by_radio: false}}}"),
      "dispatcher", errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_FALSE(c.partition.links.by_radio);
  EXPECT_TRUE(DispatcherConfig{}.partition.links.by_radio);
  ConfigErrors bad_switch;
  read_dispatcher_config(YAML::Load("{partition: {links: {by_radio: maybe}}}"), "dispatcher", bad_switch);
  EXPECT_NE(bad_switch.to_string().find("dispatcher.partition.links.by_radio"), std::string::npos)
      << bad_switch.to_string();
  EXPECT_DOUBLE_EQ(c.partition.links.spacing_m, 10.0);
  EXPECT_DOUBLE_EQ(c.partition.links.detour_m, 2.0);
  EXPECT_DOUBLE_EQ(c.partition.links.max_walk_m, 20.0);
  for (const char* key : {"spacing_m", "detour_m", "max_walk_m"}) {
    ConfigErrors bad;
    read_dispatcher_config(YAML::Load(std::string("{partition: {links: {") + key + ": -1}}}"), "dispatcher", bad);
    ASSERT_FALSE(bad.empty()) << key;
    EXPECT_NE(bad.to_string().find(std::string("dispatcher.partition.links.") + key), std::string::npos)
        << bad.to_string();
  }
  ConfigErrors holds;
  const auto h = read_dispatcher_config(YAML::Load("{partition: {link_holds_for_silent_owner_after_s: 0}}"), "dispatcher", holds);
  EXPECT_TRUE(holds.empty());
  EXPECT_DOUBLE_EQ(h.partition.link_holds_for_silent_owner_after_s, 0.0);
  ConfigErrors bad_holds;
  read_dispatcher_config(YAML::Load("{partition: {link_holds_for_silent_owner_after_s: -2}}"), "dispatcher", bad_holds);
  EXPECT_NE(bad_holds.to_string().find("dispatcher.partition.link_holds_for_silent_owner_after_s"), std::string::npos)
      << bad_holds.to_string();
  ConfigErrors kicks;
  const auto k = read_dispatcher_config(YAML::Load("{partition: {kicks: 50}}"), "dispatcher", kicks);
  EXPECT_TRUE(kicks.empty());
  EXPECT_EQ(k.partition.kicks, 50);
  ConfigErrors bad_kicks;
  read_dispatcher_config(YAML::Load("{partition: {kicks: -1}}"), "dispatcher", bad_kicks);
  EXPECT_NE(bad_kicks.to_string().find("dispatcher.partition.kicks"), std::string::npos) << bad_kicks.to_string();
}

}  // namespace
}  // namespace centibots::dispatch
