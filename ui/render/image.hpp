#pragma once
/// \file
/// An 8-bit RGB picture and its PNG files.

#include <cstdint>
#include <string>
#include <vector>

namespace soilfabric::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 bytes per pixel, top row first.
  std::uint8_t* pixel(int x, int y) { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
  }
};

/// Writes `image` as a PNG through a temporary file renamed on success. Throws Error if
/// it cannot be written (any previous file at `path` stays intact).
void writePng(const std::string& path, const Image& image);

/// Reads an RGB or RGBA PNG (alpha dropped). Throws InputError if `path` is missing or
/// not a PNG.
Image readPng(const std::string& path);

}  // namespace soilfabric::render
