// map_server loading and saving: every YAML field honoured, errors name file and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "centibots/common/inflation.hpp"
#include "centibots/common/map_io.hpp"

namespace centibots {
namespace {
namespace fs = std::filesystem;

class MapIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("centibots_map_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "img");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write_yaml(const std::string& body, const std::string& name = "map.yaml") {
    const auto p = dir_ / name;
    std::ofstream(p) << body;
    return p.string();
  }
  // 3 x 2 image: top row 0 (black), 254 (white), 205 (unknown grey); bottom row 128, 30, 230.
  void write_image(const std::string& rel) {
    cv::Mat img(2, 3, CV_8UC1);
    img.at<uchar>(0, 0) = 0;
    img.at<uchar>(0, 1) = 254;
    img.at<uchar>(0, 2) = 205;
    img.at<uchar>(1, 0) = 128;
    img.at<uchar>(1, 1) = 30;
    img.at<uchar>(1, 2) = 230;
    ASSERT_TRUE(cv::imwrite((dir_ / rel).string(), img));
  }
  static std::string yaml(const std::string& image, const std::string& extra = "mode: trinary\n",
                          const std::string& negate = "0") {
    return "image: " + image + "\nresolution: 0.1\norigin: [-1.5, 2.0, 0.25]\nnegate: " + negate +
           "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
  }
  fs::path dir_;
};

TEST_F(MapIoTest, TrinaryHonoursOriginResolutionAndRowOrder) {
  write_image("img/a.pgm");
  auto g = load_map_server(write_yaml(yaml("img/a.pgm")));
  ASSERT_TRUE(g) << g.error().to_string();
  EXPECT_EQ(g->width(), 3);
  EXPECT_EQ(g->height(), 2);
  EXPECT_DOUBLE_EQ(g->resolution_m(), 0.1);
  EXPECT_DOUBLE_EQ(g->origin_m().x(), -1.5);
  EXPECT_DOUBLE_EQ(g->origin_m().y(), 2.0);
  EXPECT_DOUBLE_EQ(g->origin_yaw_rad(), 0.25);
  // Image row 0 is the top: grid row 1.
  EXPECT_EQ(g->at({0, 1}), OccupancyGrid::kOccupied);
  EXPECT_EQ(g->at({1, 1}), OccupancyGrid::kFree);
  EXPECT_EQ(g->at({2, 1}), OccupancyGrid::kUnknown);
  EXPECT_EQ(g->at({0, 0}), OccupancyGrid::kUnknown);  // occ 0.5: between thresholds
  EXPECT_EQ(g->at({1, 0}), OccupancyGrid::kOccupied);
  EXPECT_EQ(g->at({2, 0}), OccupancyGrid::kFree);
}

TEST_F(MapIoTest, NegateFlipsShades) {
  write_image("a.png");
  auto g = load_map_server(write_yaml(yaml("a.png", "", "1")));
  ASSERT_TRUE(g) << g.error().to_string();
  EXPECT_EQ(g->at({0, 1}), OccupancyGrid::kFree);
  EXPECT_EQ(g->at({1, 1}), OccupancyGrid::kOccupied);
}

TEST_F(MapIoTest, ScaleModeGivesIntermediateValues) {
  write_image("a.png");
  auto g = load_map_server(write_yaml(yaml("a.png", "mode: scale\n")));
  ASSERT_TRUE(g) << g.error().to_string();
  const int v = g->at({0, 0});
  EXPECT_GT(v, 0);
  EXPECT_LT(v, 100);
  EXPECT_EQ(g->at({1, 1}), OccupancyGrid::kFree);
}

TEST_F(MapIoTest, RawModeCopiesValues) {
  cv::Mat img(1, 3, CV_8UC1);
  img.at<uchar>(0, 0) = 0;
  img.at<uchar>(0, 1) = 42;
  img.at<uchar>(0, 2) = 255;
  ASSERT_TRUE(cv::imwrite((dir_ / "r.png").string(), img));
  auto g = load_map_server(write_yaml(yaml("r.png", "mode: raw\n")));
  ASSERT_TRUE(g) << g.error().to_string();
  EXPECT_EQ(g->at({0, 0}), 0);
  EXPECT_EQ(g->at({1, 0}), 42);
  EXPECT_EQ(g->at({2, 0}), OccupancyGrid::kUnknown);
}

TEST_F(MapIoTest, SaveThenLoadRoundTrips) {
  OccupancyGrid g(4, 3, 0.05, Eigen::Vector2d(1.0, -2.0));
  g.set({0, 0}, OccupancyGrid::kFree);
  g.set({3, 2}, OccupancyGrid::kOccupied);
  g.set({1, 1}, OccupancyGrid::kFree);
  for (const char* ext : {"pgm", "png"}) {
    MapSaveOptions opt;
    opt.image_extension = ext;
    const std::string y = (dir_ / (std::string("saved_") + ext + ".yaml")).string();
    auto saved = save_map_server(g, y, opt);
    ASSERT_TRUE(saved) << saved.error().to_string();
    auto back = load_map_server(y);
    ASSERT_TRUE(back) << back.error().to_string();
    EXPECT_EQ(back->data(), g.data()) << ext;
    EXPECT_DOUBLE_EQ(back->origin_m().x(), 1.0);
    EXPECT_DOUBLE_EQ(back->origin_m().y(), -2.0);
  }
}

TEST_F(MapIoTest, ShippedMapsLoad) {
  const std::string maps = std::string(CENTIBOTS_SOURCE_DIR) + "/../shared/maps/nav2_depot.yaml";
  if (!fs::exists(maps)) GTEST_SKIP() << "shared maps not present";
  auto g = load_map_server(maps);
  ASSERT_TRUE(g) << g.error().to_string();
  EXPECT_GT(g->cell_count(), 0U);
}

struct BadCase {
  std::string name;
  std::string yaml;
  MapError::Kind kind;
  std::string field;
};

TEST_F(MapIoTest, BadFilesGiveErrorsNamingFileAndField) {
  write_image("a.png");
  const std::string ok_tail = "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const std::vector<BadCase> cases = {
      {"no_image", "resolution: 0.1\norigin: [0,0,0]\n" + ok_tail, MapError::Kind::kMissingField, "image"},
      {"missing_img", yaml("nope.png"), MapError::Kind::kFileNotFound, "image"},
      {"bad_res", "image: a.png\nresolution: -1\norigin: [0,0,0]\n" + ok_tail, MapError::Kind::kBadField,
       "resolution"},
      {"text_res", "image: a.png\nresolution: fine\norigin: [0,0,0]\n" + ok_tail,
       MapError::Kind::kBadField, "resolution"},
      {"origin2", "image: a.png\nresolution: 0.1\norigin: [0,0]\n" + ok_tail, MapError::Kind::kBadField,
       "origin"},
      {"no_origin", "image: a.png\nresolution: 0.1\n" + ok_tail, MapError::Kind::kMissingField, "origin"},
      {"negate", yaml("a.png", "", "maybe"), MapError::Kind::kBadField, "negate"},
      {"mode", yaml("a.png", "mode: fancy\n"), MapError::Kind::kBadField, "mode"},
      {"thresh", "image: a.png\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.1\n"
                 "free_thresh: 0.5\n", MapError::Kind::kBadField, "free_thresh"},
      {"no_occ", "image: a.png\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\nfree_thresh: 0.5\n",
       MapError::Kind::kMissingField, "occupied_thresh"},
      {"syntax", "image: [a.png\n", MapError::Kind::kYamlSyntax, ""},
  };
  for (const auto& c : cases) {
    const std::string path = write_yaml(c.yaml, c.name + ".yaml");
    auto g = load_map_server(path);
    ASSERT_FALSE(g) << c.name;
    EXPECT_EQ(g.error().kind, c.kind) << c.name << ": " << g.error().to_string();
    EXPECT_EQ(g.error().field, c.field) << c.name << ": " << g.error().to_string();
    EXPECT_NE(g.error().to_string().find(c.name + ".yaml"), std::string::npos) << g.error().to_string();
  }
  auto missing = load_map_server((dir_ / "absent.yaml").string());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, MapError::Kind::kFileNotFound);
}

TEST_F(MapIoTest, UnreadableImageIsReported) {
  std::ofstream(dir_ / "junk.png") << "not a png";
  auto g = load_map_server(write_yaml(yaml("junk.png")));
  ASSERT_FALSE(g);
  EXPECT_EQ(g.error().kind, MapError::Kind::kImageUnreadable);
  EXPECT_NE(g.error().to_string().find("junk.png"), std::string::npos);
}

TEST(Inflation, GrowsObstaclesByRadiusAndKeepsUnknown) {
  OccupancyGrid g(21, 21, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  g.set({10, 10}, OccupancyGrid::kOccupied);
  g.set({0, 0}, OccupancyGrid::kUnknown);
  const OccupancyGrid out = inflate_obstacles(g, 0.3);
  EXPECT_TRUE(out.is_occupied({13, 10}));
  EXPECT_TRUE(out.is_occupied({12, 12}));  // 0.283 m
  EXPECT_TRUE(out.is_free({14, 10}));
  EXPECT_TRUE(out.is_free({13, 13}));  // 0.424 m
  EXPECT_TRUE(out.is_unknown({0, 0}));
  EXPECT_TRUE(out.is_occupied({1, 1}));  // near unknown
  for (std::size_t i = 0; i < g.cell_count(); ++i) {
    if (!g.is_free(g.cell_of_index(i))) {
      EXPECT_FALSE(out.is_free(out.cell_of_index(i)));
    }
  }
}

}  // namespace
}  // namespace centibots
