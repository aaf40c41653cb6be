// The map_publisher's state (issue 6): end of mapping from the mappers' reports, and a
// restart that keeps the map, the fused ids and the mappers' reports.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "centibots/mapping/fusion_core.hpp"
#include "test_scans.hpp"

namespace centibots::mapping {
namespace {

LogOddsMap blank() { return LogOddsMap(60, 60, 0.1, Eigen::Vector2d(-1.0, -1.0)); }

std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("centibots_fusion_core_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

TEST(FusionCore, DoneCountsOnlyOnceEveryScanIsIn) {
  FusionCore core(blank());
  ASSERT_TRUE(core.on_scan(testing::box_scan(1, 0, 1.0, 2.0, 4.0, 32), 1.0));
  ASSERT_TRUE(core.on_scan(testing::box_scan(1, 2, 1.2, 2.0, 4.0, 32), 2.0));
  auto ack = core.on_done(MapperDone{1, 3, "no reachable frontier", 3.0}, 3.0);
  EXPECT_FALSE(ack.complete);  // scan 1 is still on its way
  EXPECT_FALSE(core.update_end({1}, 3.0));
  ASSERT_TRUE(core.on_scan(testing::box_scan(1, 1, 1.1, 2.0, 4.0, 32), 4.0));
  EXPECT_TRUE(core.mappers().at(1).complete);
  EXPECT_TRUE(core.on_done(MapperDone{1, 3, "no reachable frontier", 5.0}, 5.0).complete);
  // Mapper 2 is in the registry and not done: mapping goes on.
  EXPECT_FALSE(core.update_end({1, 2}, 5.0));
  // Mapper 2 left the registry: the one that is done ends it.
  EXPECT_TRUE(core.update_end({1}, 6.0));
  EXPECT_TRUE(core.mapping_over());
  EXPECT_TRUE(core.update_end({1, 2, 3}, 7.0));  // over stays over
}

TEST(FusionCore, MinMappersAndTimeLimit) {
  FusionEndParams end;
  end.min_mappers = 2;
  end.max_mapping_s = 100.0;
  FusionCore core(blank(), end);
  ASSERT_TRUE(core.on_scan(testing::box_scan(4, 0, 1.0, 2.0, 4.0, 32), 10.0));
  EXPECT_TRUE(core.on_done(MapperDone{4, 1, "done", 11.0}, 11.0).complete);
  EXPECT_FALSE(core.update_end({4}, 50.0));  // one of two
  EXPECT_TRUE(core.update_end({4, 5}, 110.0));
  EXPECT_EQ(core.end_reason(), "max_mapping_s reached");
}

TEST(FusionCore, MappingEndsAGraceAfterTheLastMapperIsDoneWithScansStillOnTheWay) {
  FusionEndParams end;
  end.done_grace_s = 60.0;
  FusionCore core(blank(), end);
  ASSERT_TRUE(core.on_scan(testing::box_scan(1, 0, 1.0, 2.0, 4.0, 32), 10.0));
  ASSERT_TRUE(core.on_scan(testing::box_scan(2, 0, 1.5, 2.0, 4.0, 32), 20.0));
  // Mapper 1 is done with one scan of three in (wedged out of range, say); 2 maps on.
  EXPECT_FALSE(core.on_done(MapperDone{1, 3, "no reachable frontier", 30.0}, 30.0).complete);
  EXPECT_FALSE(core.update_end({1, 2}, 200.0));  // 2 is not done
  EXPECT_FALSE(core.on_done(MapperDone{2, 2, "no reachable frontier", 210.0}, 210.0).complete);
  ASSERT_TRUE(core.on_scan(testing::box_scan(2, 1, 1.6, 2.0, 4.0, 32), 220.0));
  EXPECT_TRUE(core.mappers().at(2).complete);
  // A done mapper still scans on its way home: those scans do not hold the end back.
  ASSERT_TRUE(core.on_scan(testing::box_scan(2, 2, 1.7, 2.0, 4.0, 32), 265.0));
  EXPECT_FALSE(core.update_end({1, 2}, 265.0));  // every mapper done, the last 55 s ago
  EXPECT_TRUE(core.update_end({1, 2}, 270.0));
  EXPECT_EQ(core.end_reason(), "every mapper done 60 s ago; scans still on the way from mapper 1 (2)");
}

TEST(FusionCore, WithoutAGraceLimitDoneMappersWaitForEveryScan) {
  FusionCore core(blank());
  ASSERT_TRUE(core.on_scan(testing::box_scan(1, 0, 1.0, 2.0, 4.0, 32), 10.0));
  core.on_done(MapperDone{1, 3, "no reachable frontier", 30.0}, 30.0);
  EXPECT_FALSE(core.update_end({1}, 10000.0));
}

TEST(FusionCore, RestartKeepsMapScansAndReports) {
  const std::string dir = temp_dir("restart");
  FusionCore before(blank());
  for (std::uint32_t k = 0; k < 3; ++k) ASSERT_TRUE(before.on_scan(testing::box_scan(7, k, 1.0 + 0.5 * k, 2.0, 4.0), 1.0 + k));
  ASSERT_TRUE(before.on_scan(testing::box_scan(8, 0, 3.0, 3.0, 4.0), 2.0));
  before.on_done(MapperDone{7, 3, "no reachable frontier", 5.0}, 5.0);
  ASSERT_TRUE(before.save(dir));
  EXPECT_FALSE(std::filesystem::exists(dir + "/fusion.state.tmp"));

  FusionCore after(blank());  // the restarted map_publisher
  auto loaded = after.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().to_string();
  EXPECT_TRUE(*loaded);
  EXPECT_EQ(after.map().to_grid().data(), before.map().to_grid().data());
  EXPECT_EQ(after.map().fused_count(), 4u);
  EXPECT_EQ(after.mappers().at(7).scans_fused, 3u);
  EXPECT_TRUE(after.mappers().at(7).complete);
  EXPECT_EQ(after.mappers().at(8).scans_fused, 1u);
  EXPECT_FALSE(after.mappers().at(8).done_scans.has_value());
  EXPECT_EQ(after.first_scan_s(), before.first_scan_s());
  // A retransmission after the restart is a duplicate; it is still acknowledged by the caller.
  EXPECT_EQ(*after.on_scan(testing::box_scan(7, 1, 1.5, 2.0, 4.0), 9.0), FuseResult::kDuplicate);
  EXPECT_GE(after.changes(), before.changes());
  std::filesystem::remove_all(dir);
}

TEST(FusionCore, NoStateIsAFreshStartAndABadBookIsAClearError) {
  const std::string dir = temp_dir("bad");
  FusionCore core(blank());
  auto fresh = core.load(dir);
  ASSERT_TRUE(fresh);
  EXPECT_FALSE(*fresh);
  ASSERT_TRUE(core.on_scan(testing::box_scan(1, 0, 2.0, 2.0, 4.0, 32), 1.0));
  ASSERT_TRUE(core.save(dir));
  { std::ofstream(dir + "/mappers.json", std::ios::trunc) << "{\"mappers\": 3}"; }
  FusionCore other(blank());
  auto r = other.load(dir);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, MappingError::Kind::kCorruptState);
  EXPECT_NE(r.error().to_string().find("mappers.json"), std::string::npos);
  EXPECT_EQ(other.map().fused_count(), 0u);  // untouched on error
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace centibots::mapping
