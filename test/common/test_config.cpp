#include <fstream>
#include <gtest/gtest.h>

#include "centibots/common/config.hpp"
#include "centibots/common/rng.hpp"

namespace centibots {
namespace {

struct RadioSection {
  double range_m = 30.0;
  int max_frame_bytes = 1400;
  std::optional<double> loss = std::nullopt;
};
struct DemoConfig {
  std::string name = "x";
  RadioSection radio;
};

DemoConfig read_demo(const YAML::Node& root, ConfigErrors& errors) {
  DemoConfig c;
  ConfigReader r(root, "", errors);
  r.get("name", c.name);
  auto radio = r.child("radio");
  radio.get("range_m", c.radio.range_m);
  radio.get("max_frame_bytes", c.radio.max_frame_bytes);
  radio.get("loss", c.radio.loss);
  radio.require(c.radio.range_m > 0, "range_m", "must be > 0, got " + std::to_string(c.radio.range_m));
  return c;
}

TEST(Config, DefaultsStayWhenKeysAbsent) {
  ConfigErrors errors;
  const auto c = read_demo(YAML::Load("{}"), errors);
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_EQ(c.radio.range_m, 30.0);
  EXPECT_FALSE(c.radio.loss.has_value());
}

TEST(Config, EveryErrorHasItsKeyPath) {
  ConfigErrors errors;
  read_demo(YAML::Load("{name: a, radio: {range_m: -1, max_frame_bytes: lots, colour: red}, extra: 1}"),
            errors);
  const auto text = errors.to_string();
  EXPECT_NE(text.find("radio.range_m: must be > 0"), std::string::npos) << text;
  EXPECT_NE(text.find("radio.max_frame_bytes: expected an integer, got 'lots'"), std::string::npos) << text;
  EXPECT_NE(text.find("radio.colour: unknown key"), std::string::npos) << text;
  EXPECT_NE(text.find("extra: unknown key"), std::string::npos) << text;
  EXPECT_EQ(errors.all().size(), 4U);
}

TEST(Config, NonMappingSectionIsAnError) {
  ConfigErrors errors;
  read_demo(YAML::Load("{radio: 3}"), errors);
  EXPECT_NE(errors.to_string().find("radio: expected a mapping"), std::string::npos);
}

TEST(Config, OverridesWriteNestedKeys) {
  YAML::Node root = YAML::Load("{radio: {range_m: 10}}");
  EXPECT_FALSE(apply_override(root, "radio.range_m=42.5").has_value());
  EXPECT_FALSE(apply_override(root, "radio.loss=0.1").has_value());
  EXPECT_FALSE(apply_override(root, "name=robot").has_value());
  ConfigErrors errors;
  const auto c = read_demo(root, errors);
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_DOUBLE_EQ(c.radio.range_m, 42.5);
  EXPECT_DOUBLE_EQ(*c.radio.loss, 0.1);
  EXPECT_EQ(c.name, "robot");
}

TEST(Config, MalformedOverridesAreRejected) {
  YAML::Node root = YAML::Load("{name: a}");
  EXPECT_TRUE(apply_override(root, "noequals").has_value());
  EXPECT_TRUE(apply_override(root, "=3").has_value());
  EXPECT_TRUE(apply_override(root, "name.sub=3").has_value());  // name is a scalar
  EXPECT_TRUE(apply_override(root, "a..b=3").has_value());
}

TEST(Config, MissingAndMalformedFilesSayWhere) {
  std::string error;
  EXPECT_FALSE(load_yaml_file("/nonexistent/x.yaml", error).has_value());
  EXPECT_NE(error.find("/nonexistent/x.yaml: cannot open"), std::string::npos);
  const std::string path = testing::TempDir() + "bad.yaml";
  { std::ofstream(path) << "a: [1, 2\nb: c\n"; }
  EXPECT_FALSE(load_yaml_file(path, error).has_value());
  EXPECT_NE(error.find("malformed YAML"), std::string::npos) << error;
  EXPECT_NE(error.find(path + ":"), std::string::npos) << error;
}

TEST(Rng, StreamsAreReproducibleAndIndependent) {
  auto a = make_rng(7, "world");
  auto b = make_rng(7, "world");
  auto c = make_rng(7, "radio");
  auto d = make_rng(8, "world");
  const auto va = a();
  EXPECT_EQ(va, b());
  EXPECT_NE(va, c());
  EXPECT_NE(va, d());
  EXPECT_NE(derive_seed(1, "robot", 1), derive_seed(1, "robot", 2));
}

}  // namespace
}  // namespace centibots
