// FIRE relaxation to static equilibrium (dem/equilibrium.hpp) and the Simulation hooks it
// uses: the power of the forces, steering velocities along them, stopping the particles.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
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

  void steeringNeverAddsKineticEnergy() {
    // A light sphere moving, a heavy one at rest, both falling (force m g). Mixing v with
    // |v| F / |F| would hand the heavy sphere, whose force is the larger, about the light
    // one's speed and so 27 times its energy; in mass-weighted form both get the same
    // velocity along g, and the energy stays the light sphere's.
    const double r_light = 1e-3, r_heavy = 3e-3, v0 = 0.2;
    SimulationSettings s = frictionless(1e5, 1e-7);
    s.gravity = Vec3(0, 0, -9.81);
    ParticleSet ps;
    ps.add(Vec3::Zero(), r_light, kDensity, -1);
    ps.add(Vec3(0.1, 0, 0), r_heavy, kDensity, -1);
    ps.velocity[0] = Vec3(v0, 0, 0);
    Simulation sim(ps, {}, s);
    sim.step(1);
    const double before = sim.kineticEnergy();
    sim.steerAlongForces(1.0);
    const ParticleSet after = sim.state();
    QVERIFY2(sim.kineticEnergy() <= before * (1 + 1e-12),
             qPrintable(QString("%1 J -> %2 J").arg(before).arg(sim.kineticEnergy())));
    QVERIFY(std::abs(sim.kineticEnergy() - before) <= 1e-9 * before);
    QVERIFY((after.velocity[0] - after.velocity[1]).norm() <= 1e-12 * after.velocity[0].norm());
    QVERIFY(std::abs(after.velocity[0].x()) <= 1e-12 * after.velocity[0].norm());
    QVERIFY(after.velocity[0].z() < 0.0);
  }

  void pistonFindsTheHeightThatCarriesItsLoad() {
    // A sphere on a fixed base under a free piston pressing with F: in equilibrium both
    // contacts carry F, each overlapping by F / kn, so the piston ends 2 F / kn below the
    // sphere's top. Then released to a thousandth of the load, by the elastic energy.
    const double r = 1e-3, kn = 1e5, load = 1.0;
    SimulationSettings s = frictionless(kn, 0.05 * std::sqrt(mass(r) / kn));
    Simulation sim(oneSphere(Vec3(0, 0, r), r),
                   {plane(Vec3::Zero(), Vec3::UnitZ()), plane(Vec3(0, 0, 2 * r), -Vec3::UnitZ())},
                   s);
    EquilibriumTarget target;
    target.unbalanced_force = 1e-6;
    target.max_steps = 200000;
    target.piston = Piston{1, load, 10 * mass(r), 1.0};
    int checks = 0;
    double last_ratio = -1.0;
    target.on_check = [&](const Simulation& now, double ratio) {
      ++checks;
      last_ratio = ratio;
      QCOMPARE(ratio, now.unbalancedForceRatio());
    };
    const EquilibriumResult done = relaxToEquilibrium(sim, target);
    QVERIFY(done.status.ok);
    QVERIFY2(done.reached, qPrintable(QString("ratio %1 after %2 steps, piston load %3 N")
                                          .arg(done.unbalanced_force)
                                          .arg(done.steps)
                                          .arg(sim.wallLoad(1))));
    QVERIFY(!done.piston_stopped);
    QVERIFY(checks > 0);
    QVERIFY(last_ratio >= 0.0);
    const double overlap = load / kn;
    const double z = sim.walls()[1].point.z();
    QVERIFY2(std::abs(z - (2 * r - 2 * overlap)) <= 1e-5 * 2 * overlap,
             qPrintable(QString("piston at %1 m, expected %2 m").arg(z).arg(2 * r - 2 * overlap)));
    QVERIFY(std::abs(sim.wallLoad(0) - load) <= 1e-5 * load);
    QCOMPARE(sim.walls()[1].velocity, Vec3::Zero());  // left standing

    const double pressed = sim.elasticEnergy();
    EquilibriumTarget release;
    release.unbalanced_force = 0.0;  // only the energy can end it
    release.elastic_energy = 1e-6 * pressed;
    release.max_steps = 200000;
    release.piston = Piston{1, 1e-3 * load, 10 * mass(r), 1.0};
    const EquilibriumResult released = relaxToEquilibrium(sim, release);
    QVERIFY(released.reached);
    QVERIFY(sim.elasticEnergy() <= 1e-6 * pressed);
    QVERIFY(sim.walls()[1].point.z() > z);  // it backed off
  }

  void pistonStopsAtItsTravelLimit() {
    // Nothing under it carries the load: it advances exactly max_travel and stops there.
    const double r = 1e-3, kn = 1e5;
    SimulationSettings s = frictionless(kn, 0.05 * std::sqrt(mass(r) / kn));
    Simulation sim(oneSphere(Vec3(0, 0, r), r),
                   {plane(Vec3::Zero(), Vec3::UnitZ()), plane(Vec3(0, 0, 5 * r), -Vec3::UnitZ())},
                   s);
    EquilibriumTarget target;
    target.max_steps = 200000;
    target.piston = Piston{1, 1.0, mass(r), 1.0, 1.5 * r};
    const EquilibriumResult done = relaxToEquilibrium(sim, target);
    QVERIFY(done.piston_stopped);
    QVERIFY(done.steps < target.max_steps);
    QVERIFY2(std::abs(sim.walls()[1].point.z() - 3.5 * r) <= 1e-9 * r,
             qPrintable(QString::number(sim.walls()[1].point.z())));
    QCOMPARE(sim.walls()[1].velocity, Vec3::Zero());
  }

  void pistonInputIsChecked() {
    const double r = 1e-3;
    SimulationSettings s = frictionless(1e5, 1e-7);
    Simulation sim(oneSphere(Vec3(0, 0, r), r), {plane(Vec3::Zero(), Vec3::UnitZ())}, s);
    const auto errorOf = [&](const Piston& p) {
      EquilibriumTarget target;
      target.piston = p;
      try {
        relaxToEquilibrium(sim, target);
      } catch (const InputError& e) {
        return QString(e.what());
      }
      return QString();
    };
    QVERIFY(errorOf(Piston{3, 1.0, 1.0, 1.0}).contains("piston.wall"));
    QVERIFY(errorOf(Piston{0, 0.0, 1.0, 1.0}).contains("piston.load"));
    QVERIFY(errorOf(Piston{0, 1.0, -1.0, 1.0}).contains("piston.mass"));
    QVERIFY(errorOf(Piston{0, 1.0, 1.0, 0.0}).contains("piston.max_speed"));
    QVERIFY(errorOf(Piston{0, 1.0, 1.0, 1.0, 0.0}).contains("piston.max_travel"));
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

  void adaptiveStepGrowsDownhillAndIsRestored() {
    // The piston above, started two radii above the sphere: it falls onto it and ends
    // 2 F / kn below the sphere's top. With FIRE's adaptive step (max_dt four times the
    // engine's) it ends there in fewer steps, the step grown during the fall, and the
    // engine's step is given back.
    const double r = 1e-3, kn = 1e5, load = 1.0;
    const double dt = 0.05 * std::sqrt(mass(r) / kn);
    struct Run {
      EquilibriumResult result;
      double longest = 0.0;    // the longest step seen at a check (s)
      double dt_after = 0.0;   // the engine's step afterwards (s)
      double piston = 0.0;     // where the piston ended (m)
      bool within_max = true;  // no step above max_dt
    };
    const auto press = [&](double max_dt) {
      Simulation sim(oneSphere(Vec3(0, 0, r), r),
                     {plane(Vec3::Zero(), Vec3::UnitZ()), plane(Vec3(0, 0, 4 * r), -Vec3::UnitZ())},
                     frictionless(kn, dt));
      Run run;
      EquilibriumTarget target;
      target.unbalanced_force = 1e-6;
      target.max_steps = 200000;
      target.max_dt = max_dt;
      target.piston = Piston{1, load, 10 * mass(r), 1.0};
      target.on_check = [&](const Simulation& now, double) {
        run.longest = std::max(run.longest, now.dt());
        run.within_max = run.within_max && now.dt() <= std::max(dt, max_dt) * (1 + 1e-12);
      };
      run.result = relaxToEquilibrium(sim, target);
      run.dt_after = sim.dt();
      run.piston = sim.walls()[1].point.z();
      return run;
    };
    const Run fixed = press(0.0), adaptive = press(4 * dt);
    const double expected = 2 * r - 2 * load / kn;
    for (const Run& run : {fixed, adaptive}) {
      QVERIFY(run.result.reached);
      QCOMPARE(run.dt_after, dt);
      QVERIFY(run.within_max);
      QVERIFY2(std::abs(run.piston - expected) <= 1e-5 * 2 * load / kn,
               qPrintable(QString("%1 m, expected %2 m").arg(run.piston).arg(expected)));
    }
    QCOMPARE(fixed.longest, dt);
    QVERIFY2(adaptive.longest > 2 * dt, qPrintable(QString::number(adaptive.longest / dt)));
    QVERIFY2(
        adaptive.result.steps < fixed.result.steps,
        qPrintable(
            QString("%1 against %2 steps").arg(adaptive.result.steps).arg(fixed.result.steps)));
  }

  void timeStepMustBePositive() {
    Simulation sim(oneSphere(Vec3::Zero(), 1e-3), {}, frictionless(1e5, 1e-7));
    for (double bad : {0.0, -1e-7, std::nan("")}) {
      try {
        sim.setTimeStep(bad);
        QFAIL("accepted a bad time step");
      } catch (const InputError& e) {
        QVERIFY(QString(e.what()).contains("time step"));
      }
    }
    sim.setTimeStep(2e-7);
    QCOMPARE(sim.dt(), 2e-7);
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
