#include "packing/tangent_sphere.hpp"

#include <cmath>

#include "packing/trilateration.hpp"

namespace soilfabric {

int tangentCentres(const std::array<Obstacle, 3>& o, double r, std::array<Vec3, 2>& out) {
  // Order: spheres first. The first sphere gives the quadratic; every other obstacle a
  // linear equation a . X = b (a plane offset by r, or the difference of two sphere
  // equations). Two planes meet in a line, which meets the sphere in 0 or 2 points.
  std::array<const Obstacle*, 3> sorted{};
  int spheres = 0;
  for (const Obstacle& x : o) {
    if (x.kind == Obstacle::Kind::Sphere) sorted[static_cast<std::size_t>(spheres++)] = &x;
  }
  if (spheres == 0) return 0;
  if (spheres == 3) {
    const Trilateration t =
        trilaterate({Sphere{o[0].point, o[0].radius}, Sphere{o[1].point, o[1].radius},
                     Sphere{o[2].point, o[2].radius}},
                    r);
    if (!t.found()) return 0;
    out = {t.above, t.below};
    return 2;
  }
  int next = spheres;
  for (const Obstacle& x : o) {
    if (x.kind == Obstacle::Kind::Plane) sorted[static_cast<std::size_t>(next++)] = &x;
  }
  const Obstacle& first = *sorted[0];
  const double R0 = first.radius + r;
  std::array<Vec3, 2> a;
  std::array<double, 2> b{};
  for (int k = 1; k < 3; ++k) {
    const Obstacle& x = *sorted[static_cast<std::size_t>(k)];
    const auto i = static_cast<std::size_t>(k - 1);
    if (x.kind == Obstacle::Kind::Plane) {
      a[i] = x.normal;
      b[i] = x.normal.dot(x.point) + r;
    } else {
      // |X-c0|^2 - R0^2 = |X-ck|^2 - Rk^2  =>  2 (ck - c0) . X = R0^2 - Rk^2 + |ck|^2 - |c0|^2
      const double Rk = x.radius + r;
      a[i] = 2.0 * (x.point - first.point);
      b[i] = R0 * R0 - Rk * Rk + x.point.squaredNorm() - first.point.squaredNorm();
    }
  }
  const Vec3 u = a[0].cross(a[1]);
  const double uu = u.squaredNorm();
  if (!(uu > 1e-20 * a[0].squaredNorm() * a[1].squaredNorm())) return 0;  // parallel constraints
  const Vec3 x0 = (b[0] * a[1].cross(u) + b[1] * u.cross(a[0])) / uu;
  const Vec3 dir = u / std::sqrt(uu);
  // |x0 + t dir - c0|^2 = R0^2
  const Vec3 w = x0 - first.point;
  const double half_b = dir.dot(w);
  const double c = w.squaredNorm() - R0 * R0;
  const double disc = half_b * half_b - c;
  if (disc < -1e-14 * R0 * R0) return 0;
  const double root = std::sqrt(std::max(disc, 0.0));
  out = {x0 + (-half_b + root) * dir, x0 + (-half_b - root) * dir};
  return 2;
}

}  // namespace soilfabric
