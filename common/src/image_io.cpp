#include "image_io.hpp"

#include <png.h>

#include <cctype>
#include <fstream>
#include <iterator>

namespace centibots::image_io {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Netpbm header token, skipping whitespace and # comments.
bool next_token(const std::vector<std::uint8_t>& d, std::size_t& at, long& value) {
  while (at < d.size()) {
    if (d[at] == '#') {
      while (at < d.size() && d[at] != '\n') ++at;
    } else if (std::isspace(d[at]) != 0) {
      ++at;
    } else {
      break;
    }
  }
  if (at >= d.size() || std::isdigit(d[at]) == 0) return false;
  value = 0;
  while (at < d.size() && std::isdigit(d[at]) != 0) {
    value = value * 10 + (d[at] - '0');
    if (value > 1'000'000'000L) return false;
    ++at;
  }
  return true;
}

std::optional<Image> read_pgm(const std::vector<std::uint8_t>& d, std::string& why) {
  const bool binary = d[1] == '5';
  std::size_t at = 2;
  long w = 0, h = 0, maxval = 0;
  if (!next_token(d, at, w) || !next_token(d, at, h) || !next_token(d, at, maxval) || w <= 0 || h <= 0 ||
      maxval <= 0 || maxval > 65535 || w * h > 400'000'000L) {
    why = "bad PGM header";
    return std::nullopt;
  }
  Image img{static_cast<int>(w), static_cast<int>(h), 1, {}};
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  img.pixels.resize(n);
  const auto scale = [maxval](long v) { return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval); };
  if (binary) {
    ++at;  // the single whitespace after maxval
    const std::size_t bytes = maxval > 255 ? 2 : 1;
    if (d.size() < at + n * bytes) {
      why = "PGM data shorter than its header says";
      return std::nullopt;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const long v = bytes == 1 ? d[at + i] : (d[at + 2 * i] << 8) | d[at + 2 * i + 1];
      img.pixels[i] = scale(std::min(v, maxval));
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      long v = 0;
      if (!next_token(d, at, v)) {
        why = "PGM data shorter than its header says";
        return std::nullopt;
      }
      img.pixels[i] = scale(std::min(v, maxval));
    }
  }
  return img;
}

std::optional<Image> read_png(const std::string& path, std::string& why) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    why = std::string("bad PNG: ") + png.message;
    return std::nullopt;
  }
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  const bool colour = (png.format & PNG_FORMAT_FLAG_COLOR) != 0;
  // Keep the file's own layout so that the map_server rules (average the colour channels,
  // alpha for scale mode) see what the file holds.
  png.format = colour ? (alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB) : (alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY);
  Image img{static_cast<int>(png.width), static_cast<int>(png.height),
            static_cast<int>(PNG_IMAGE_PIXEL_CHANNELS(png.format)), {}};
  img.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, img.pixels.data(), 0, nullptr) == 0) {
    why = std::string("bad PNG: ") + png.message;
    png_image_free(&png);
    return std::nullopt;
  }
  return img;
}

}  // namespace

std::optional<Image> read(const std::string& path, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = "cannot open";
    return std::nullopt;
  }
  const std::vector<std::uint8_t> head{std::istreambuf_iterator<char>(in), {}};
  if (head.size() >= 2 && head[0] == 'P' && (head[1] == '5' || head[1] == '2')) return read_pgm(head, why);
  if (head.size() >= 8 && png_sig_cmp(head.data(), 0, 8) == 0) return read_png(path, why);
  why = "neither PGM (P2/P5) nor PNG";
  return std::nullopt;
}

bool write(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) return false;
  if (ends_with(path, ".pgm")) {
    if (image.channels != 1) return false;
    std::ofstream out(path, std::ios::binary);
    out << "P5\n" << image.width << " " << image.height << "\n255\n";
    out.write(reinterpret_cast<const char*>(image.pixels.data()), static_cast<std::streamsize>(image.pixels.size()));
    return static_cast<bool>(out);
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  switch (image.channels) {
    case 1: png.format = PNG_FORMAT_GRAY; break;
    case 2: png.format = PNG_FORMAT_GA; break;
    case 3: png.format = PNG_FORMAT_RGB; break;
    case 4: png.format = PNG_FORMAT_RGBA; break;
    default: return false;
  }
  return png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(), 0, nullptr) != 0;
}

}  // namespace centibots::image_io
