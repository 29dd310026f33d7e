#pragma once
/// \file
/// Centres of a sphere tangent to three given spheres (trilateration), and the largest
/// sphere that fits in the gap between three spheres (the constriction).

#include <array>

#include "common/vec3.hpp"

namespace soilfabric {

/// A sphere: centre (m) and radius (m).
struct Sphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

/// Outcome of a trilateration.
enum class TrilaterationStatus {
  TwoSolutions,  ///< Two mirror centres, one on each side of the plane of the three.
  Tangent,       ///< The two centres coincide in the plane (the sphere just fits the gap).
  NoSolution,    ///< The new sphere is too small to reach all three at once.
  Degenerate,    ///< The three centres are (nearly) collinear or coincide.
};

struct Trilateration {
  TrilaterationStatus status = TrilaterationStatus::Degenerate;
  /// Centres (m) touching all three spheres: `above` on the side of the face normal
  /// (c1 - c0) x (c2 - c0), `below` on the other side. Valid for TwoSolutions and Tangent.
  Vec3 above = Vec3::Zero();
  Vec3 below = Vec3::Zero();

  bool found() const {
    return status == TrilaterationStatus::TwoSolutions || status == TrilaterationStatus::Tangent;
  }
};

/// Centres of a sphere of radius `r` (m) touching spheres `s[0..2]` from outside: at
/// distance s[i].radius + r from each centre.
Trilateration trilaterate(const std::array<Sphere, 3>& s, double r);

/// The largest sphere lying in the plane of the three centres and touching all three
/// (the constriction of the face); radius 0 if the three overlap so much that no gap is
/// left, or the face is degenerate.
Sphere constriction(const std::array<Sphere, 3>& s);

/// Whether a sphere of radius `r` (m) slips through the gap between the three spheres,
/// i.e. is no larger than their constriction (false for a degenerate face). A cheap test
/// that spares the constriction's search when even the smallest size cannot pass.
bool passesThrough(const std::array<Sphere, 3>& s, double r);

/// The same three questions for one face and many radii: the face's local frame is
/// computed once. Each answer is bit for bit the free function's.
class FaceTrilateration {
 public:
  explicit FaceTrilateration(const std::array<Sphere, 3>& s);

  Trilateration at(double r) const;
  Sphere constriction() const;
  bool passesThrough(double r) const;

  /// Only the centre of at(r) on one side of the plane: `above` or `below` (m), bit for
  /// bit; false when at(r) finds none. Half the work where the side is known beforehand.
  bool centreOnSide(double r, bool above, Vec3& out) const;
  /// Unit normal of the plane of the three centres, pointing to the `above` side (-).
  const Vec3& normal() const { return ez_; }

 private:
  // In-plane coordinates (x, y) of the point at distances s[i].radius + r from the three
  // centres, and z^2 = (s[0].radius + r)^2 - x^2 - y^2.
  struct InPlane {
    double x, y, z2;
  };
  InPlane solveInPlane(double r) const;
  // The point in the plane below the solutions (foot, m) and the height z (m) of the
  // solutions above it; status as at(r).
  struct Solved {
    TrilaterationStatus status;
    Vec3 foot;
    double z;
  };
  Solved solve(double r) const;

  std::array<Sphere, 3> s_;
  // The local frame: origin at s0, ex towards s1, ey in the plane towards s2.
  Vec3 ex_ = Vec3::Zero(), ey_ = Vec3::Zero(), ez_ = Vec3::Zero();
  double d_ = 0.0;  // |c1 - c0| (m)
  double i_ = 0.0;  // ex . (c2 - c0) (m)
  double j_ = 0.0;  // ey . (c2 - c0) (m)
  bool valid_ = false;
};

}  // namespace soilfabric
