// centibots_map_explore: maps a building from nothing with M simulated Pioneer mappers and
// writes DIR/map.yaml + map.png and DIR/frames/map_NNNN.png every --frame-period-s.
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "centibots/common/map_io.hpp"
#include "centibots/mapping/exploration.hpp"

namespace {

/// map_saver shades (254 free, 0 occupied, 205 unknown), image row 0 at the top.
cv::Mat to_image(const centibots::OccupancyGrid& g) {
  cv::Mat img(g.height(), g.width(), CV_8UC1);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const auto v = g.at({x, y});
      img.at<std::uint8_t>(g.height() - 1 - y, x) =
          v < 0 ? 205 : (v >= 50 ? 0 : 254);
    }
  }
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"In-process mapping run: mappers explore an unknown building"};
  std::string map_path, out_dir;
  centibots::mapping::ExplorationParams params;
  double frame_period_s = 30.0;
  std::optional<double> odometry_sigma;
  app.add_option("--map", map_path, "ground-truth map_server YAML")->required();
  app.add_option("--mappers", params.mapper_count, "number of mappers")->check(CLI::Range(1, 100));
  app.add_option("--seed", params.master_seed, "master seed");
  app.add_option("--time-limit-s", params.time_limit_s, "sim seconds")->check(CLI::PositiveNumber);
  app.add_option("--out", out_dir, "output folder (map + frames)");
  app.add_option("--frame-period-s", frame_period_s, "sim seconds between PNG frames")
      ->check(CLI::PositiveNumber);
  app.add_option("--odometry-sigma", odometry_sigma, "odometry noise per metre / per radian");
  CLI11_PARSE(app, argc, argv);

  auto truth = centibots::load_map_server(map_path);
  if (!truth) {
    std::cerr << "error: " << truth.error().to_string() << "\n";
    return 2;
  }
  params.odometry_sigma_per_m = odometry_sigma;
  int frame = 0;
  if (!out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(out_dir) / "frames", ec);
    if (ec) {
      std::cerr << "error: " << out_dir << ": " << ec.message() << "\n";
      return 2;
    }
    params.snapshot_period_s = frame_period_s;
    params.on_snapshot = [&](double, const centibots::OccupancyGrid& g) {
      char name[32];
      std::snprintf(name, sizeof(name), "map_%04d.png", frame++);
      cv::imwrite((std::filesystem::path(out_dir) / "frames" / name).string(), to_image(g));
    };
  }
  auto result = centibots::mapping::run_exploration(*truth, params);
  if (!result) {
    std::cerr << "error: " << result.error() << "\n";
    return 1;
  }
  if (!out_dir.empty()) {
    centibots::MapSaveOptions opt;
    opt.image_extension = "png";
    auto saved = centibots::save_map_server(result->map, out_dir + "/map.yaml", opt);
    if (!saved) {
      std::cerr << "error: " << saved.error().to_string() << "\n";
      return 1;
    }
  }
  const auto& q = result->quality;
  std::cout << "{\"mappers\": " << params.mapper_count << ", \"complete\": "
            << (result->complete ? "true" : "false") << ", \"time_s\": " << result->time_s
            << ", \"mapped_fraction\": " << q.mapped_fraction
            << ", \"wrong_fraction\": " << q.wrong_fraction
            << ", \"scans_fused\": " << result->scans_fused << ", \"frames\": " << frame << "}\n";
  return 0;
}
