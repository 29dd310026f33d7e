#include "packing/sequential_packing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <Eigen/Geometry>

#include "common/error.hpp"
#include "common/huge_page_allocator.hpp"
#include "common/number_format.hpp"
#include "common/unit_draw.hpp"
#include "packing/face_set.hpp"
#include "packing/front_queue.hpp"
#include "packing/packing_measures.hpp"
#include "packing/specimen_fit.hpp"
#include "packing/sphere_grid.hpp"
#include "packing/tangent_sphere.hpp"
#include "packing/trilateration.hpp"

namespace soilfabric {

namespace {

constexpr std::int32_t kNone = -1;
constexpr int kProgressEvery = 512;

// An open face of the front: three mutually touching spheres with the fourth sphere of
// their tetrahedron (the apex) on the closed side.
struct Face {
  std::array<std::int32_t, 3> v{};
  std::int32_t apex = kNone;
  double priority = 0.0;  // complete mode: its place in the front order (frontOrder)
  // Two spheres that blocked the face's last trial (kNone if not two): while both block a
  // finer trial too, its outcome is known without a grid query.
  std::array<std::int32_t, 2> blocked_by{kNone, kNone};
};

// A uniformly random rotation from the next three draws of `rng`.
Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  // Uniform random unit quaternion (Shoemake).
  const double u1 = unitDraw(rng), u2 = unitDraw(rng), u3 = unitDraw(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(
      b * std::cos(2 * std::numbers::pi * u3), a * std::sin(2 * std::numbers::pi * u2),
      a * std::cos(2 * std::numbers::pi * u2), b * std::sin(2 * std::numbers::pi * u3));
  return q.normalized().toRotationMatrix();
}

// What stands in the way of a trial position.
struct Check {
  bool inside = true;
  int blockers = 0;                                   // spheres overlapped (counting stops at 2)
  std::array<std::int32_t, 2> blocker{kNone, kNone};  // the first two found
  int walls_crossed = 0;      // plane walls crossed; the curved side counts 2
  std::int32_t wall = kNone;  // the crossed plane wall's obstacle id
  bool ok() const { return inside && blockers == 0; }
  // Exactly one thing in the way: a sphere, or a plane wall.
  std::int32_t singleObstacle() const {
    if (blockers == 1 && walls_crossed == 0) return blocker[0];
    if (blockers == 0 && walls_crossed == 1) return wall;
    return kNone;
  }
};

class Packer {
 public:
  // Packs into `container`; the front is ordered by distances in the shape of `metric`
  // (the real container when growing in a taller column).
  Packer(const ParticleList& list, const Container& container, double density,
         const PackingOptions& options, const Container& metric)
      : list_(list),
        container_(container),
        metric_(metric),
        density_(density),
        options_(options),
        grid_(-0.5 * container.extent(), 0.5 * container.extent(), smallestRadius(list),
              largestRadius(list)) {
    for (const IntervalCount& c : list.intervals) {
      remaining_.push_back(c.count);
      radius_.push_back(0.5 * c.interval.d);
    }
    total_ = list.total_count;
    for (const IntervalCount& c : list.intervals)
      total_mass_ += static_cast<double>(c.count) * c.particle_mass;
    findIntervalsLeft();
    buildWalls();
    grid_.learnLevelOrder();
    // A quarter of the finest diameter: against the exact distance order the porosity as
    // grown moved by -0.022 to +0.004 (docs/benchmarks.md); thicker bands pack looser.
    constexpr double kBandOfFinestDiameter = 0.25;
    band_per_u_ =
        0.5 * metric_.extent().minCoeff() / (kBandOfFinestDiameter * 2.0 * smallestRadius(list));
    result_.particles.reserve(static_cast<std::size_t>(total_));
    // The seed opens four faces, every later sphere at most three: no copy as it grows.
    faces_.reserve(4 + 3 * static_cast<std::size_t>(total_));
  }

  PackingResult run() {
    placeSeed();
    if (options_.fill == PackingFill::Original) {
      runFifo();
    } else {
      runOrdered();
    }
    finish();
    return std::move(result_);
  }

 private:
  static double largestRadius(const ParticleList& l) {
    for (const IntervalCount& c : l.intervals) {
      if (c.count > 0) return 0.5 * c.interval.d;
    }
    return 1.0;
  }
  static double smallestRadius(const ParticleList& l) {
    for (auto it = l.intervals.rbegin(); it != l.intervals.rend(); ++it) {
      if (it->count > 0) return 0.5 * it->interval.d;
    }
    return 1.0;
  }

  // --- supply of unplaced particles, coarsest interval first ---
  // Asked several times per face: the coarsest and finest intervals left are kept up to date
  // by take(), and only a search past them scans.
  int largestRemaining(int from = 0) const {
    if (from <= coarsest_left_) return coarsest_left_;
    for (int k = from; k <= finest_left_; ++k) {
      if (remaining_[static_cast<std::size_t>(k)] > 0) return k;
    }
    return kNone;
  }

  // The size a face is offered first: the largest unplaced one, except that complete
  // discrete packing skips an interval that is ahead of the specimen's growth (a larger
  // share of its particles placed than the share of the list's mass placed). Largest
  // first alone uses the coarse grains up around the seed: the core packed denser than
  // the shell grown from the fines left over, with size falling off with distance
  // (docs/packing.md, "Discrete: coarse grains spread with the growth").
  int offeredInterval() const {
    if (options_.fill != PackingFill::Complete || options_.arrangement != Arrangement::Discrete)
      return largestRemaining();
    const double grown = placed_mass_ / std::max(total_mass_, 1e-300);
    for (int k = 0; k < static_cast<int>(remaining_.size()); ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (remaining_[i] == 0) continue;
      const double done =
          1.0 - static_cast<double>(remaining_[i]) / static_cast<double>(list_.intervals[i].count);
      if (done <= grown) return k;
    }
    return largestRemaining();
  }

  int smallestRemaining() const { return finest_left_; }

  // `count` particles of `interval` leave the supply (return to it if negative).
  void take(int interval, std::int64_t count = 1) {
    std::int64_t& left = remaining_[static_cast<std::size_t>(interval)];
    const bool was_empty = left == 0;
    left -= count;
    if ((left == 0) != was_empty) findIntervalsLeft();
  }
  void findIntervalsLeft() {
    coarsest_left_ = finest_left_ = kNone;
    for (int k = 0; k < static_cast<int>(remaining_.size()); ++k) {
      if (remaining_[static_cast<std::size_t>(k)] == 0) continue;
      if (coarsest_left_ == kNone) coarsest_left_ = k;
      finest_left_ = k;
    }
  }

  // --- geometry checks ---
  // From the grid, which keeps centre and radius side by side: one memory access for both.
  const Vec3& centre(std::int32_t id) const { return grid_.centre(id); }
  double radius(std::int32_t id) const { return grid_.radius(id); }
  Sphere sphere(std::int32_t id) const { return {centre(id), radius(id)}; }

  // Face members are obstacle ids: >= 0 a placed sphere, < 0 container wall -1-w.
  static bool isWall(std::int32_t id) { return id < 0; }
  static int wallIndex(std::int32_t id) { return -1 - id; }
  static std::int32_t wallId(int wall) { return -1 - wall; }

  Obstacle obstacle(std::int32_t id) const {
    if (!isWall(id)) return Obstacle::sphere(centre(id), radius(id));
    const Wall& w = walls_[static_cast<std::size_t>(wallIndex(id))];
    return Obstacle::plane(w.point, w.inward);
  }

  // The container's plane walls, and whether its curved side (a cylinder) exists.
  struct Wall {
    Vec3 point, inward;
  };
  void buildWalls() {
    const Vec3 half = 0.5 * container_.extent();
    const int axes_from = container_.shape() == Container::Shape::Box ? 0 : 2;
    for (int axis = axes_from; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        Vec3 point = Vec3::Zero(), inward = Vec3::Zero();
        point[axis] = sign * half[axis];
        inward[axis] = -sign;
        walls_.push_back({point, inward});
      }
    }
  }

  // Whether a sphere (p, r) is free: inside the container and overlapping no placed sphere
  // (check().ok(), without counting what is in the way). A sphere found in the way goes to
  // `blocker`, else it is kNone.
  bool fits(const Vec3& p, double r, std::int32_t& blocker) const {
    blocker = kNone;
    if (!container_.containsSphere(p, r, options_.overlap_tolerance * r)) return false;
    return grid_.forEachNear(p, r, [&](std::int32_t id, const Vec3& other, double other_radius) {
      if (!overlaps(other, other_radius, p, r)) return true;
      blocker = id;
      return false;
    });
  }

  Check check(const Vec3& p, double r) const {
    Check c;
    const double slack = options_.overlap_tolerance * r;
    if (!container_.containsSphere(p, r, slack)) {
      c.inside = false;
      for (std::size_t w = 0; w < walls_.size(); ++w) {
        if (walls_[w].inward.dot(p - walls_[w].point) < r - slack) {
          ++c.walls_crossed;
          c.wall = wallId(static_cast<int>(w));
        }
      }
      // A cylinder's curved side is no plane: never repaired by a wall contact.
      if (container_.shape() == Container::Shape::Cylinder &&
          0.5 * container_.extent().x() - std::hypot(p.x(), p.y()) < r - slack) {
        c.walls_crossed += 2;
      }
    }
    grid_.forEachNear(p, r, [&](std::int32_t id, const Vec3& other, double other_radius) {
      if (overlaps(other, other_radius, p, r)) {
        c.blocker[static_cast<std::size_t>(c.blockers)] = id;
        ++c.blockers;
        if (c.blockers > 1) return false;
      }
      return true;
    });
    return c;
  }

  // What check() says of a trial that two spheres block, whatever else does.
  static Check twoBlockers(const std::array<std::int32_t, 2>& blockers) {
    Check c;
    c.blockers = 2;
    c.blocker = blockers;
    return c;
  }

  // Whether a sphere (p, r) overlaps one of `spheres` (ids, kNone for none).
  bool blockedBy(const std::array<std::int32_t, 2>& spheres, const Vec3& p, double r) const {
    for (std::int32_t id : spheres) {
      if (id != kNone && overlaps(id, p, r)) return true;
    }
    return false;
  }

  // Whether a sphere (p, r) overlaps placed sphere `id` beyond the tolerance.
  bool overlaps(std::int32_t id, const Vec3& p, double r) const {
    return overlaps(centre(id), radius(id), p, r);
  }
  // Whether spheres (c, rc) and (p, r) overlap beyond the tolerance.
  bool overlaps(const Vec3& c, double rc, const Vec3& p, double r) const {
    const double reach = r + rc;
    const double allowed = options_.overlap_tolerance * std::min(r, rc);
    return (c - p).squaredNorm() < (reach - allowed) * (reach - allowed);
  }

  // The centre of a sphere of radius r on `face`, on the side away from its apex.
  bool candidate(const std::array<std::int32_t, 3>& v, std::int32_t apex, double r,
                 Vec3& out) const {
    std::array<Vec3, 2> solutions;
    if (tangentCentres({obstacle(v[0]), obstacle(v[1]), obstacle(v[2])}, r, solutions) == 0) {
      return false;
    }
    out = awayFrom(apex, solutions);
    return true;
  }

  // candidate() for a face of three spheres whose frame is already known.
  bool candidateOn(const FaceTrilateration& face, std::int32_t apex, double r, Vec3& out) const {
    const Trilateration t = face.at(r);
    if (!t.found()) return false;
    out = awayFrom(apex, {t.above, t.below});
    return true;
  }

  // The side of a face's plane away from its apex, where all its candidates lie: +1 above,
  // -1 below, 0 when the apex is so close to the plane that rounding could decide
  // awayFrom()'s comparison (which then decides, as for a single trial).
  int awaySide(const FaceTrilateration& face, std::int32_t member, std::int32_t apex) const {
    if (apex == kNone) return +1;  // awayFrom() takes the first solution, `above`
    constexpr double kClearly = 1e-3;
    if (isWall(apex)) {
      const double towards =
          walls_[static_cast<std::size_t>(wallIndex(apex))].inward.dot(face.normal());
      return std::abs(towards) > kClearly ? (towards > 0.0 ? +1 : -1) : 0;
    }
    const Vec3 to_apex = centre(apex) - centre(member);
    const double height = face.normal().dot(to_apex);
    return height * height > kClearly * kClearly * to_apex.squaredNorm() ? (height < 0.0 ? +1 : -1)
                                                                         : 0;
  }

  // Of two mirror solutions, the one on the far side from `apex` (sphere or wall).
  Vec3 awayFrom(std::int32_t apex, const std::array<Vec3, 2>& s) const {
    if (apex == kNone) return s[0];
    if (isWall(apex)) {
      const Wall& w = walls_[static_cast<std::size_t>(wallIndex(apex))];
      return w.inward.dot(s[0] - s[1]) >= 0.0 ? s[0] : s[1];
    }
    return (s[0] - centre(apex)).squaredNorm() >= (s[1] - centre(apex)).squaredNorm() ? s[0] : s[1];
  }

  // Complete layer-wise packing grows in layers: a new sphere must sit within a few of its
  // diameters of the outermost placed centre, so fines do not seep back into the pockets
  // of the coarse core (which would make the packing discrete).
  bool inLayerWiseSkin(const Vec3& p, double r) const {
    if (options_.fill != PackingFill::Complete || options_.arrangement != Arrangement::LayerWise)
      return true;
    constexpr double kSkinDiameters = 3.0;
    const double skin = kSkinDiameters * 2.0 * r / (0.5 * metric_.extent().minCoeff());
    return normalisedDistance(metric_, p) >= front_u_ - skin;
  }

  // --- placing ---
  std::int32_t place(const Vec3& p, int interval) {
    const auto id = static_cast<std::int32_t>(result_.particles.size());
    result_.particles.add(p, radius_[static_cast<std::size_t>(interval)], density_, interval);
    grid_.insert(id, p, radius_[static_cast<std::size_t>(interval)]);
    front_u_ = std::max(front_u_, normalisedDistance(metric_, p));
    take(interval);
    placed_mass_ += list_.intervals[static_cast<std::size_t>(interval)].particle_mass;
    ++placed_;
    if (placed_ % kProgressEvery == 0) {
      if (options_.progress)
        options_.progress(
            static_cast<double>(placed_) / static_cast<double>(std::max<std::int64_t>(total_, 1)),
            placed_);
      if (options_.placed) options_.placed(result_.particles);
      if (options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed))
        cancelled_ = true;
    }
    return id;
  }

  // A sphere placed on base face (a, b, c): that face closes, three new ones open.
  void openFacesAround(std::int32_t n, const std::array<std::int32_t, 3>& base) {
    closed_.insert(base);
    const auto [a, b, c] = base;
    addFace({a, b, n}, c);
    addFace({b, c, n}, a);
    addFace({a, c, n}, b);
  }

  // Where a face is: the mean of its contact points (sphere-sphere and sphere-wall), so a
  // face of a coarse grain and two fines sits by the fines, not at the coarse centre.
  Vec3 faceLocation(const std::array<std::int32_t, 3>& v) const {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        std::int32_t a = v[static_cast<std::size_t>(i)], b = v[static_cast<std::size_t>(j)];
        if (isWall(a) && isWall(b)) continue;
        if (isWall(a)) std::swap(a, b);
        if (isWall(b)) {
          const Wall& w = walls_[static_cast<std::size_t>(wallIndex(b))];
          sum += centre(a) - radius(a) * w.inward;
        } else {
          const Vec3 ab = centre(b) - centre(a);
          sum += centre(a) + radius(a) / (radius(a) + radius(b)) * ab;
        }
        ++count;
      }
    }
    return sum / count;
  }

  // Complete mode takes the faces by their distance from the centre, in bands a fraction
  // of the finest grain thick, and within a band along a Morton curve through the
  // container: consecutive faces are neighbours, whose spheres and cells are still in
  // the cache (taking them by exact distance jumps around the whole front, which for a
  // million grains is far larger than the cache). The value: band + curve position / 2^30.
  double frontOrder(const Vec3& location) const {
    const double u = normalisedDistance(metric_, location);
    const Vec3 q = (location.cwiseQuotient(container_.extent()) + Vec3::Constant(0.5))
                       .cwiseMax(0.0)
                       .cwiseMin(1.0 - 1e-9);
    constexpr int kBits = 10;  // per axis: cells of 1/1024 of the container
    // Bit b of x, y, z goes to bit 3b, 3b+1, 3b+2.
    const auto spread = [](double unit) {
      auto v = static_cast<std::uint32_t>(unit * (1 << kBits));
      v = (v | v << 16) & 0x030000FFu;
      v = (v | v << 8) & 0x0300F00Fu;
      v = (v | v << 4) & 0x030C30C3u;
      return (v | v << 2) & 0x09249249u;
    };
    const std::uint32_t morton = spread(q.x()) | spread(q.y()) << 1 | spread(q.z()) << 2;
    return std::floor(u * band_per_u_) + static_cast<double>(morton) * 0x1.0p-30;
  }

  void addFace(const std::array<std::int32_t, 3>& v, std::int32_t apex) {
    Face f{v, apex, 0.0};
    if (options_.fill == PackingFill::Complete) f.priority = frontOrder(faceLocation(v));
    const auto index = static_cast<std::int32_t>(faces_.size());
    faces_.push_back(f);
    if (options_.fill == PackingFill::Original) {
      fifo_.push_back(index);
    } else {
      heap_.push({f.priority, index});
    }
  }

  void placeSeed() {
    std::array<int, 4> k{};
    std::array<double, 4> r{};
    int count = 0;
    for (; count < 4; ++count) {
      k[static_cast<std::size_t>(count)] = largestRemaining();
      if (k[static_cast<std::size_t>(count)] == kNone) break;
      take(k[static_cast<std::size_t>(count)]);
      r[static_cast<std::size_t>(count)] =
          radius_[static_cast<std::size_t>(k[static_cast<std::size_t>(count)])];
    }
    for (int i = 0; i < count; ++i) take(k[static_cast<std::size_t>(i)], -1);
    if (count == 0) return;
    // Build the seed in a local frame: a touching chain, triangle, tetrahedron.
    std::array<Vec3, 4> p{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    if (count > 1) p[1] = Vec3(r[0] + r[1], 0, 0);
    if (count > 2) {
      const double a = r[0] + r[2], b = r[1] + r[2], d = r[0] + r[1];
      const double x = (a * a - b * b + d * d) / (2 * d);
      p[2] = Vec3(x, std::sqrt(std::max(a * a - x * x, 0.0)), 0);
    }
    if (count > 3)
      p[3] = trilaterate({Sphere{p[0], r[0]}, Sphere{p[1], r[1]}, Sphere{p[2], r[2]}}, r[3]).above;
    Vec3 mean = Vec3::Zero();
    for (int i = 0; i < count; ++i) mean += p[static_cast<std::size_t>(i)];
    mean /= count;
    // The seed's orientation is random; in a container only a little wider than the
    // seed, some orientations fit and others do not: the first of a few that fits.
    constexpr int kSeedOrientations = 1000;
    std::mt19937_64 rng(options_.seed);
    std::array<Vec3, 4> q;
    bool fits = false;
    for (int attempt = 0; attempt < kSeedOrientations && !fits; ++attempt) {
      const Eigen::Matrix3d rotation = randomRotation(rng);
      fits = true;
      for (int i = 0; i < count && fits; ++i) {
        const auto s = static_cast<std::size_t>(i);
        q[s] = rotation * (p[s] - mean);
        fits = container_.containsSphere(q[s], r[s]);
      }
    }
    if (!fits) {
      throw InputError::field("specimen.container", container_.describe(),
                              "too small for the seed tetrahedron of the four largest grains "
                              "(d " +
                                  formatShort(2 * r[0]) + " m) in any orientation; enlarge it");
    }
    for (int i = 0; i < count; ++i)
      place(q[static_cast<std::size_t>(i)], k[static_cast<std::size_t>(i)]);
    if (count == 4) {
      addFace({0, 1, 2}, 3);
      addFace({0, 1, 3}, 2);
      addFace({0, 2, 3}, 1);
      addFace({1, 2, 3}, 0);
    }
  }

  // The overlap rule: blocked by exactly one obstacle, re-place the new sphere to touch
  // that obstacle and two members of the face (of the choices, the one nearest the
  // first trial that is free). Layer-wise uses it with spheres (the published rule);
  // complete mode also with plane walls, so spheres settle against the container.
  bool tryNextToObstacle(const Face& f, std::int32_t blocker, int k, const Vec3& first_try) {
    const double r = radius_[static_cast<std::size_t>(k)];
    const std::array<std::array<int, 3>, 3> pairs = {{{0, 1, 2}, {1, 2, 0}, {0, 2, 1}}};
    struct Option {
      Vec3 centre;
      std::array<std::int32_t, 3> base;
      std::int32_t third;  // the face member the new sphere is not placed on
      double distance;     // squared, from the first trial
    };
    std::array<Option, 6> options;
    std::size_t count = 0;
    for (const auto& pr : pairs) {
      const std::array<std::int32_t, 3> base = {f.v[static_cast<std::size_t>(pr[0])],
                                                f.v[static_cast<std::size_t>(pr[1])], blocker};
      if (isWall(base[0]) && isWall(base[1]) && isWall(base[2])) continue;
      if (closed_.contains(base)) continue;  // that face is already interior
      std::array<Vec3, 2> solutions;
      if (tangentCentres({obstacle(base[0]), obstacle(base[1]), obstacle(base[2])}, r, solutions) ==
          0)
        continue;
      for (const Vec3& p : solutions)
        options[count++] = {p, base, f.v[static_cast<std::size_t>(pr[2])],
                            (p - first_try).squaredNorm()};
    }
    // Nearest first (ties in the order found): the first free one is the choice, and the
    // farther ones need no grid query.
    // (An insertion sort: stable, and for six no buffer to allocate as std::stable_sort's.)
    for (std::size_t i = 1; i < count; ++i) {
      for (std::size_t j = i; j > 0 && options[j].distance < options[j - 1].distance; --j)
        std::swap(options[j], options[j - 1]);
    }
    const Option* chosen = nullptr;
    // The face's third member is the likeliest to be in the way, then what blocked the
    // options before (they lie close together): one distance each first.
    std::array<std::int32_t, 2> recent{kNone, kNone};
    for (std::size_t i = 0; i < count && chosen == nullptr; ++i) {
      const Option& o = options[i];
      if (!isWall(o.third) && overlaps(o.third, o.centre, r)) continue;
      if (blockedBy(recent, o.centre, r)) continue;
      std::int32_t found = kNone;
      if (fits(o.centre, r, found)) {
        chosen = &o;
      } else if (found != kNone) {
        recent = {found, recent[0]};
      }
    }
    if (chosen == nullptr) return false;
    openFacesAround(place(chosen->centre, k), chosen->base);
    ++result_.placed_by_overlap_rule;
    return true;
  }

  // Discrete fallback: finer intervals on the same face, then the face's constriction.
  // `blocker` is a sphere that blocked the coarser trial (or kNone): the next, slightly
  // smaller trial usually overlaps it or the last sphere to block, which one distance each
  // tells without a grid query.
  // `face` is the face's frame when its members are three spheres, else null.
  bool tryFiner(const Face& f, const FaceTrilateration* face, int from, std::int32_t blocker) {
    std::array<std::int32_t, 2> recent{blocker, kNone};
    // Many sizes on one face: each only its solution on the known side.
    const int away = face ? awaySide(*face, f.v[0], f.apex) : 0;
    for (int k = largestRemaining(from); k != kNone; k = largestRemaining(k + 1)) {
      Vec3 p;
      const double r = radius_[static_cast<std::size_t>(k)];
      const bool on_face = away != 0 ? face->centreOnSide(r, away > 0, p)
                           : face    ? candidateOn(*face, f.apex, r, p)
                                     : candidate(f.v, f.apex, r, p);
      if (!on_face) {
        // Finer spheres only fall through the gap more easily: go to the constriction.
        break;
      }
      if (blockedBy(recent, p, r)) continue;
      std::int32_t found = kNone;
      if (fits(p, r, found)) {
        openFacesAround(place(p, k), f.v);
        ++result_.placed_by_finer_fallback;
        return true;
      }
      if (found != kNone) recent = {found, recent[0]};
    }
    if (!face) return false;
    // The constriction grows with the sizes that slip through: none of them can if the
    // smallest on offer does not (most faces), and then no plug fits.
    const int finest = smallestRemaining();
    if (finest == kNone || !face->passesThrough(radius_[static_cast<std::size_t>(finest)]))
      return false;
    const Sphere gap = face->constriction();
    for (int k = largestRemaining(); k != kNone; k = largestRemaining(k + 1)) {
      const double r = radius_[static_cast<std::size_t>(k)];
      if (r > gap.radius) continue;
      std::int32_t found = kNone;
      if (fits(gap.centre, r, found)) {
        place(gap.centre, k);  // a plug in the gap: it touches the face from inside, no new faces
        closed_.insert(f.v);
        ++result_.placed_in_constriction;
        return true;
      }
      break;
    }
    return false;
  }

  // One trial of `f` with the largest unplaced size; true if a sphere was placed. On
  // failure `smaller_may_fit` tells whether a finer size might still sit on the face, and
  // `f.blocked_by` what blocked this trial.
  bool tryFace(Face& f, bool& smaller_may_fit) {
    smaller_may_fit = false;
    const int k = offeredInterval();
    if (k == kNone) return false;
    ++result_.faces_tried;
    Vec3 p;
    const double r = radius_[static_cast<std::size_t>(k)];
    std::int32_t blocker = kNone;
    // A face of three spheres: its frame once, for this size and the discrete fallback's.
    std::optional<FaceTrilateration> face;
    if (!isWall(f.v[0]) && !isWall(f.v[1]) && !isWall(f.v[2]))
      face.emplace(std::array<Sphere, 3>{sphere(f.v[0]), sphere(f.v[1]), sphere(f.v[2])});
    if (face ? candidateOn(*face, f.apex, r, p) : candidate(f.v, f.apex, r, p)) {
      if (!inLayerWiseSkin(p, r)) return false;
      const bool still_blocked_twice = f.blocked_by[1] != kNone &&
                                       overlaps(f.blocked_by[0], p, r) &&
                                       overlaps(f.blocked_by[1], p, r);
      // Two blockers leave no rule to apply (below): the outcome is that of a full check.
      const Check c = still_blocked_twice ? twoBlockers(f.blocked_by) : check(p, r);
      f.blocked_by = c.blockers > 1 ? c.blocker : std::array<std::int32_t, 2>{kNone, kNone};
      if (c.blockers > 0) blocker = c.blocker[0];
      if (c.ok()) {
        openFacesAround(place(p, k), f.v);
        return true;
      }
      const bool complete = options_.fill == PackingFill::Complete;
      const bool use_rule = complete || options_.arrangement == Arrangement::LayerWise;
      const std::int32_t single = c.singleObstacle();
      const bool rule_applies = complete ? single != kNone : (c.inside && c.blockers == 1);
      if (use_rule && rule_applies && tryNextToObstacle(f, single, k, p)) return true;
      if (options_.arrangement == Arrangement::LayerWise) {
        smaller_may_fit = true;
        return false;
      }
    }
    if (options_.arrangement == Arrangement::Discrete)
      return tryFiner(f, face ? &*face : nullptr, k + 1, blocker);
    return false;
  }

  bool stop() const { return cancelled_ || largestRemaining() == kNone; }

  // The published rules: first in, first out; every face tried once.
  void runFifo() {
    while (!fifo_.empty() && !stop()) {
      // A copy: a trial here keeps none of its notes on the face.
      Face f = faces_[static_cast<std::size_t>(fifo_.front())];
      fifo_.pop_front();
      if (closed_.contains(f.v)) continue;
      bool smaller_may_fit = false;
      tryFace(f, smaller_may_fit);
    }
  }

  // Complete mode: the face nearest the centre first, so the specimen grows evenly; a face
  // that is blocked for the current size waits until the sizes on offer are finer.
  void runOrdered() {
    std::vector<std::vector<std::int32_t>> waiting(remaining_.size());
    // Faces that failed with an interval coarser than `offered` may try again.
    const auto wake = [&](int offered) {
      bool woke = false;
      for (int k = 0; k < offered; ++k) {
        for (std::int32_t w : waiting[static_cast<std::size_t>(k)]) {
          heap_.push({faces_[static_cast<std::size_t>(w)].priority, w});
          woke = true;
        }
        waiting[static_cast<std::size_t>(k)].clear();
      }
      return woke;
    };
    int offered = largestRemaining();
    while (!stop()) {
      if (heap_.empty() && !wake(offered)) break;
      if (heap_.empty()) continue;
      const std::int32_t index = heap_.top().face;
      heap_.pop();
      // The next face is likeliest the one now on top: fetched while this one is tried, it
      // is in the cache when asked for (faces_ is in the order opened, not the order taken).
      if (!heap_.empty()) __builtin_prefetch(&faces_[static_cast<std::size_t>(heap_.top().face)]);
      // A copy: the trial's notes on the face (blocked_by) are kept only if it waits.
      Face f = faces_[static_cast<std::size_t>(index)];
      if (closed_.contains(f.v)) continue;
      bool smaller_may_fit = false;
      if (!tryFace(f, smaller_may_fit) && smaller_may_fit) {
        faces_[static_cast<std::size_t>(index)].blocked_by = f.blocked_by;
        waiting[static_cast<std::size_t>(offered)].push_back(index);
      }
      const int now = largestRemaining();
      if (now != offered && now != kNone) {
        offered = now;
        wake(offered);
      }
    }
  }

  void finish() {
    result_.cancelled = cancelled_;
    for (std::size_t k = 0; k < list_.intervals.size(); ++k) {
      const IntervalCount& c = list_.intervals[k];
      IntervalPlacement p;
      p.index = c.interval.index;
      p.d = c.interval.d;
      p.asked = c.count;
      p.placed = c.count - remaining_[k];
      p.mass_asked = c.mass_realised;
      p.mass_placed = static_cast<double>(p.placed) * c.particle_mass;
      result_.intervals.push_back(p);
      if (remaining_[k] > 0) {
        const char* why =
            cancelled_ ? "cancelled before they were reached"
            : options_.fill == PackingFill::Original
                ? "the once-per-face front closed before they were offered a face"
                : "no open face takes a sphere of this size without overlap inside the container";
        result_.unplaced_reasons.push_back("interval " + std::to_string(p.index) + " (d " +
                                           formatShort(p.d * 1e3) +
                                           " mm): " + std::to_string(remaining_[k]) + " of " +
                                           std::to_string(c.count) + " not placed: " + why);
      }
    }
    if (options_.progress)
      options_.progress(
          static_cast<double>(placed_) / static_cast<double>(std::max<std::int64_t>(total_, 1)),
          placed_);
  }

  const ParticleList& list_;
  Container container_;
  Container metric_;
  double density_;
  PackingOptions options_;
  SphereGrid grid_;
  std::vector<std::int64_t> remaining_;              // particles left per interval
  int coarsest_left_ = kNone, finest_left_ = kNone;  // intervals with particles left
  std::vector<double> radius_;
  std::int64_t total_ = 0;
  std::int64_t placed_ = 0;
  bool cancelled_ = false;
  double placed_mass_ = 0.0, total_mass_ = 0.0;  // of the particles placed, of the list (kg)
  double band_per_u_ = 0.0;  // bands of the complete-mode front order per unit of distance
  double front_u_ = 0.0;     // outermost normalised distance of a placed centre
  std::vector<Wall> walls_;
  // The front's arrays are read at random as it grows: in huge pages.
  std::vector<Face, HugePageAllocator<Face>> faces_;
  FaceSet closed_;
  std::deque<std::int32_t> fifo_;
  FrontQueue heap_;
  PackingResult result_;
};

}  // namespace

PackingResult packSpecimen(const ParticleList& list, const Container& container, double density,
                           const PackingOptions& options) {
  if (list.total_count > std::numeric_limits<std::int32_t>::max() / 2) {
    throw InputError::field("specimen.container", container.describe(),
                            "the packing handles at most 1e9 particles");
  }
  if (options.fill == PackingFill::Original) {
    return Packer(list, container, density, options, container).run();
  }

  // Complete: grow between the real side walls in a column with room above and below,
  // then fit the column to the container height (docs/packing.md).
  constexpr double kColumnRoom = 3.0;
  const Container column =
      container.shape() == Container::Shape::Box
          ? Container::box(Vec3(container.extent().x(), container.extent().y(),
                                kColumnRoom * container.extent().z()))
          : Container::cylinder(container.extent().x(), kColumnRoom * container.extent().z());
  PackingResult result = Packer(list, column, density, options, container).run();
  if (result.cancelled) return result;
  result.column = fitColumnToContainer(result.particles, container);
  if (options.densify && result.column.taller_than_container) {
    DensificationControl control;
    control.progress = options.densifying;
    control.live = options.placed;
    control.cancel = options.cancel;
    result.densification = densifyColumn(result.particles, container, control);
    result.cancelled = result.densification.cancelled;
    if (result.densification.applied) {
      result.column.height = result.densification.height_after;
      result.column.taller_than_container =
          result.densification.height_after > container.extent().z() * (1.0 + 1e-9);
    }
  }
  return result;
}

}  // namespace soilfabric
