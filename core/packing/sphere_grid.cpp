#include "packing/sphere_grid.hpp"

#include <algorithm>
#include <cmath>

namespace soilfabric {

SphereGrid::SphereGrid(const Vec3& lo, const Vec3& hi, double min_radius, double max_radius,
                       double max_cells_per_level)
    : lo_(lo), top_radius_(max_radius) {
  const Vec3 size = (hi - lo).cwiseMax(Vec3::Constant(1e-300));
  double level_radius = max_radius;
  do {
    Level level;
    level.max_radius = level_radius;
    double cell = 2.0 * level_radius;  // m
    const double cells = (size / cell).array().ceil().prod();
    // Beyond the cap the level's cells grow: queries get slower, never wrong.
    if (cells > max_cells_per_level) cell *= std::cbrt(cells / max_cells_per_level);
    level.nx = std::max(1, static_cast<int>(std::ceil(size.x() / cell)));
    level.ny = std::max(1, static_cast<int>(std::ceil(size.y() / cell)));
    level.nz = std::max(1, static_cast<int>(std::ceil(size.z() / cell)));
    level.per_cell = 1.0 / cell;
    level.head.assign(static_cast<std::size_t>(level.nx) * level.ny * level.nz, -1);
    levels_.push_back(std::move(level));
    level_radius *= 0.5;
  } while (level_radius >= min_radius * (1.0 - 1e-12) && levels_.size() < 24);
  const std::size_t n = levels_.size();
  for (std::size_t q = 0; q < n; ++q) {
    for (std::size_t k = 0; k < n; ++k) order_.push_back(static_cast<std::uint8_t>(k));
  }
  work_.assign(n * n, 0.0);
  stops_.assign(n * n, 0.0);
  stops_since_reorder_.assign(n, 0);
}

int SphereGrid::levelOf(double radius) const {
  // Level k holds radii in (top / 2^(k+1), top / 2^k].
  const double ratio = top_radius_ / std::max(radius, 1e-300);
  const int k = ratio <= 1.0 ? 0 : static_cast<int>(std::floor(std::log2(ratio) + 1e-12));
  return std::min(k, static_cast<int>(levels_.size()) - 1);
}

void SphereGrid::learnStop(std::size_t query_level, std::uint8_t level, std::int64_t work) const {
  const std::size_t n = levels_.size(), row = query_level * n;
  stops_[row + level] += 1.0;
  work_[row + level] += static_cast<double>(work);
  constexpr std::int64_t kStopsPerReorder = 1024;
  if (++stops_since_reorder_[query_level] < kStopsPerReorder) return;
  stops_since_reorder_[query_level] = 0;
  const auto per_work = [&](std::uint8_t k) {
    return stops_[row + k] / std::max(work_[row + k], 1.0);
  };
  std::stable_sort(order_.begin() + static_cast<std::ptrdiff_t>(row),
                   order_.begin() + static_cast<std::ptrdiff_t>(row + n),
                   [&](std::uint8_t a, std::uint8_t b) { return per_work(a) > per_work(b); });
  for (std::size_t k = row; k < row + n; ++k) {
    stops_[k] *= 0.5;
    work_[k] *= 0.5;
  }
}

void SphereGrid::insert(std::int32_t id, const Vec3& centre, double radius) {
  const auto index = static_cast<std::size_t>(id);
  if (index >= next_.size()) {
    // Grow geometrically: ids usually arrive in order, one at a time.
    const std::size_t size = std::max(index + 1, 2 * next_.size());
    next_.resize(size, -1);
    stored_.resize(size);
  }
  stored_[index] = {centre, radius};
  if (id <= last_id_) ascending_ = false;
  last_id_ = id;
  Level& level = levels_[static_cast<std::size_t>(levelOf(radius))];
  if (radius > level.max_radius) level.max_radius = radius;  // only above the top radius
  const Vec3 p = centre - lo_;
  const std::size_t cell =
      (static_cast<std::size_t>(clampIndex(p.z(), level.per_cell, level.nz)) * level.ny +
       clampIndex(p.y(), level.per_cell, level.ny)) *
          level.nx +
      clampIndex(p.x(), level.per_cell, level.nx);
  next_[static_cast<std::size_t>(id)] = level.head[cell];
  level.head[cell] = id;
  ++level.count;
}

}  // namespace soilfabric
