// FIRE relaxation to static equilibrium (dem/equilibrium.hpp) and the Simulation hooks it
// uses: the power of the forces, steering velocities along them, stopping the particles.
#include <QtTest>

#include <cmath>

#include "dem/equilibrium.hpp"
#include "dem/simulation.hpp"
#include "validation/analytic_setup.hpp"

using namespace soilfabric;
using namespace soilfabric::dem;
using namespace soilfabric::test;

namespace {

ParticleSet oneSphere(const Vec3& x, double r, const Vec3& v = Vec3::Zero()) {
  ParticleSet ps;
  ps.add(x, r, kDensity, -1);
  ps.velocity[0] = v;
  return ps;
}

Wall plane(const Vec3& point, const Vec3& normal) { return Wall{point, normal, Vec3::Zero(), {}}; }

}  // namespace

class TestEquilibrium : public QObject {
  Q_OBJECT
 private slots:
  void powerIsForceTimesVelocity() {
    // A free sphere under gravity: P = m g . v, positive falling, negative rising.
    const double r = 1e-3, g = 9.81;
    SimulationSettings s = frictionless(1e5, 1e-6);
    s.gravity = Vec3(0, 0, -g);
    for (double vz : {-0.3, 0.3}) {
      Simulation sim(oneSphere(Vec3::Zero(), r, Vec3(0.1, 0, vz)), {}, s);
      sim.step(1);
      const double v = sim.state().velocity[0].z();
      const double expected = -mass(r) * g * v;
      QVERIFY2(std::abs(sim.power() - expected) <= 1e-12 * std::abs(expected),
               qPrintable(QString("%1 vs %2").arg(sim.power()).arg(expected)));
      QCOMPARE(sim.power() > 0.0, vz < 0.0);
    }
  }

  void steeringTurnsVelocityToTheForceAndKeepsTheSpeed() {
    const double r = 1e-3;
    SimulationSettings s = frictionless(1e5, 1e-6);
    s.gravity = Vec3(0, 0, -9.81);
    Simulation sim(oneSphere(Vec3::Zero(), r, Vec3(0.4, 0, 0.3)), {}, s);
    sim.step(1);
    const Vec3 before = sim.state().velocity[0];
    sim.steerAlongForces(0.0);  // alpha 0: unchanged
    QVERIFY(sim.state().velocity[0] == before);
    sim.steerAlongForces(1.0);  // alpha 1: along the force (down), same speed
    const Vec3 after = sim.state().velocity[0];
    QVERIFY(std::abs(after.norm() - before.norm()) <= 1e-12 * before.norm());
    QVERIFY(std::abs(after.x()) <= 1e-12 * before.norm());
    QVERIFY(after.z() < 0.0);
    sim.stopParticles();
    QVERIFY(sim.state().velocity[0] == Vec3::Zero());
    QCOMPARE(sim.kineticEnergy(), 0.0);
  }

  void undampedSphereBetweenWallsComesToRestCentred() {
    // Without damping the sphere would oscillate between the walls for ever; FIRE must stop
    // it where the two springs balance, half-way, with equal overlaps.
    const double r = 1e-3, kn = 1e5, gap = 1.9 * r;  // walls 0.95 r from the middle
    SimulationSettings s = frictionless(kn, 0.05 * std::sqrt(mass(r) / kn));
    Simulation sim(oneSphere(Vec3(0, 0, 0.03 * r), r),
                   {plane(Vec3(0, 0, -0.5 * gap), Vec3::UnitZ()),
                    plane(Vec3(0, 0, 0.5 * gap), -Vec3::UnitZ())},
                   s);
    EquilibriumTarget target;
    target.unbalanced_force = 1e-6;
    const EquilibriumResult done = relaxToEquilibrium(sim, target);
    QVERIFY(done.status.ok);
    QVERIFY2(done.reached, qPrintable(QString::number(done.unbalanced_force)));
    QVERIFY(done.steps < target.max_steps);
    QVERIFY2(std::abs(sim.state().position[0].z()) < 1e-6 * r,
             qPrintable(QString::number(sim.state().position[0].z())));
    QCOMPARE(sim.kineticEnergy(), 0.0);
    const double overlap = r - 0.5 * gap;
    QVERIFY(std::abs(sim.wallLoad(0) - kn * overlap) < 1e-5 * kn * overlap);
  }

  void stepLimitIsASafetyNet() {
    // A target that cannot be met stops at the limit and says so.
    const double r = 1e-3, kn = 1e5;
    SimulationSettings s = frictionless(kn, 0.05 * std::sqrt(mass(r) / kn));
    Simulation sim(
        oneSphere(Vec3(0, 0, 0.03 * r), r),
        {plane(Vec3(0, 0, -0.95 * r), Vec3::UnitZ()), plane(Vec3(0, 0, 0.95 * r), -Vec3::UnitZ())},
        s);
    EquilibriumTarget target;
    target.unbalanced_force = 0.0;
    target.max_steps = 500;
    const EquilibriumResult done = relaxToEquilibrium(sim, target);
    QVERIFY(!done.reached);
    QCOMPARE(done.steps, std::int64_t{500});
  }
};

QTEST_APPLESS_MAIN(TestEquilibrium)
#include "test_equilibrium.moc"
