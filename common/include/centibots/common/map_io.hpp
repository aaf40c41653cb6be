#pragma once
// ROS map_server files in and out, shared by every component (sim_world, map_publisher, spare).
// Semantics follow ROS 1 map_server (image_loader.cpp) and map_saver:
//   - `image` is resolved relative to the YAML file's folder unless absolute;
//   - a pixel's shade is the mean of its colour channels (alpha excluded, except in trinary
//     mode where ROS averages it in too); `negate` flips the shade;
//   - occ = (255 - shade) / 255; occ > occupied_thresh -> 100, occ < free_thresh -> 0;
//     otherwise -1 in trinary mode (or when the pixel's alpha is not opaque), and
//     1 + 98 * (occ - free_thresh) / (occupied_thresh - free_thresh) in scale mode;
//   - raw mode copies the shade: 0..100 as is, anything else (255 by convention) is unknown;
//   - image row 0 is the top of the map, grid row 0 the bottom.
// Errors name the file, the field and the problem, never a crash.
#include <Eigen/Core>
#include <string>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"

namespace centibots {

struct MapError {
  enum class Kind {
    kFileNotFound,      ///< the YAML or the image does not exist
    kYamlSyntax,        ///< the YAML does not parse
    kMissingField,      ///< a required field is absent
    kBadField,          ///< a field has the wrong type or an invalid value
    kImageUnreadable,   ///< the image exists but cannot be decoded
    kWriteFailed,       ///< saving failed (folder missing, disk full, ...)
  };
  Kind kind = Kind::kBadField;
  std::string file;     ///< the file concerned (YAML or image)
  std::string field;    ///< the YAML field concerned; empty when not about a field
  std::string message;  ///< what is wrong, e.g. "must be > 0, got -0.05"
  /// "file: field: message" (field omitted when empty).
  [[nodiscard]] std::string to_string() const;
};

enum class MapMode { kTrinary, kScale, kRaw };

/// The YAML half of a map_server map.
struct MapMetadata {
  std::string image_path;                                ///< resolved against the YAML folder
  double resolution_m = 0.05;                            ///< metres per cell
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();      ///< x_m, y_m, yaw_rad
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

/// Reads and validates the YAML only (every required field, thresholds in [0, 1] and
/// free_thresh < occupied_thresh, resolution > 0, origin of three numbers).
Expected<MapMetadata, MapError> read_map_metadata(const std::string& yaml_path);

/// Converts decoded pixels (row-major, row 0 at the top, `channels` bytes per pixel: 1 grey,
/// 2 grey+alpha, 3 RGB/BGR, 4 with alpha) to a grid per the rules above.
OccupancyGrid grid_from_pixels(const unsigned char* pixels, int width, int height, int channels,
                               const MapMetadata& meta);

/// Loads a map_server YAML + PGM/PNG map.
Expected<OccupancyGrid, MapError> load_map_server(const std::string& yaml_path);

struct MapSaveOptions {
  /// trinary: 254 free, 0 occupied, 205 unknown (map_saver's output); scale: intermediate
  /// occupancy values as grey; raw is not offered (viewers cannot show it).
  MapMode mode = MapMode::kTrinary;
  /// image file extension: "pgm" or "png"
  std::string image_extension = "pgm";
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

/// Nothing on success (Expected needs a value type).
struct Saved {};

/// Writes `yaml_path` and an image beside it (same stem). The YAML names the image by its
/// file name only, so the pair can be moved together.
Expected<Saved, MapError> save_map_server(const OccupancyGrid& grid, const std::string& yaml_path,
                                          const MapSaveOptions& options = {});

}  // namespace centibots
