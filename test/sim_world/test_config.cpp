// Robot type files and the world config: defaults, overrides, errors with key paths.
#include <gtest/gtest.h>

#include <fstream>

#include "centibots/world/robot_type.hpp"
#include "centibots/world/world_config.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

const std::string kRobots = std::string(CENTIBOTS_SOURCE_DIR) + "/config/robots/";

TEST(WorldConfigFiles, ShippedRobotTypesLoadAndValidate) {
  const auto amigo = load_robot_type_file(kRobots + "amigobot.yaml");
  ASSERT_TRUE(amigo) << amigo.error();
  EXPECT_EQ(amigo->name, "amigobot");
  EXPECT_FALSE(amigo->laser.enabled);
  EXPECT_TRUE(amigo->camera.enabled);
  const auto pioneer = load_robot_type_file(kRobots + "pioneer2.yaml");
  ASSERT_TRUE(pioneer) << pioneer.error();
  EXPECT_TRUE(pioneer->laser.enabled);
  EXPECT_GT(pioneer->radius_m, amigo->radius_m);
}

TEST(WorldConfigFiles, BadFieldsAreNamedWithTheFile) {
  const std::string path = testing::TempDir() + "/bad_robot.yaml";
  {
    std::ofstream out(path);
    out << "base: pioneer2\nradius_m: -1\nlaser:\n  beam_count: zero\n  rnage_m: 3\n";
  }
  const auto t = load_robot_type_file(path);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().find(path + ": radius_m: must be > 0"), std::string::npos) << t.error();
  EXPECT_NE(t.error().find("laser.beam_count: expected an integer"), std::string::npos);
  EXPECT_NE(t.error().find("laser.rnage_m: unknown key"), std::string::npos);
  EXPECT_FALSE(load_robot_type_file(path + ".missing"));
}

TEST(WorldConfigFiles, WorldConfigReadsAndValidates) {
  const YAML::Node node = YAML::Load(
      "physics_hz: 20\ncongestion: false\nradio: {range_m: 30, max_walls: ~, cell_size_m: 3}\n"
      "base_stations: [{id: 7}, {id: 8, dx_m: 1.0}]\nooi: {x_m: 1.0, y_m: 2.0}\n");
  WorldConfig c;
  ConfigErrors errors;
  {
    ConfigReader r(node, "world", errors);
    read_world_config(r, c);
  }
  validate_world_config(c, "world", errors);
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_EQ(c.physics_hz, 20.0);
  EXPECT_FALSE(c.congestion);
  EXPECT_FALSE(c.radio.max_walls.has_value());
  ASSERT_EQ(c.base_stations.size(), 2U);
  EXPECT_EQ(c.base_stations[1].id, 8U);

  WorldConfig bad;
  bad.physics_hz = 0.0;
  bad.radio.cell_size_m = 50.0;
  bad.base_stations = {{3, 0, 0}, {3, 1, 0}};
  bad.ooi.x_m = 1.0;
  ConfigErrors e2;
  validate_world_config(bad, "world", e2);
  const std::string text = e2.to_string();
  EXPECT_NE(text.find("world.physics_hz"), std::string::npos);
  EXPECT_NE(text.find("world.radio.cell_size_m"), std::string::npos);
  EXPECT_NE(text.find("world.base_stations[1].id"), std::string::npos);
  EXPECT_NE(text.find("world.ooi.x_m"), std::string::npos);
  // create() refuses an invalid config with every problem listed.
  auto w = World::create({test::box_grid(50, 50), bad, 1});
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error().kind, WorldError::Kind::kBadConfig);
}

}  // namespace
}  // namespace centibots::world

namespace centibots::world {
namespace {

TEST(RobotTypes, BuiltInsStandWhenAbsentAndAMappingOverridesThem) {
  ConfigErrors errors;
  const auto absent = read_robot_types(YAML::Node(), "sim_world.robot_types", errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_DOUBLE_EQ(absent.at("amigobot").radius_m, amigobot().radius_m);
  EXPECT_DOUBLE_EQ(absent.at("pioneer2").radius_m, pioneer2().radius_m);
  const auto types = read_robot_types(YAML::Load("{pioneer2: {radius_m: 0.3}, big: {base: pioneer2, radius_m: 0.4}}"),
                                      "sim_world.robot_types", errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_DOUBLE_EQ(types.at("pioneer2").radius_m, 0.3);
  EXPECT_DOUBLE_EQ(types.at("big").radius_m, 0.4);
  EXPECT_EQ(types.at("big").name, "big");
}

TEST(RobotTypes, BadEntriesAreNamedWithTheirKeyPath) {
  ConfigErrors errors;
  (void)read_robot_types(YAML::Load("[1, 2]"), "sim_world.robot_types", errors);
  ASSERT_EQ(errors.all().size(), 1U);
  EXPECT_EQ(errors.all()[0].path, "sim_world.robot_types");
  ConfigErrors more;
  (void)read_robot_types(YAML::Load("{amigobot: {radius_m: -1}}"), "sim_world.robot_types", more);
  ASSERT_FALSE(more.empty());
  EXPECT_EQ(more.all()[0].path, "sim_world.robot_types.amigobot.radius_m");
}

}  // namespace
}  // namespace centibots::world
