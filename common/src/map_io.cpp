#include "centibots/common/map_io.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include "image_io.hpp"
#include <sstream>

namespace centibots {
namespace fs = std::filesystem;

std::string MapError::to_string() const {
  std::string out = file;
  if (!field.empty()) out += ": " + field;
  return out + ": " + message;
}

namespace {

MapError error(MapError::Kind kind, const std::string& file, const std::string& field,
               const std::string& message) {
  return MapError{kind, file, field, message};
}

std::string text_of(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// Reads a required number; appends nothing and returns false with `err` set on failure.
bool read_number(const YAML::Node& root, const std::string& yaml, const std::string& key,
                 double& out, MapError& err) {
  const YAML::Node n = root[key];
  if (!n) {
    err = error(MapError::Kind::kMissingField, yaml, key, "required field is missing");
    return false;
  }
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    err = error(MapError::Kind::kBadField, yaml, key, "expected a number, got '" + text_of(n) + "'");
    return false;
  }
  if (!std::isfinite(out)) {
    err = error(MapError::Kind::kBadField, yaml, key, "must be finite, got '" + text_of(n) + "'");
    return false;
  }
  return true;
}

bool read_negate(const YAML::Node& root, const std::string& yaml, bool& out, MapError& err) {
  const YAML::Node n = root["negate"];
  if (!n) {
    err = error(MapError::Kind::kMissingField, yaml, "negate", "required field is missing");
    return false;
  }
  // map_server writes 0/1; true/false is accepted as well.
  const std::string t = text_of(n);
  if (t == "0" || t == "false" || t == "False") {
    out = false;
  } else if (t == "1" || t == "true" || t == "True") {
    out = true;
  } else {
    err = error(MapError::Kind::kBadField, yaml, "negate", "must be 0 or 1, got '" + t + "'");
    return false;
  }
  return true;
}

}  // namespace

Expected<MapMetadata, MapError> read_map_metadata(const std::string& yaml_path) {
  using K = MapError::Kind;
  std::error_code ec;
  if (!fs::is_regular_file(yaml_path, ec)) {
    return unexpected(error(K::kFileNotFound, yaml_path, "", "no such file"));
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::ParserException& e) {
    return unexpected(error(K::kYamlSyntax, yaml_path, "", "YAML syntax error: " + e.msg +
                                                               " at line " +
                                                               std::to_string(e.mark.line + 1)));
  } catch (const YAML::Exception& e) {
    return unexpected(error(K::kYamlSyntax, yaml_path, "", "cannot read: " + e.msg));
  }
  if (!root.IsMap()) {
    return unexpected(error(K::kYamlSyntax, yaml_path, "", "expected a mapping of keys"));
  }
  MapMetadata m;
  MapError err;

  const YAML::Node image = root["image"];
  if (!image) return unexpected(error(K::kMissingField, yaml_path, "image", "required field is missing"));
  if (!image.IsScalar() || image.Scalar().empty()) {
    return unexpected(error(K::kBadField, yaml_path, "image", "expected a file name, got '" + text_of(image) + "'"));
  }
  fs::path img(image.Scalar());
  if (img.is_relative()) img = fs::path(yaml_path).parent_path() / img;
  m.image_path = img.lexically_normal().string();

  if (!read_number(root, yaml_path, "resolution", m.resolution_m, err)) return unexpected(err);
  if (m.resolution_m <= 0.0) {
    return unexpected(error(K::kBadField, yaml_path, "resolution",
                            "must be > 0, got " + text_of(root["resolution"])));
  }

  const YAML::Node origin = root["origin"];
  if (!origin) return unexpected(error(K::kMissingField, yaml_path, "origin", "required field is missing"));
  if (!origin.IsSequence() || origin.size() != 3) {
    return unexpected(error(K::kBadField, yaml_path, "origin",
                            "expected [x, y, yaw], got '" + text_of(origin) + "'"));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      m.origin[static_cast<Eigen::Index>(i)] = origin[i].as<double>();
    } catch (const YAML::Exception&) {
      return unexpected(error(K::kBadField, yaml_path, "origin[" + std::to_string(i) + "]",
                              "expected a number, got '" + text_of(origin[i]) + "'"));
    }
  }

  if (!read_negate(root, yaml_path, m.negate, err)) return unexpected(err);
  if (!read_number(root, yaml_path, "occupied_thresh", m.occupied_thresh, err)) return unexpected(err);
  if (!read_number(root, yaml_path, "free_thresh", m.free_thresh, err)) return unexpected(err);
  for (const auto& [key, v] : {std::pair<std::string, double>{"occupied_thresh", m.occupied_thresh},
                               {"free_thresh", m.free_thresh}}) {
    if (v < 0.0 || v > 1.0) {
      return unexpected(error(K::kBadField, yaml_path, key, "must be in [0, 1], got " + text_of(root[key])));
    }
  }
  if (m.free_thresh >= m.occupied_thresh) {
    return unexpected(error(K::kBadField, yaml_path, "free_thresh",
                            "must be < occupied_thresh (" + text_of(root["occupied_thresh"]) +
                                "), got " + text_of(root["free_thresh"])));
  }

  if (const YAML::Node mode = root["mode"]) {  // optional; map_server defaults to trinary
    const std::string t = text_of(mode);
    if (t == "trinary") m.mode = MapMode::kTrinary;
    else if (t == "scale") m.mode = MapMode::kScale;
    else if (t == "raw") m.mode = MapMode::kRaw;
    else {
      return unexpected(error(K::kBadField, yaml_path, "mode",
                              "must be one of trinary|scale|raw, got '" + t + "'"));
    }
  }
  return m;
}

OccupancyGrid grid_from_pixels(const unsigned char* pixels, int width, int height, int channels,
                               const MapMetadata& meta) {
  OccupancyGrid grid(width, height, meta.resolution_m, meta.origin.head<2>(), OccupancyGrid::kUnknown);
  grid.set_origin_yaw_rad(meta.origin.z());
  const bool has_alpha = channels == 2 || channels == 4;
  // ROS 1 keeps averaging alpha in trinary mode ("to preserve existing behavior").
  const int avg_channels = (meta.mode == MapMode::kTrinary || !has_alpha) ? channels : channels - 1;
  auto& data = grid.data();
  for (int j = 0; j < height; ++j) {
    const unsigned char* row = pixels + static_cast<std::size_t>(j) * static_cast<std::size_t>(width) *
                                            static_cast<std::size_t>(channels);
    const std::size_t out_row = static_cast<std::size_t>(height - 1 - j) * static_cast<std::size_t>(width);
    for (int i = 0; i < width; ++i) {
      const unsigned char* p = row + static_cast<std::size_t>(i) * static_cast<std::size_t>(channels);
      int sum = 0;
      for (int k = 0; k < avg_channels; ++k) sum += p[k];
      double shade = static_cast<double>(sum) / avg_channels;
      const bool opaque = !has_alpha || p[channels - 1] == 255;
      if (meta.negate) shade = 255.0 - shade;
      std::int8_t value = OccupancyGrid::kUnknown;
      if (meta.mode == MapMode::kRaw) {
        const long v = std::lround(shade);
        value = v <= 100 ? static_cast<std::int8_t>(v) : OccupancyGrid::kUnknown;
      } else {
        const double occ = (255.0 - shade) / 255.0;
        if (occ > meta.occupied_thresh) {
          value = OccupancyGrid::kOccupied;
        } else if (occ < meta.free_thresh) {
          value = OccupancyGrid::kFree;
        } else if (meta.mode == MapMode::kTrinary || !opaque) {
          value = OccupancyGrid::kUnknown;
        } else {
          const double ratio = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
          value = static_cast<std::int8_t>(1 + std::lround(98.0 * ratio));
        }
      }
      data[out_row + static_cast<std::size_t>(i)] = value;
    }
  }
  return grid;
}

Expected<OccupancyGrid, MapError> load_map_server(const std::string& yaml_path) {
  auto meta = read_map_metadata(yaml_path);
  if (!meta) return unexpected(meta.error());
  const std::string& img_path = meta->image_path;
  std::error_code ec;
  if (!fs::is_regular_file(img_path, ec)) {
    return unexpected(error(MapError::Kind::kFileNotFound, yaml_path, "image",
                            "image file '" + img_path + "' does not exist"));
  }
  std::string why;
  const auto img = image_io::read(img_path, why);
  if (!img) {
    return unexpected(error(MapError::Kind::kImageUnreadable, img_path, "",
                            "cannot decode image (" + why + "; named by " + yaml_path + " field 'image')"));
  }
  // libpng gives RGB(A), OpenCV gave BGR(A): the rules below average the colour channels
  // and read alpha last, so the order does not matter.
  return grid_from_pixels(img->pixels.data(), img->width, img->height, img->channels, *meta);
}

Expected<Saved, MapError> save_map_server(const OccupancyGrid& grid, const std::string& yaml_path,
                                          const MapSaveOptions& options) {
  using K = MapError::Kind;
  const std::string& ext = options.image_extension;
  if (ext != "pgm" && ext != "png") {
    return unexpected(error(K::kBadField, yaml_path, "image_extension", "must be pgm or png, got '" + ext + "'"));
  }
  if (options.mode == MapMode::kRaw) {
    return unexpected(error(K::kBadField, yaml_path, "mode", "saving in raw mode is not supported"));
  }
  if (options.mode == MapMode::kScale && ext != "png") {
    return unexpected(error(K::kBadField, yaml_path, "mode",
                            "scale mode needs png (unknown cells are stored as transparent pixels)"));
  }
  const fs::path yaml(yaml_path);
  const fs::path image = fs::path(yaml).replace_extension(ext);
  const int w = grid.width();
  const int h = grid.height();
  const bool scale = options.mode == MapMode::kScale;
  image_io::Image img{w, h, scale ? 4 : 1, {}};
  img.pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(img.channels));
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::int8_t v = grid.at({i, h - 1 - j});
      if (!scale) {
        // map_saver: free -> 254, occupied (>= occupied_thresh) -> 0, everything else 205.
        std::uint8_t px = 205;
        if (v >= 0 && v < options.free_thresh * 100.0) px = 254;
        else if (v >= 0 && v > options.occupied_thresh * 100.0) px = 0;
        img.pixels[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)] = px;
      } else {
        const auto grey = static_cast<std::uint8_t>(v < 0 ? 205 : std::lround(255.0 - v * 2.55));
        auto* p = &img.pixels[(static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)) * 4];
        p[0] = p[1] = p[2] = grey;
        p[3] = v < 0 ? 0 : 255;
      }
    }
  }
  if (!image_io::write(image.string(), img)) return unexpected(error(K::kWriteFailed, image.string(), "", "cannot write image"));

  std::ofstream out(yaml_path);
  if (!out) return unexpected(error(K::kWriteFailed, yaml_path, "", "cannot open for writing"));
  std::ostringstream s;
  s.precision(10);
  s << "image: " << image.filename().string() << "\n"
    << "resolution: " << grid.resolution_m() << "\n"
    << "origin: [" << grid.origin_m().x() << ", " << grid.origin_m().y() << ", "
    << grid.origin_yaw_rad() << "]\n"
    << "negate: 0\n"
    << "occupied_thresh: " << options.occupied_thresh << "\n"
    << "free_thresh: " << options.free_thresh << "\n"
    << "mode: " << (scale ? "scale" : "trinary") << "\n";
  out << s.str();
  out.close();
  if (!out) return unexpected(error(K::kWriteFailed, yaml_path, "", "write failed"));
  return Saved{};
}

}  // namespace centibots
