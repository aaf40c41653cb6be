#pragma once
// Map images without OpenCV's imgcodecs: PGM (P2/P5) natively, PNG through libpng. imgcodecs
// drags GDAL, GDCM and PROJ into every process that reads a map — measured on a robot
// process: +40 MB RSS and twice the start-up CPU — and a robot must stay light (issue 2:
// 200 robot processes on 2 cores, RSS <= 20 MB each).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace centibots::image_io {

/// 8-bit pixels, row-major from the top row, `channels` interleaved (grey, grey+alpha,
/// RGB, RGBA).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> pixels;
};

/// nullopt with `why` set when the file is missing, not PGM/PNG, or corrupt. 16-bit
/// samples are scaled to 8 bits.
std::optional<Image> read(const std::string& path, std::string& why);
/// PGM for ".pgm" (grey only), PNG otherwise; false on failure.
bool write(const std::string& path, const Image& image);

}  // namespace centibots::image_io
