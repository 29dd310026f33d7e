// Trilateration, the constriction of a face, and tangent spheres against walls.
#include <QtTest>

#include <cmath>
#include <random>

#include "packing/tangent_sphere.hpp"
#include "packing/trilateration.hpp"

using namespace soilfabric;

namespace {
// Three unit spheres touching in the plane z = 0, centroid at the origin.
std::array<Sphere, 3> unitTriangle() {
  const double h = 2.0 / std::sqrt(3.0);  // circumradius of the side-2 triangle
  return {Sphere{Vec3(h, 0, 0), 1.0}, Sphere{Vec3(-0.5 * h, 1.0, 0), 1.0},
          Sphere{Vec3(-0.5 * h, -1.0, 0), 1.0}};
}
double relativeDistanceError(const Vec3& x, const Sphere& s, double r) {
  return std::abs((x - s.centre).norm() - (s.radius + r)) / (s.radius + r);
}
}  // namespace

class TestTrilateration : public QObject {
  Q_OBJECT
 private slots:
  void handComputedEquilateralCase() {
    // A unit sphere on three touching unit spheres sits at height sqrt(4 - 4/3).
    const Trilateration t = trilaterate(unitTriangle(), 1.0);
    QCOMPARE(t.status, TrilaterationStatus::TwoSolutions);
    const double z = std::sqrt(8.0 / 3.0);
    QVERIFY((t.above - Vec3(0, 0, z)).norm() < 1e-14);
    QVERIFY((t.below - Vec3(0, 0, -z)).norm() < 1e-14);
  }

  void randomCasesTouchAllThreeToMachinePrecision() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos(-1.0, 1.0), rad(0.05, 1.0);
    int found = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      std::array<Sphere, 3> s;
      for (Sphere& x : s) x = {Vec3(pos(rng), pos(rng), pos(rng)), rad(rng)};
      const double r = rad(rng);
      const Trilateration t = trilaterate(s, r);
      if (!t.found()) continue;
      ++found;
      for (const Sphere& x : s) {
        QVERIFY2(relativeDistanceError(t.above, x, r) < 1e-12, qPrintable(QString::number(trial)));
        QVERIFY2(relativeDistanceError(t.below, x, r) < 1e-12, qPrintable(QString::number(trial)));
      }
      // The two solutions mirror each other through the plane of the centres.
      const Vec3 normal = (s[1].centre - s[0].centre).cross(s[2].centre - s[0].centre);
      QVERIFY(normal.dot(t.above - s[0].centre) >= 0.0);
      QVERIFY(normal.dot(t.below - s[0].centre) <= 0.0);
    }
    QVERIFY(found > 5000);  // the random set really exercises the solver
  }

  void oneFaceAnswersForManyRadiiInAnyOrder() {
    // The packing keeps one face's frame while it tries finer sizes: each answer must be
    // the fresh trilateration's, whatever was asked before.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> pos(-1.0, 1.0), rad(0.05, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
      std::array<Sphere, 3> s;
      for (Sphere& x : s) x = {Vec3(pos(rng), pos(rng), pos(rng)), rad(rng)};
      const FaceTrilateration face(s);
      for (double r : {0.9, 0.05, 0.5, 0.2, 0.9, 0.01}) {
        const Trilateration once = face.at(r), fresh = trilaterate(s, r);
        QCOMPARE(once.status, fresh.status);
        QVERIFY(once.above == fresh.above && once.below == fresh.below);
        if (once.found()) {
          for (const Sphere& x : s) QVERIFY(relativeDistanceError(once.above, x, r) < 1e-12);
        }
        QCOMPARE(face.passesThrough(r), passesThrough(s, r));
        // One side only: the same bits as that side of at(), and none when at() has none.
        Vec3 above = Vec3::Constant(NAN), below = Vec3::Constant(NAN);
        QCOMPARE(face.centreOnSide(r, true, above), once.found());
        QCOMPARE(face.centreOnSide(r, false, below), once.found());
        if (once.found()) {
          QVERIFY(above == once.above && below == once.below);
          QVERIFY(face.normal().dot(above - s[0].centre) >= face.normal().dot(below - s[0].centre));
        }
      }
      QCOMPARE(face.constriction().radius, constriction(s).radius);
    }
  }

  void tooSmallASphereFallsThroughTheGap() {
    // The gap between three touching unit spheres admits r < 2/sqrt(3) - 1.
    const double gap = 2.0 / std::sqrt(3.0) - 1.0;
    QCOMPARE(trilaterate(unitTriangle(), 0.9 * gap).status, TrilaterationStatus::NoSolution);
    QCOMPARE(trilaterate(unitTriangle(), 1.1 * gap).status, TrilaterationStatus::TwoSolutions);
    const Trilateration just = trilaterate(unitTriangle(), gap);
    QVERIFY(just.found());
    QVERIFY(just.above.norm() < 1e-6);
  }

  void degenerateFacesAreReported() {
    const std::array<Sphere, 3> collinear = {Sphere{Vec3(0, 0, 0), 1}, Sphere{Vec3(2, 0, 0), 1},
                                             Sphere{Vec3(4, 0, 0), 1}};
    QCOMPARE(trilaterate(collinear, 1.0).status, TrilaterationStatus::Degenerate);
    const std::array<Sphere, 3> coincident = {Sphere{Vec3(0, 0, 0), 1}, Sphere{Vec3(0, 0, 0), 1},
                                              Sphere{Vec3(1, 1, 0), 1}};
    QCOMPARE(trilaterate(coincident, 1.0).status, TrilaterationStatus::Degenerate);
  }

  void constrictionOfThreeTouchingSpheres() {
    const Sphere c = constriction(unitTriangle());
    QVERIFY(std::abs(c.radius - (2.0 / std::sqrt(3.0) - 1.0)) < 1e-12);
    QVERIFY(c.centre.norm() < 1e-12);
    // Spheres pressed together leave no gap.
    std::array<Sphere, 3> closed = unitTriangle();
    for (Sphere& s : closed) s.radius = 1.2;
    QCOMPARE(constriction(closed).radius, 0.0);
  }

  void passesThroughAgreesWithTheConstriction() {
    // Three unit spheres apart: a gap wider than that of the touching triangle.
    std::array<Sphere, 3> s = unitTriangle();
    for (Sphere& x : s) x.centre *= 1.1;
    const double gap = constriction(s).radius;
    QVERIFY(gap > 0.2);
    QVERIFY(passesThrough(s, 0.999 * gap));
    QVERIFY(!passesThrough(s, 1.001 * gap));
    QVERIFY(passesThrough(s, 1e-3));
    // No gap left, or no face at all: nothing passes.
    std::array<Sphere, 3> closed = unitTriangle();
    for (Sphere& x : closed) x.radius = 1.2;
    QVERIFY(!passesThrough(closed, 1e-6));
    const std::array<Sphere, 3> collinear = {Sphere{Vec3(0, 0, 0), 1}, Sphere{Vec3(2, 0, 0), 1},
                                             Sphere{Vec3(4, 0, 0), 1}};
    QVERIFY(!passesThrough(collinear, 0.1));
  }

  void tangentToTwoSpheresAndAWall() {
    // Two unit spheres resting on the floor z = 0; a sphere of radius 0.5 on the floor
    // touching both.
    const std::array<Obstacle, 3> o = {Obstacle::sphere(Vec3(-1, 0, 1), 1),
                                       Obstacle::sphere(Vec3(1, 0, 1), 1),
                                       Obstacle::plane(Vec3::Zero(), Vec3::UnitZ())};
    std::array<Vec3, 2> x;
    QCOMPARE(tangentCentres(o, 0.5, x), 2);
    for (const Vec3& p : x) {
      QVERIFY(std::abs(p.z() - 0.5) < 1e-12);
      QVERIFY(std::abs((p - o[0].point).norm() - 1.5) < 1e-12);
      QVERIFY(std::abs((p - o[1].point).norm() - 1.5) < 1e-12);
    }
    QVERIFY(std::abs(x[0].y() + x[1].y()) < 1e-12);  // mirror images
  }

  void tangentToASphereInACorner() {
    // A unit sphere in the corner of two walls x = 0, y = 0 touching a sphere at (1, 3, 0).
    const std::array<Obstacle, 3> o = {Obstacle::sphere(Vec3(1, 3, 0), 1),
                                       Obstacle::plane(Vec3::Zero(), Vec3::UnitX()),
                                       Obstacle::plane(Vec3::Zero(), Vec3::UnitY())};
    std::array<Vec3, 2> x;
    QCOMPARE(tangentCentres(o, 1.0, x), 2);
    for (const Vec3& p : x) {
      QVERIFY(std::abs(p.x() - 1.0) < 1e-12 && std::abs(p.y() - 1.0) < 1e-12);
      QVERIFY(std::abs((p - o[0].point).norm() - 2.0) < 1e-12);
    }
    // Three walls and no sphere: nothing to solve.
    const std::array<Obstacle, 3> walls = {o[1], o[2],
                                           Obstacle::plane(Vec3::Zero(), Vec3::UnitZ())};
    QCOMPARE(tangentCentres(walls, 1.0, x), 0);
  }
};

QTEST_APPLESS_MAIN(TestTrilateration)
#include "test_trilateration.moc"
