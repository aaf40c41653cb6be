#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "centibots/mapping/log_odds_map.hpp"
#include "test_scans.hpp"

namespace centibots::mapping {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("centibots_mapping_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

LogOddsMap blank() { return LogOddsMap(60, 60, 0.1, Eigen::Vector2d(-1.0, -1.0)); }

TEST(Persistence, RestartKeepsMapAndFusedIds) {
  const std::string path = temp_path("state.bin");
  LogOddsMap before = blank();
  for (std::uint32_t k = 0; k < 4; ++k) ASSERT_TRUE(before.fuse(testing::box_scan(2, k, 1.0 + 0.4 * k, 2.0, 4.0)));
  ASSERT_TRUE(before.save_state(path));

  LogOddsMap after = blank();  // the "restarted" map_publisher
  auto loaded = after.load_state(path);
  ASSERT_TRUE(loaded) << loaded.error().to_string();
  EXPECT_EQ(after.to_grid().data(), before.to_grid().data());
  EXPECT_EQ(after.fused_count(), 4u);
  // A scan forwarded again after the restart is not fused twice; a new one is.
  EXPECT_EQ(*after.fuse(testing::box_scan(2, 1, 1.4, 2.0, 4.0)), FuseResult::kDuplicate);
  EXPECT_EQ(*after.fuse(testing::box_scan(2, 9, 3.0, 2.0, 4.0)), FuseResult::kFused);
  std::filesystem::remove(path);
}

TEST(Persistence, RestartKeepsTheGroundRobotsStoodOn) {
  const std::string path = temp_path("stood.bin");
  LogOddsMap before = blank();
  ASSERT_TRUE(before.fuse(testing::box_scan(2, 0, 1.0, 2.0, 4.0)));
  ASSERT_GT(before.mark_stood_on({3.0, 2.0}, 0.19), 0U);
  ASSERT_TRUE(before.save_state(path));
  LogOddsMap after = blank();
  auto loaded = after.load_state(path);
  ASSERT_TRUE(loaded) << loaded.error().to_string();
  EXPECT_TRUE(after.stood_on(after.geometry().cell_at({3.0, 2.0})));
  EXPECT_FALSE(after.stood_on(after.geometry().cell_at({2.0, 2.0})));
  EXPECT_EQ(after.to_grid().data(), before.to_grid().data());
  std::filesystem::remove(path);
}

TEST(Persistence, CorruptFileIsAClearError) {
  const std::string path = temp_path("corrupt.bin");
  LogOddsMap map = blank();
  ASSERT_TRUE(map.fuse(testing::box_scan(1, 0, 2.0, 2.0, 4.0)));
  ASSERT_TRUE(map.save_state(path));
  const auto size = std::filesystem::file_size(path);
  {  // flip one byte in the middle
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2));
    f.put('\x5a');
  }
  LogOddsMap other = blank();
  const auto grid_before = other.to_grid().data();
  auto r = other.load_state(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, MappingError::Kind::kCorruptState);
  EXPECT_NE(r.error().to_string().find(path), std::string::npos);
  EXPECT_EQ(other.to_grid().data(), grid_before);  // untouched on error

  std::filesystem::resize_file(path, 10);  // truncated
  EXPECT_EQ(other.load_state(path).error().kind, MappingError::Kind::kCorruptState);
  { std::ofstream(path, std::ios::trunc) << "not a map state at all, just some text"; }
  EXPECT_EQ(other.load_state(path).error().kind, MappingError::Kind::kCorruptState);
  EXPECT_EQ(other.load_state(path + ".missing").error().kind, MappingError::Kind::kIoFailed);
  std::filesystem::remove(path);
}

TEST(Persistence, OtherGridIsAMismatch) {
  const std::string path = temp_path("mismatch.bin");
  ASSERT_TRUE(blank().save_state(path));
  LogOddsMap bigger(80, 60, 0.1, Eigen::Vector2d(-1.0, -1.0));
  auto r = bigger.load_state(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, MappingError::Kind::kGridMismatch);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace centibots::mapping
