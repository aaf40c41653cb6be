// generate_office: writes a seeded office floor as map_server files (YAML + PGM).
//   generate_office --seed 7 --out config/buildings/office.yaml [--config office.yaml]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "centibots/common/config.hpp"
#include "centibots/common/map_io.hpp"
#include "centibots/common/office_generator.hpp"

int main(int argc, char** argv) {
  using namespace centibots;
  CLI::App app{"Generate a seeded office floor as a ROS map_server map"};
  std::string out;
  std::string config_file;
  std::optional<std::uint64_t> seed;
  std::optional<double> width_m;
  std::optional<double> height_m;
  std::optional<double> resolution_m;
  app.add_option("--out", out, "output YAML path (the PGM is written beside it)")->required();
  app.add_option("--config", config_file, "YAML file whose 'office' mapping sets generator fields");
  app.add_option("--seed", seed, "generator seed");
  app.add_option("--width-m", width_m, "interior width, metres");
  app.add_option("--height-m", height_m, "interior height, metres");
  app.add_option("--resolution-m", resolution_m, "cell size, metres");
  MapSaveOptions save;
  app.add_option("--image", save.image_extension, "image format: pgm or png")
      ->check(CLI::IsMember({"pgm", "png"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "generate_office: " << e.what() << "\n";
    return 2;
  }
  OfficeGeneratorConfig cfg;
  ConfigErrors errors;
  if (!config_file.empty()) {
    std::string err;
    auto root = load_yaml_file(config_file, err);
    if (!root) {
      std::cerr << "generate_office: " << err << "\n";
      return 2;
    }
    ConfigReader top(*root, "", errors);
    ConfigReader r = top.child("office");
    read_config(r, cfg);
  }
  if (seed) cfg.seed = *seed;
  if (width_m) cfg.width_m = *width_m;
  if (height_m) cfg.height_m = *height_m;
  if (resolution_m) cfg.resolution_m = *resolution_m;
  validate(cfg, "office", errors);
  if (!errors.empty()) {
    std::cerr << "generate_office: " << errors.to_string() << "\n";
    return 2;
  }
  const OfficeFloor floor = generate_office(cfg);
  auto saved = save_map_server(floor.grid, out, save);
  if (!saved) {
    std::cerr << "generate_office: " << saved.error().to_string() << "\n";
    return 2;
  }
  std::printf("%s: %dx%d cells at %.2f m, %d rooms, %d open areas, %d clutter, free %.0f m2 "
              "(footprint %.0f m2), seed %llu\n",
              out.c_str(), floor.grid.width(), floor.grid.height(), cfg.resolution_m,
              floor.room_count, floor.open_area_count, floor.clutter_count, floor.free_area_m2,
              cfg.width_m * cfg.height_m, static_cast<unsigned long long>(cfg.seed));
  return 0;
}
