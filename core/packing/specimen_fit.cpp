#include "packing/specimen_fit.hpp"

#include <algorithm>
#include <limits>

namespace soilfabric {

namespace {

// Lowest grain bottom and highest grain top if centres are stretched by `s` about `mid`.
std::pair<double, double> surfaceExtent(const ParticleSet& ps, double mid, double s) {
  double bottom = std::numeric_limits<double>::max(), top = -bottom;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double z = mid + s * (ps.position[i].z() - mid);
    bottom = std::min(bottom, z - ps.radius[i]);
    top = std::max(top, z + ps.radius[i]);
  }
  return {bottom, top};
}

}  // namespace

ColumnFit fitColumnToContainer(ParticleSet& ps, const Container& container) {
  ColumnFit fit;
  if (ps.empty()) return fit;
  double low = std::numeric_limits<double>::max(), high = -low;
  for (const Vec3& p : ps.position) {
    low = std::min(low, p.z());
    high = std::max(high, p.z());
  }
  const double mid = 0.5 * (low + high);
  const auto [bottom, top] = surfaceExtent(ps, mid, 1.0);
  fit.grown_height = top - bottom;
  const double height = container.extent().z();
  fit.taller_than_container = fit.grown_height > height;
  if (!fit.taller_than_container && high > low) {
    // The surface span is convex in the stretch and fits at 1: bisect for the largest
    // stretch that still fits. Only z spacings grow, so no pair gets closer.
    double fits = 1.0, too_much = 1.0 + (height - fit.grown_height) / (high - low) + 1e-9;
    const auto span = [&](double s) {
      const auto [b, t] = surfaceExtent(ps, mid, s);
      return t - b;
    };
    while (span(too_much) <= height) too_much *= 2.0;
    for (int i = 0; i < 60; ++i) {
      const double s = 0.5 * (fits + too_much);
      (span(s) <= height ? fits : too_much) = s;
    }
    fit.stretch = fits;
  }
  const auto [b, t] = surfaceExtent(ps, mid, fit.stretch);
  const double shift = -0.5 * (b + t);
  for (Vec3& p : ps.position) p.z() = mid + fit.stretch * (p.z() - mid) + shift;
  fit.height = t - b;
  return fit;
}

}  // namespace soilfabric
