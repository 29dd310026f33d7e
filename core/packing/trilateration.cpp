#include "packing/trilateration.hpp"

#include <algorithm>
#include <cmath>

namespace soilfabric {

FaceTrilateration::FaceTrilateration(const std::array<Sphere, 3>& s) : s_(s) {
  const Vec3 a = s[1].centre - s[0].centre;
  const Vec3 b = s[2].centre - s[0].centre;
  d_ = a.norm();
  const double scale = std::max({d_, b.norm(), s[0].radius, s[1].radius, s[2].radius});
  if (!(d_ > 1e-12 * scale)) return;
  ex_ = a / d_;
  i_ = ex_.dot(b);
  const Vec3 in_plane = b - i_ * ex_;
  j_ = in_plane.norm();
  // Collinear centres give no unique plane: the caller must treat the face as dead.
  if (!(j_ > 1e-9 * scale)) return;
  ey_ = in_plane / j_;
  ez_ = ex_.cross(ey_);
  valid_ = true;
}

FaceTrilateration::InPlane FaceTrilateration::solveInPlane(double r) const {
  const double R0 = s_[0].radius + r, R1 = s_[1].radius + r, R2 = s_[2].radius + r;
  const double x = (R0 * R0 - R1 * R1 + d_ * d_) / (2.0 * d_);
  const double y = (R0 * R0 - R2 * R2 + i_ * i_ + j_ * j_ - 2.0 * i_ * x) / (2.0 * j_);
  return {x, y, R0 * R0 - x * x - y * y};
}

inline FaceTrilateration::Solved FaceTrilateration::solve(double r) const {
  Solved out{TrilaterationStatus::Degenerate, Vec3::Zero(), 0.0};
  if (!valid_) return out;
  const double R0 = s_[0].radius + r;
  const InPlane p = solveInPlane(r);
  // Relative to R0^2 so a sphere that just fits is recognised whatever the units.
  const double tolerance = 1e-14 * R0 * R0;
  if (p.z2 < -tolerance) {
    out.status = TrilaterationStatus::NoSolution;
    return out;
  }
  out.foot = s_[0].centre + p.x * ex_ + p.y * ey_;
  if (p.z2 <= tolerance) {
    out.status = TrilaterationStatus::Tangent;
    return out;
  }
  out.status = TrilaterationStatus::TwoSolutions;
  out.z = std::sqrt(p.z2);
  return out;
}

Trilateration FaceTrilateration::at(double r) const {
  const Solved s = solve(r);
  Trilateration t;
  t.status = s.status;
  if (s.status == TrilaterationStatus::Tangent) {
    t.above = t.below = s.foot;
  } else if (s.status == TrilaterationStatus::TwoSolutions) {
    t.above = s.foot + s.z * ez_;
    t.below = s.foot - s.z * ez_;
  }
  return t;
}

bool FaceTrilateration::centreOnSide(double r, bool above, Vec3& out) const {
  const Solved s = solve(r);
  if (s.status == TrilaterationStatus::Tangent) {
    out = s.foot;
  } else if (s.status == TrilaterationStatus::TwoSolutions) {
    out = above ? Vec3(s.foot + s.z * ez_) : Vec3(s.foot - s.z * ez_);
  } else {
    return false;
  }
  return true;
}

bool FaceTrilateration::passesThrough(double r) const {
  // The constriction's own test, so the two always agree.
  return valid_ && solveInPlane(r).z2 < 0.0;
}

Sphere FaceTrilateration::constriction() const {
  Sphere out;
  if (!valid_) return out;
  // z^2(r) grows with r: below the constriction radius a sphere slips through the gap
  // (z^2 < 0), above it it sits on the face. Bisect for z^2 = 0; at r = 0 there must be a
  // gap (z^2(0) >= 0 means the three spheres close the face).
  const auto z2 = [&](double r) { return solveInPlane(r).z2; };
  if (z2(0.0) >= 0.0) return out;
  double lo = 0.0;
  double hi = std::max({s_[0].radius, s_[1].radius, s_[2].radius, d_, j_});
  while (z2(hi) < 0.0) hi *= 2.0;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15 * hi; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (z2(mid) < 0.0 ? lo : hi) = mid;
  }
  const double r = lo;  // the largest radius known to leave z^2 < 0, i.e. to fit
  const InPlane p = solveInPlane(r);
  out.centre = s_[0].centre + p.x * ex_ + p.y * ey_;
  out.radius = r;
  return out;
}

Trilateration trilaterate(const std::array<Sphere, 3>& s, double r) {
  return FaceTrilateration(s).at(r);
}

bool passesThrough(const std::array<Sphere, 3>& s, double r) {
  return FaceTrilateration(s).passesThrough(r);
}

Sphere constriction(const std::array<Sphere, 3>& s) { return FaceTrilateration(s).constriction(); }

}  // namespace soilfabric
