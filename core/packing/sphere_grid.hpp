#pragma once
/// \file
/// A multi-level uniform grid of spheres for overlap queries with wide size ratios.
/// Spheres are binned by radius into levels (radii within a factor 2 per level); each
/// level has cells about one level-diameter wide, so a query visits a few cells per level
/// whatever the size ratio, instead of scanning fines through cells sized for the coarsest.

#include <algorithm>
#include <bit>
#include <cstddef>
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
  /// order fixed by the insertions and the level order (coarsest level first, unless
  /// learnLevelOrder(), which also takes the rows of wide boxes from the centre out).
  /// Stops early when `visit` returns false; returns false then.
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

  /// For a search of every pair of stored spheres, each pair once: calls
  /// visit(id, its centre, its radius) for the stored spheres whose centre may lie within
  /// `extra` (m) plus both radii of stored sphere `self`'s centre, from `self`'s own
  /// level those with an id above `self`, and from the coarser levels all. A pair from two
  /// levels is met by the finer sphere, whose query spans a few of the coarser level's
  /// cells, where the coarser sphere's query would span many of the finer level's small
  /// ones. No early stop.
  template <typename Visit>
  void forEachPartner(std::int32_t self, double extra, Visit&& visit) const;

  /// Centre (m) and radius (m) of stored sphere `id`.
  const Vec3& centre(std::int32_t id) const { return stored_[static_cast<std::size_t>(id)].centre; }
  double radius(std::int32_t id) const { return stored_[static_cast<std::size_t>(id)].radius; }

  std::size_t levelCount() const { return levels_.size(); }

  /// From now on, a query visits the levels in the order that of late stopped queries of
  /// its size soonest: most stops per cell or sphere visited first (off at first: coarsest
  /// level first). A query that stops at its first overlap (a blocked trial of the packing)
  /// then meets it sooner. Where that is depends on the soil, the arrangement and the
  /// query's size: fines around a layer-wise front, the coarse grains that fill most of a
  /// discrete packing, and for a coarse query the fine levels' many small cells cost the
  /// most. Queries then write to the grid, so none may run concurrently. What a query
  /// visits does not change, only the order. Within a level, a query whose box is four
  /// or more cells deep (a coarse query in a fine level) then takes the rows of cells
  /// through its centre first.
  void learnLevelOrder() { learning_ = true; }

  /// The levels (0 the coarsest) in the order a query of radius `radius` (m) visits them.
  std::vector<int> levelOrderFor(double radius) const {
    const std::size_t row = (learning_ ? queryLevel(radius) : 0) * levels_.size();
    return {order_.begin() + static_cast<std::ptrdiff_t>(row),
            order_.begin() + static_cast<std::ptrdiff_t>(row + levels_.size())};
  }

 private:
  struct Level {
    double max_radius = 0.0;  // largest radius this level holds (m)
    double per_cell = 0.0;    // 1 / cell edge (1/m): a product, where a division costs 10x more
    int nx = 1, ny = 1, nz = 1;
    std::vector<std::int32_t, HugePageAllocator<std::int32_t>>
        head;  // first sphere of each cell, -1 if none
    std::int64_t count = 0;
  };
  int levelOf(double radius) const;
  struct Box {
    int x0, x1, y0, y1, z0, z1;  // a query's cells in one level, inclusive
  };
  // Visits the cells of `box` row by row (along x), the rows in order or, kOutwards,
  // from row (yc, zc) outwards; false if `visit` stopped the query.
  template <bool kOutwards, typename Visit>
  bool visitRows(const Level& level, const Box& box, int yc, int zc, std::int32_t above,
                 std::size_t query_level, std::uint8_t index, std::int64_t& work,
                 Visit& visit) const;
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
  // The order a query of size level q visits the levels in: order_[q * levels + i].
  mutable std::vector<std::uint8_t> order_;
  // learnLevelOrder(): per (query level, level), the cells and spheres that queries
  // visited in it and the queries that stopped in it; halved at each reordering to follow
  // the front.
  bool learning_ = false;
  mutable std::vector<double> work_, stops_;
  mutable std::vector<std::int64_t> stops_since_reorder_;  // per query level
  void learnStop(std::size_t query_level, std::uint8_t level, std::int64_t work) const;
  // The level whose radii a query's radius falls among, as levelOf() but from the
  // exponent bits of top / radius instead of a logarithm (every query asks): only the
  // choice of learned order depends on it.
  std::size_t queryLevel(double radius) const {
    const double ratio = top_radius_ / radius;
    if (!(ratio > 1.0)) return 0;
    const auto exponent =
        static_cast<std::size_t>((std::bit_cast<std::uint64_t>(ratio) >> 52) - 1023);
    return std::min(exponent, levels_.size() - 1);
  }
  // What a query reads of a sphere, side by side so that a visit costs one memory access.
  struct Stored {
    Vec3 centre;
    double radius;
  };
  // Read at random by every query: in huge pages (HugePageAllocator).
  std::vector<Stored, HugePageAllocator<Stored>> stored_;            // by id
  std::vector<std::int32_t, HugePageAllocator<std::int32_t>> next_;  // next sphere in the same cell
  std::int32_t last_id_ = -1;                                        // the last id inserted
  bool ascending_ = true;  // every id inserted above the ones before
};

template <typename Visit>
bool SphereGrid::forEachNearAbove(const Vec3& centre, double radius, std::int32_t above,
                                  Visit&& visit) const {
  const std::size_t query_level = learning_ ? queryLevel(radius) : 0;
  const std::uint8_t* order = order_.data() + query_level * levels_.size();
  for (std::size_t i = 0; i < levels_.size(); ++i) {
    const std::uint8_t index = order[i];
    const Level& level = levels_[index];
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
    std::int64_t work = 0;  // cells and spheres visited in this level
    const Box box{x0, x1, y0, y1, z0, z1};
    // A learning grid visits the rows of a wide box (a coarse query in a fine level) from
    // the query's centre outwards: a sphere in the way is likelier there than in the
    // box's corners, and a blocked trial stops at the first it meets.
    if (learning_ && z1 - z0 >= 3) {
      const int yc = clampIndex(centre.y() - lo_.y(), level.per_cell, level.ny);
      const int zc = clampIndex(centre.z() - lo_.z(), level.per_cell, level.nz);
      if (!visitRows<true>(level, box, yc, zc, above, query_level, index, work, visit))
        return false;
    } else if (!visitRows<false>(level, box, y0, z0, above, query_level, index, work, visit)) {
      return false;
    }
    if (learning_) work_[query_level * levels_.size() + index] += static_cast<double>(work);
  }
  return true;
}

template <typename Visit>
void SphereGrid::forEachPartner(std::int32_t self, double extra, Visit&& visit) const {
  const Stored& own = stored_[static_cast<std::size_t>(self)];
  const auto own_level = static_cast<std::size_t>(levelOf(own.radius));
  const auto go_on = [&](std::int32_t id, const Vec3& centre, double radius) {
    visit(id, centre, radius);
    return true;
  };
  for (std::size_t index = 0; index <= own_level; ++index) {
    const Level& level = levels_[index];
    if (level.count == 0) continue;
    const double reach = own.radius + extra + level.max_radius;
    const Vec3 a = own.centre.array() - reach - lo_.array();
    const Vec3 b = own.centre.array() + reach - lo_.array();
    const Box box{
        clampIndex(a.x(), level.per_cell, level.nx), clampIndex(b.x(), level.per_cell, level.nx),
        clampIndex(a.y(), level.per_cell, level.ny), clampIndex(b.y(), level.per_cell, level.ny),
        clampIndex(a.z(), level.per_cell, level.nz), clampIndex(b.z(), level.per_cell, level.nz)};
    std::int64_t work = 0;
    visitRows<false>(level, box, box.y0, box.z0, index == own_level ? self : -1, 0,
                     static_cast<std::uint8_t>(index), work, go_on);
  }
}

template <bool kOutwards, typename Visit>
bool SphereGrid::visitRows(const Level& level, const Box& box, int yc, int zc, std::int32_t above,
                           std::size_t query_level, std::uint8_t index, std::int64_t& work,
                           Visit& visit) const {
  const auto nth = [](int t, int first, int c) {
    if constexpr (kOutwards) return (t & 1) != 0 ? c + (t + 1) / 2 : c - t / 2;
    return first + t;
  };
  const int tz_end = kOutwards ? 2 * std::max(zc - box.z0, box.z1 - zc) + 1 : box.z1 - box.z0 + 1;
  const int ty_end = kOutwards ? 2 * std::max(yc - box.y0, box.y1 - yc) + 1 : box.y1 - box.y0 + 1;
  for (int tz = 0; tz < tz_end; ++tz) {
    const int z = nth(tz, box.z0, zc);
    if (kOutwards && (z < box.z0 || z > box.z1)) continue;
    for (int ty = 0; ty < ty_end; ++ty) {
      const int y = nth(ty, box.y0, yc);
      if (kOutwards && (y < box.y0 || y > box.y1)) continue;
      const std::size_t row = (static_cast<std::size_t>(z) * level.ny + y) * level.nx;
      for (int x = box.x0; x <= box.x1; ++x) {
        ++work;
        for (std::int32_t id = level.head[row + x]; id >= 0; id = next_[id]) {
          ++work;
          if (id <= above) {
            if (ascending_) break;  // the rest of the chain is lower still
            continue;
          }
          const Stored& s = stored_[static_cast<std::size_t>(id)];
          if (!visit(id, s.centre, s.radius)) {
            if (learning_) learnStop(query_level, index, work);
            return false;
          }
        }
      }
    }
  }
  return true;
}

}  // namespace soilfabric
