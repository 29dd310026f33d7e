#include "colour_maps.hpp"

#include <algorithm>
#include <cmath>

namespace soilfabric::render {

Rgb ColourMap::at(double t) const {
  if (stops_.size() == 1) return stops_.front();
  if (!(t > 0.0)) return stops_.front();  // also catches NaN
  if (t >= 1.0) return stops_.back();
  const double x = t * static_cast<double>(stops_.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  const double f = x - static_cast<double>(i);
  return blend(stops_[i], stops_[i + 1], f);
}

const ColourMap& sizeMap() {
  // Control colours sampled from viridis at 0, 0.25, 0.5, 0.75, 1.
  static const ColourMap map({{0.267, 0.005, 0.329},
                              {0.229, 0.322, 0.546},
                              {0.128, 0.567, 0.551},
                              {0.369, 0.789, 0.383},
                              {0.993, 0.906, 0.144}});
  return map;
}

const ColourMap& forceMap() {
  static const ColourMap map({{0.99, 0.88, 0.45},
                              {0.97, 0.55, 0.15},
                              {0.80, 0.15, 0.05},
                              {0.40, 0.0, 0.0},
                              {0.05, 0.0, 0.0}});
  return map;
}

const ColourMap& coordinationMap() {
  static const ColourMap map({{0.86, 0.88, 0.92}, {0.45, 0.62, 0.85}, {0.05, 0.20, 0.55}});
  return map;
}

Rgb blend(const Rgb& c, const Rgb& toward, double amount) {
  const double a = std::clamp(amount, 0.0, 1.0);
  return {c.r + a * (toward.r - c.r), c.g + a * (toward.g - c.g), c.b + a * (toward.b - c.b)};
}

std::array<std::uint8_t, 3> toBytes(const Rgb& c) {
  auto byte = [](double v) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
  };
  return {byte(c.r), byte(c.g), byte(c.b)};
}

}  // namespace soilfabric::render
