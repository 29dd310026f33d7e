// Cylinder walls and cylindrical oedometer cells against analytic answers: a sphere
// bouncing off the curved wall, one resting on it, energy kept among many, the lateral
// load of a tetrahedron pressed in a cell, and densification and compaction of a packed
// cylindrical specimen. Tolerances are stated per test.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.hpp"
#include "dem/container_walls.hpp"
#include "dem/simulation.hpp"
#include "gsd/gsd_report.hpp"
#include "oedometer/compaction.hpp"
#include "packing/sequential_packing.hpp"
#include "validation/analytic_setup.hpp"

using namespace soilfabric;
using namespace soilfabric::dem;

using namespace soilfabric::test;

namespace {

Wall cylinderWall(double radius) {
  return Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), std::nullopt, radius};
}

}  // namespace

class TestCylinderCell : public QObject {
  Q_OBJECT
 private slots:
  void sphereBouncesOffTheCurvedWall_data() {
    QTest::addColumn<double>("angle");
    QTest::newRow("along x") << 0.0;
    QTest::newRow("at 130 degrees") << 130.0;
  }
  void sphereBouncesOffTheCurvedWall() {
    // No damping: the radial velocity is reversed (restitution 1, to 1e-6), the axial one
    // kept, and the contact lasts pi sqrt(m / kn) (to 0.5 %).
    QFETCH(double, angle);
    const double r = 1e-3, radius = 5e-3, kn = 2e7, v = 0.3, vz = 0.05;
    const Vec3 out(std::cos(angle * std::numbers::pi / 180),
                   std::sin(angle * std::numbers::pi / 180), 0.0);
    ParticleSet ps;
    ps.add((radius - r - 1e-6) * out, r, kDensity, -1);
    ps.velocity[0] = v * out + Vec3(0, 0, vz);
    Simulation sim(ps, {cylinderWall(radius)}, frictionless(kn, std::sqrt(mass(r) / kn) / 1000));
    double start = -1.0, end = -1.0;
    for (int k = 0; k < 100000 && end < 0.0; ++k) {
      sim.step(1);
      const bool touching = sim.wallContactCount(0) > 0;
      if (touching && start < 0.0) start = sim.time() - sim.dt();
      if (!touching && start >= 0.0) end = sim.time() - sim.dt();
    }
    QVERIFY(end > 0.0);
    const Vec3 after = sim.state().velocity[0];
    QVERIFY2((after - (-v * out + Vec3(0, 0, vz))).norm() < 1e-6 * v,
             qPrintable(QString("%1 %2 %3").arg(after.x()).arg(after.y()).arg(after.z())));
    const double expected = std::numbers::pi * std::sqrt(mass(r) / kn);
    QVERIFY2(std::abs((end - start) - expected) < 5e-3 * expected,
             qPrintable(QString("%1 s vs %2 s").arg(end - start).arg(expected)));
  }

  void sphereRestsOnTheCurvedWallUnderRadialGravity() {
    // Gravity pointing out of the axis at 40 degrees: static overlap m g / kn (0.1 %), and
    // the wall's load is m g (0.1 %).
    const double r = 1e-3, radius = 4e-3, kn = 1e5, g = 9.81;
    const Vec3 out(std::cos(0.7), std::sin(0.7), 0.0);
    ParticleSet ps;
    ps.add((radius - r) * out, r, kDensity, -1);
    SimulationSettings s = frictionless(kn, 0.05 * std::sqrt(mass(r) / kn));
    s.gravity = g * out;
    s.wall.restitution = 0.3;
    s.particle.tension = s.wall.tension = false;
    Simulation sim(ps, {cylinderWall(radius)}, s);
    sim.step(200000);
    const Vec3 x = sim.state().position[0];
    const double overlap = std::hypot(x.x(), x.y()) + r - radius;
    const double expected = mass(r) * g / kn;
    QVERIFY2(std::abs(overlap - expected) < 1e-3 * expected,
             qPrintable(QString("%1 vs %2").arg(overlap).arg(expected)));
    QVERIFY(std::abs(sim.wallLoad(0) - mass(r) * g) < 1e-3 * mass(r) * g);
    QVERIFY((sim.wallForce(0) - mass(r) * g * out).norm() < 1e-3 * mass(r) * g);
    QVERIFY(std::abs(x.normalized().dot(out) - 1.0) < 1e-9);  // still on its radius
  }

  void energyIsConservedInAClosedCylinder() {
    // 40 frictionless spheres rattling between the curved wall, base and top for 50,000
    // steps: total energy within 0.5 % of its start.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1e-3, kn = 1e6, radius = 8e-3;
    ParticleSet ps;
    for (int k = 0; k < 40; ++k) {
      const double angle = 2.0 * std::numbers::pi * (k % 10) / 10.0;
      const double rho = k % 20 < 10 ? 5e-3 : 2e-3;
      ps.add(Vec3(rho * std::cos(angle), rho * std::sin(angle), (k / 20 - 0.5) * 4e-3), r, kDensity,
             -1);
      ps.velocity.back() = Vec3(u(rng), u(rng), u(rng));
    }
    Simulation sim(ps, cylinderWalls(radius, -5e-3, 5e-3),
                   frictionless(kn, 0.05 * std::sqrt(mass(r) / kn)));
    const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
    int wall_hits = 0;
    for (int chunk = 0; chunk < 500; ++chunk) {
      QVERIFY(sim.step(100).ok);
      wall_hits += sim.wallContactCount(0);
    }
    const double e1 = sim.kineticEnergy() + sim.elasticEnergy();
    QVERIFY(wall_hits > 0);
    QVERIFY2(std::abs(e1 - e0) < 5e-3 * e0, qPrintable(QString("%1 J vs %2 J").arg(e1).arg(e0)));
    for (const Vec3& x : sim.state().position) QVERIFY(std::hypot(x.x(), x.y()) < radius);
  }

  void servoWallOnACylinderIsRefused() {
    ParticleSet ps;
    ps.add(Vec3::Zero(), 1e-3, kDensity, -1);
    Simulation sim(ps, {cylinderWall(4e-3)}, frictionless(1e6, 1e-7));
    QVERIFY_THROWS_EXCEPTION(InputError, sim.setWallServo(0, {1.0, 0.2, 0.1}));
    QVERIFY_THROWS_EXCEPTION(
        InputError,
        Simulation(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), std::nullopt, -1.0}},
                   frictionless(1e6, 1e-7)));
  }

  void pressedTetrahedronLoadsTheCurvedWall() {
    // Three spheres touching each other and the curved wall, a fourth in their pocket on
    // the axis, the piston on it, no friction, zero gravity. Each lower contact carries a
    // third of the piston load F vertically; its horizontal part, F / (3 sqrt 2), presses
    // that sphere on the wall: the curved wall carries F / sqrt 2 and the base F (1 %).
    const double r = 1e-3, ring = 2.0 * r / std::sqrt(3.0), radius = ring + r;
    const double rise = 2.0 * r * std::sqrt(2.0 / 3.0);
    ParticleSet ps;
    for (int k = 0; k < 3; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 3.0;
      ps.add(Vec3(ring * std::cos(a), ring * std::sin(a), -0.5 * rise), r, kDensity, 0);
    }
    ps.add(Vec3(0, 0, 0.5 * rise), r, kDensity, 0);
    Scene scene;
    scene.specimen.container = Container::cylinder(2.0 * radius, rise + 2.0 * r);
    scene.contact.mu = 0.0;
    scene.contact.restitution = 0.2;
    scene.time.t_end = 0.02;
    scene.stop.kinetic_energy = 1e-14;
    OedometerSection o;
    o.stress = 1e3;
    scene.oedometer = o;
    const oedometer::CompactionResult res = oedometer::compact(ps, scene);
    QVERIFY2(res.end == oedometer::CompactionEnd::Settled, res.end_reason.c_str());
    QCOMPARE(res.walls.size(), std::size_t{3});
    QCOMPARE(res.walls[0].radius, radius);
    const double area = std::numbers::pi * radius * radius;
    QVERIFY(std::abs(res.walls[2].area - area) < 1e-12 * area);
    const double piston = res.walls[2].load, base = res.walls[1].load, side = res.walls[0].load;
    QVERIFY(std::abs(piston - o.stress * area) < o.tolerance * o.stress * area);
    QVERIFY2(std::abs(side - piston / std::sqrt(2.0)) < 1e-2 * piston,
             qPrintable(QString("side %1 N, piston %2 N").arg(side).arg(piston)));
    QVERIFY(std::abs(base - piston) < 1e-2 * piston);
    // The lateral stress of the series is that load over the wetted side, 2 pi R h.
    const double h = res.walls[2].point.z() - res.walls[1].point.z();
    const double lateral = side / (2.0 * std::numbers::pi * radius * h);
    QVERIFY(std::abs(res.series.lateral_stress.back() - lateral) < 1e-2 * lateral);
  }

  void packedCylinderIsDensifiedAndCompacted() {
    // Complete packing of an NG grading in a 12 mm cylinder: the grown column is densified
    // down to the cylinder's height with every grain inside the curved wall; a compaction
    // of it settles under its stress with a positive lateral stress (K0 in 0.1-1.5).
    const GradingCurve curve({{0.6e-3, 0}, {1e-3, 30}, {2e-3, 80}, {3e-3, 100}});
    const Container container = Container::cylinder(0.012, 0.012);
    const ParticleList list =
        buildParticleList(splitEqualMass(curve, 5), container, {0.35, kDensity});
    const PackingResult packed = packSpecimen(list, container, kDensity, {});
    QCOMPARE(static_cast<std::int64_t>(packed.particles.size()), list.total_count);
    QVERIFY(packed.densification.applied);
    QVERIFY(packed.densification.height_after < packed.densification.height_before);
    QVERIFY(packed.densification.jammed ||
            packed.densification.height_after <= 0.012 * (1.0 + 1e-3));
    const ParticleSet& p = packed.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      QVERIFY(std::hypot(p.position[i].x(), p.position[i].y()) + p.radius[i] <=
              0.006 * (1.0 + 1e-6));
    }
    Scene scene;
    scene.specimen.container = container;
    scene.time.t_end = 0.01;
    OedometerSection o;
    o.stress = 1e4;
    o.tolerance = 0.02;
    scene.oedometer = o;
    scene.stop.kinetic_energy = 1e-6;
    const oedometer::CompactionResult res = oedometer::compact(p, scene);
    QVERIFY2(res.end == oedometer::CompactionEnd::Settled, res.end_reason.c_str());
    const double k0 = res.series.k0.back();
    QVERIFY2(k0 > 0.1 && k0 < 1.5, qPrintable(QString("K0 %1").arg(k0)));
    const double porosity = res.series.porosity.back();
    QVERIFY2(porosity > 0.25 && porosity < 0.5, qPrintable(QString("porosity %1").arg(porosity)));
  }
};

QTEST_APPLESS_MAIN(TestCylinderCell)
#include "test_cylinder_cell.moc"
