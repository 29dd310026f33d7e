#pragma once
// Comparing a rendered picture with a baseline PNG (f3d's way): a missing baseline is
// written from the picture and the test fails, so a new baseline is always looked at.

#include <QString>

#include <cstdlib>
#include <filesystem>

#include "image.hpp"

namespace soilfabric::test {

/// Share of pixels whose largest channel difference exceeds `channel_tolerance` (0..1).
inline double differingPixelShare(const render::Image& a, const render::Image& b,
                                  int channel_tolerance) {
  std::size_t differing = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      const std::uint8_t* q = b.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        if (std::abs(int(p[c]) - int(q[c])) > channel_tolerance) {
          ++differing;
          break;
        }
      }
    }
  }
  return double(differing) / (double(a.width) * a.height);
}

/// Empty when `image` matches the baseline `name`.png in tests/render/baselines within
/// the tolerance (at most `max_share` of the pixels differ by more than
/// `channel_tolerance`); otherwise why not. A missing baseline (or
/// SOILFABRIC_UPDATE_BASELINES=1) writes it from `image` and reports that.
inline QString compareWithBaseline(const render::Image& image, const std::string& name,
                                   int channel_tolerance = 32, double max_share = 0.01) {
  const std::string dir = std::string(SOILFABRIC_SOURCE_DIR) + "/tests/render/baselines/";
  const std::string path = dir + name + ".png";
  const char* update = std::getenv("SOILFABRIC_UPDATE_BASELINES");
  if (!std::filesystem::exists(path) || (update && std::string(update) == "1")) {
    render::writePng(path, image);
    return QString("baseline %1 was missing or updated: written, look at it and commit it")
        .arg(QString::fromStdString(path));
  }
  const render::Image baseline = render::readPng(path);
  if (baseline.width != image.width || baseline.height != image.height)
    return QString("size %1x%2, baseline %3x%4")
        .arg(image.width)
        .arg(image.height)
        .arg(baseline.width)
        .arg(baseline.height);
  const double share = differingPixelShare(image, baseline, channel_tolerance);
  if (share > max_share) {
    const std::string actual =
        std::filesystem::temp_directory_path().string() + "/" + name + "-actual.png";
    render::writePng(actual, image);
    return QString("%1 % of the pixels differ from %2 (allowed %3 %); picture in %4")
        .arg(100 * share)
        .arg(QString::fromStdString(path))
        .arg(100 * max_share)
        .arg(QString::fromStdString(actual));
  }
  return {};
}

}  // namespace soilfabric::test
