#include "packing/packing_measures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "common/unit_draw.hpp"
#include "packing/sphere_grid.hpp"

namespace soilfabric {

double normalisedDistance(const Container& container, const Vec3& p) {
  const Vec3 half = 0.5 * container.extent();
  const double axial = std::abs(p.z()) / half.z();
  if (container.shape() == Container::Shape::Cylinder) {
    return std::max(std::hypot(p.x(), p.y()) / half.x(), axial);
  }
  return std::max({std::abs(p.x()) / half.x(), std::abs(p.y()) / half.y(), axial});
}

namespace {

SphereGrid gridOf(const ParticleSet& ps, const Container& container) {
  const auto [min_r, max_r] = std::minmax_element(ps.radius.begin(), ps.radius.end());
  SphereGrid grid(-0.5 * container.extent(), 0.5 * container.extent(), *min_r, *max_r);
  for (std::size_t i = 0; i < ps.size(); ++i)
    grid.insert(static_cast<std::int32_t>(i), ps.position[i], ps.radius[i]);
  return grid;
}

void measurePairs(const ParticleSet& ps, const SphereGrid& grid, PackingMeasures& m) {
  double log_ratio_sum = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3& p = ps.position[i];
    const double ri = ps.radius[i];
    const auto pair = [&](std::int32_t, const Vec3& pj, double rj) {
      const double gap = (pj - p).norm() - ri - rj;
      if (-gap > m.worst_overlap) {
        m.worst_overlap = -gap;
        m.worst_overlap_relative = -gap / std::min(ri, rj);
      }
      if (std::abs(gap) <= 1e-7 * (ri + rj)) {
        ++m.touching_pairs;
        log_ratio_sum += std::abs(std::log(ri / rj));
      }
      return true;
    };
    grid.forEachNearAbove(p, ri, static_cast<std::int32_t>(i), pair);
  }
  if (m.touching_pairs > 0)
    m.mean_abs_log_size_ratio = log_ratio_sum / static_cast<double>(m.touching_pairs);
  m.mean_coordination =
      2.0 * static_cast<double>(m.touching_pairs) / static_cast<double>(ps.size());
}

double sizeDistanceCorrelation(const ParticleSet& ps) {
  const double n = static_cast<double>(ps.size());
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    sx += ps.radius[i];
    sy += ps.position[i].norm();
  }
  const double mx = sx / n, my = sy / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double dx = ps.radius[i] - mx, dy = ps.position[i].norm() - my;
    sxy += dx * dy;
    sxx += dx * dx;
    syy += dy * dy;
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

// Void fractions by stratified sampling: one point drawn uniformly in each cell of a
// regular grid, from a fixed seed (deterministic). The expected fraction of points in the
// solid is then the true one for any region, however the grains are ordered. Points at
// the cells' centres are not: in a wall layer of equal grains, whose centres lie one
// radius from the wall, a grid spacing near one diameter put a whole plane of points
// through the first layer's centres (NG Cu 2.0 at 77k, 0.49 mm spacing and 0.47 mm
// grains: wall layer 0.355 against 0.395 integrated exactly; docs/benchmarks.md).
void measureProfile(const ParticleSet& ps, const SphereGrid& grid, const Container& container,
                    int shells, int samples, PackingMeasures& m) {
  const Vec3 size = container.extent();
  std::mt19937_64 jitter(0x5eedf00d);
  const double largest_diameter = 2.0 * *std::max_element(ps.radius.begin(), ps.radius.end());
  std::vector<std::int64_t> total(static_cast<std::size_t>(shells), 0),
      solid(static_cast<std::size_t>(shells), 0);
  std::int64_t core[2] = {0, 0}, shell[2] = {0, 0}, wall[2] = {0, 0};
  for (int iz = 0; iz < samples; ++iz) {
    for (int iy = 0; iy < samples; ++iy) {
      for (int ix = 0; ix < samples; ++ix) {
        // Drawn one by one: the order of a constructor's arguments is unspecified.
        Vec3 cell_point(ix, iy, iz);
        for (int axis = 0; axis < 3; ++axis) cell_point[axis] += unitDraw(jitter);
        const Vec3 p = (cell_point / samples - Vec3::Constant(0.5)).cwiseProduct(size);
        if (container.distanceToWall(p) < 0.0) continue;
        bool inside_solid = false;
        grid.forEachNear(p, 0.0, [&](std::int32_t, const Vec3& centre, double r) {
          inside_solid = (centre - p).squaredNorm() < r * r;
          return !inside_solid;
        });
        const double u = normalisedDistance(container, p);
        const auto bin =
            static_cast<std::size_t>(std::min(shells - 1, static_cast<int>(u * shells)));
        ++total[bin];
        solid[bin] += inside_solid;
        std::int64_t* region = container.distanceToWall(p) < largest_diameter ? wall
                               : u <= 0.5                                     ? core
                                                                              : shell;
        ++region[0];
        region[1] += inside_solid;
      }
    }
  }
  for (int b = 0; b < shells; ++b) {
    const auto i = static_cast<std::size_t>(b);
    m.profile.push_back(
        {static_cast<double>(b) / shells, static_cast<double>(b + 1) / shells,
         total[i] > 0 ? 1.0 - static_cast<double>(solid[i]) / static_cast<double>(total[i]) : 1.0});
  }
  const auto porosityOf = [](const std::int64_t* r) -> std::optional<double> {
    if (r[0] == 0) return std::nullopt;  // no sample point falls in the region
    return 1.0 - static_cast<double>(r[1]) / static_cast<double>(r[0]);
  };
  m.core_porosity = porosityOf(core);
  m.shell_porosity = porosityOf(shell);
  m.wall_layer_porosity = porosityOf(wall);
}

}  // namespace

PackingMeasures measurePacking(const ParticleSet& ps, const Container& container, int shells,
                               int samples_per_axis) {
  PackingMeasures m;
  double solid = 0.0;
  for (double r : ps.radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  m.porosity = 1.0 - solid / container.volume();
  if (ps.empty()) return m;
  const SphereGrid grid = gridOf(ps, container);
  measurePairs(ps, grid, m);
  m.size_distance_correlation = sizeDistanceCorrelation(ps);
  measureProfile(ps, grid, container, shells, samples_per_axis, m);
  return m;
}

}  // namespace soilfabric
