#include "packing/trilateration.hpp"

#include <algorithm>
#include <cmath>

namespace soilfabric {

namespace {

// The local frame of a face: origin at s0, ex towards s1, ey in the plane towards s2.
struct FaceFrame {
  Vec3 ex, ey, ez;
  double d = 0.0;  // |c1 - c0|
  double i = 0.0;  // ex . (c2 - c0)
  double j = 0.0;  // ey . (c2 - c0)
  bool valid = false;
};

FaceFrame faceFrame(const std::array<Sphere, 3>& s) {
  FaceFrame f;
  const Vec3 a = s[1].centre - s[0].centre;
  const Vec3 b = s[2].centre - s[0].centre;
  f.d = a.norm();
  const double scale = std::max({f.d, b.norm(), s[0].radius, s[1].radius, s[2].radius});
  if (!(f.d > 1e-12 * scale)) return f;
  f.ex = a / f.d;
  f.i = f.ex.dot(b);
  const Vec3 in_plane = b - f.i * f.ex;
  f.j = in_plane.norm();
  // Collinear centres give no unique plane: the caller must treat the face as dead.
  if (!(f.j > 1e-9 * scale)) return f;
  f.ey = in_plane / f.j;
  f.ez = f.ex.cross(f.ey);
  f.valid = true;
  return f;
}

// In-plane coordinates (x, y) of the point at distances R0, R1, R2 from the three
// centres, and z^2 = R0^2 - x^2 - y^2.
struct InPlane {
  double x, y, z2;
};

InPlane solveInPlane(const FaceFrame& f, double R0, double R1, double R2) {
  const double x = (R0 * R0 - R1 * R1 + f.d * f.d) / (2.0 * f.d);
  const double y = (R0 * R0 - R2 * R2 + f.i * f.i + f.j * f.j - 2.0 * f.i * x) / (2.0 * f.j);
  return {x, y, R0 * R0 - x * x - y * y};
}

}  // namespace

Trilateration trilaterate(const std::array<Sphere, 3>& s, double r) {
  Trilateration t;
  const FaceFrame f = faceFrame(s);
  if (!f.valid) return t;
  const double R0 = s[0].radius + r, R1 = s[1].radius + r, R2 = s[2].radius + r;
  const InPlane p = solveInPlane(f, R0, R1, R2);
  // Relative to R0^2 so a sphere that just fits is recognised whatever the units.
  const double tolerance = 1e-14 * R0 * R0;
  if (p.z2 < -tolerance) {
    t.status = TrilaterationStatus::NoSolution;
    return t;
  }
  const Vec3 foot = s[0].centre + p.x * f.ex + p.y * f.ey;
  if (p.z2 <= tolerance) {
    t.status = TrilaterationStatus::Tangent;
    t.above = t.below = foot;
    return t;
  }
  const double z = std::sqrt(p.z2);
  t.status = TrilaterationStatus::TwoSolutions;
  t.above = foot + z * f.ez;
  t.below = foot - z * f.ez;
  return t;
}

bool passesThrough(const std::array<Sphere, 3>& s, double r) {
  const FaceFrame f = faceFrame(s);
  if (!f.valid) return false;
  // The constriction's own test, so the two always agree.
  return solveInPlane(f, s[0].radius + r, s[1].radius + r, s[2].radius + r).z2 < 0.0;
}

Sphere constriction(const std::array<Sphere, 3>& s) {
  Sphere out;
  const FaceFrame f = faceFrame(s);
  if (!f.valid) return out;
  // z^2(r) grows with r: below the constriction radius a sphere slips through the gap
  // (z^2 < 0), above it it sits on the face. Bisect for z^2 = 0; at r = 0 there must be a
  // gap (z^2(0) >= 0 means the three spheres close the face).
  const auto z2 = [&](double r) {
    return solveInPlane(f, s[0].radius + r, s[1].radius + r, s[2].radius + r).z2;
  };
  if (z2(0.0) >= 0.0) return out;
  double lo = 0.0;
  double hi = std::max({s[0].radius, s[1].radius, s[2].radius, f.d, f.j});
  while (z2(hi) < 0.0) hi *= 2.0;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15 * hi; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (z2(mid) < 0.0 ? lo : hi) = mid;
  }
  const double r = lo;  // the largest radius known to leave z^2 < 0, i.e. to fit
  const InPlane p = solveInPlane(f, s[0].radius + r, s[1].radius + r, s[2].radius + r);
  out.centre = s[0].centre + p.x * f.ex + p.y * f.ey;
  out.radius = r;
  return out;
}

}  // namespace soilfabric
