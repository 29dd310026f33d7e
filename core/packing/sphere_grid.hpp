#pragma once
/// \file
/// A multi-level uniform grid of spheres for overlap queries with wide size ratios.
/// Spheres are binned by radius into levels (radii within a factor 2 per level); each
/// level has cells about one level-diameter wide, so a query visits a few cells per level
/// whatever the size ratio, instead of scanning fines through cells sized for the coarsest.

#include <cstdint>
#include <vector>

#include "common/huge_page_allocator.hpp"
#include "common/vec3.hpp"

namespace soilfabric {

class SphereGrid {
 public:
  /// A grid over the box [lo, hi] (m) for radii in [min_radius, max_radius] (m).
  /// Spheres may lie partly outside the box; their centres are clamped to edge cells.
  /// A level never has more than `max_cells_per_level` cells (its cells grow instead), so
  /// a scattered set cannot make the grid huge.
  SphereGrid(const Vec3& lo, const Vec3& hi, double min_radius, double max_radius,
             double max_cells_per_level = 4.0 * 1024 * 1024);

  /// Stores sphere `id` (ids are dense, 0..N-1, given in any order).
  void insert(std::int32_t id, const Vec3& centre, double radius);

  /// Calls `visit(id, its centre, its radius)` for every stored sphere whose centre may lie
  /// within `radius + (its radius)` of `centre` (a superset of the overlapping ones), in an
  /// order fixed by the insertions (the finest level first). Stops early when `visit` returns false; returns false
  /// then.
  template <typename Visit>
  bool forEachNear(const Vec3& centre, double radius, Visit&& visit) const {
    return forEachNearAbove(centre, radius, -1, visit);
  }

  /// The same for the stored spheres with an id above `above` only, as a search for pairs
  /// (i, j > i) wants. When the ids were inserted in increasing order, each cell's chain
  /// runs from the highest id down, and the search leaves a chain at the first id not
  /// above: the other half of the pairs costs nothing.
  template <typename Visit>
  bool forEachNearAbove(const Vec3& centre, double radius, std::int32_t above, Visit&& visit) const;

  /// Centre (m) and radius (m) of stored sphere `id`.
  const Vec3& centre(std::int32_t id) const { return stored_[static_cast<std::size_t>(id)].centre; }
  double radius(std::int32_t id) const { return stored_[static_cast<std::size_t>(id)].radius; }

  std::size_t levelCount() const { return levels_.size(); }

 private:
  struct Level {
    double max_radius = 0.0;  // largest radius this level holds (m)
    double per_cell = 0.0;    // 1 / cell edge (1/m): a product, where a division costs 10x more
    int nx = 1, ny = 1, nz = 1;
    std::vector<std::int32_t, HugePageAllocator<std::int32_t>> head;  // first sphere of each cell, -1 if none
    std::int64_t count = 0;
  };
  int levelOf(double radius) const;
  // Cell index of coordinate x (from the grid origin), clamped to the grid. Insertions
  // and queries index alike, so a query's cells cover every sphere it must see.
  static int clampIndex(double x, double per_cell, int n) {
    const double i = x * per_cell;  // clamp in double: far points must not overflow the int
    if (!(i >= 1.0)) return 0;      // also catches NaN
    return i >= n - 1 ? n - 1 : static_cast<int>(i);
  }

  Vec3 lo_;
  double top_radius_ = 0.0;
  std::vector<Level> levels_;
  // What a query reads of a sphere, side by side so that a visit costs one memory access.
  struct Stored {
    Vec3 centre;
    double radius;
  };
  // Read at random by every query: in huge pages (HugePageAllocator).
  std::vector<Stored, HugePageAllocator<Stored>> stored_;            // by id
  std::vector<std::int32_t, HugePageAllocator<std::int32_t>> next_;  // next sphere in the same cell
  std::int32_t last_id_ = -1;       // the last id inserted
  bool ascending_ = true;           // every id inserted above the ones before
};

template <typename Visit>
bool SphereGrid::forEachNearAbove(const Vec3& centre, double radius, std::int32_t above,
                                  Visit&& visit) const {
  // The finest level first: by number the fines are most of a graded soil's grains, so a
  // blocked trial meets its first overlap sooner (8-17 % fewer instructions in the
  // packing, docs/benchmarks.md).
  for (auto level_it = levels_.rbegin(); level_it != levels_.rend(); ++level_it) {
    const Level& level = *level_it;
    if (level.count == 0) continue;
    const double reach = radius + level.max_radius;
    const Vec3 a = centre.array() - reach - lo_.array();
    const Vec3 b = centre.array() + reach - lo_.array();
    const int x0 = clampIndex(a.x(), level.per_cell, level.nx),
              x1 = clampIndex(b.x(), level.per_cell, level.nx);
    const int y0 = clampIndex(a.y(), level.per_cell, level.ny),
              y1 = clampIndex(b.y(), level.per_cell, level.ny);
    const int z0 = clampIndex(a.z(), level.per_cell, level.nz),
              z1 = clampIndex(b.z(), level.per_cell, level.nz);
    for (int z = z0; z <= z1; ++z) {
      for (int y = y0; y <= y1; ++y) {
        const std::size_t row = (static_cast<std::size_t>(z) * level.ny + y) * level.nx;
        for (int x = x0; x <= x1; ++x) {
          for (std::int32_t id = level.head[row + x]; id >= 0; id = next_[id]) {
            if (id <= above) {
              if (ascending_) break;  // the rest of the chain is lower still
              continue;
            }
            const Stored& s = stored_[static_cast<std::size_t>(id)];
            if (!visit(id, s.centre, s.radius)) return false;
          }
        }
      }
    }
  }
  return true;
}

}  // namespace soilfabric
