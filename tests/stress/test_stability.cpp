// Numerical stability under stress (issue 8): adversarial DEM scenes, each with its
// expected outcome: stable within a stated bound, or a clean stop with a message. None may
// crash, hang or leave a non-finite number in the state.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.hpp"
#include "dem/container_walls.hpp"
#include "dem/simulation.hpp"

using namespace soilfabric;
using namespace soilfabric::dem;

namespace {

constexpr double kDensity = 2650.0;

double mass(double r) { return kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Elastic, frictionless, undamped: energy must be conserved, so any growth is numerical.
SimulationSettings elastic(double kn, double dt) {
  SimulationSettings s;
  s.particle = {kn, 0.0, 0.0, 0.0, 0.0, std::nullopt, true};
  s.particle.beta = 0.0;
  s.wall = s.particle;
  s.dt = dt;
  return s;
}

bool stateIsFinite(const Simulation& sim) {
  const ParticleSet ps = sim.state();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.position[i].allFinite() || !ps.velocity[i].allFinite() ||
        !ps.angular_velocity[i].allFinite())
      return false;
  }
  for (const ContactRow& c : sim.contacts()) {
    if (!std::isfinite(c.fn) || !std::isfinite(c.ft) || !std::isfinite(c.overlap)) return false;
  }
  return std::isfinite(sim.kineticEnergy()) && std::isfinite(sim.elasticEnergy());
}

// A dense box: a 4 x 4 x 4 lattice of 1 mm spheres squeezed by 1 % into a box of six walls,
// with random velocities (seeded).
struct DenseBox {
  ParticleSet particles;
  std::vector<Wall> walls;
};

DenseBox denseBox(double speed) {
  DenseBox box;
  const double r = 1e-3, pitch = 1.98e-3;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        box.particles.add(Vec3(i, j, k) * pitch, r, kDensity, -1);
        box.particles.velocity.back() = speed * Vec3(u(random), u(random), u(random));
      }
  const Vec3 lo = Vec3::Constant(-r), hi = Vec3::Constant(3 * pitch + r);
  box.walls = boxWalls(lo, hi);
  return box;
}

double totalEnergy(const Simulation& sim) { return sim.kineticEnergy() + sim.elasticEnergy(); }

}  // namespace

class TestStability : public QObject {
  Q_OBJECT
 private slots:
  void timeStepAroundTheCriticalStep_data() {
    QTest::addColumn<double>("factor");
    QTest::newRow("0.5x") << 0.5;
    QTest::newRow("0.9x") << 0.9;
    QTest::newRow("1.0x") << 1.0;
    QTest::newRow("1.5x") << 1.5;
  }
  void timeStepAroundTheCriticalStep() {
    // The critical step sqrt(2 m / k) is exact for one contact of two equal spheres: two
    // spheres bounce between two walls for many collisions. At 1x it may go either way,
    // but never silently. (A dense box has stiffer modes: there even 0.5x of this step
    // grows the energy and is stopped; the automatic step, 0.1 sqrt(m / k), is safe.)
    QFETCH(double, factor);
    const double kn = 2e7, r = 1e-3;
    ParticleSet ps;
    ps.add(Vec3(-1.5 * r, 0, 0), r, kDensity, -1);
    ps.add(Vec3(1.5 * r, 0, 0), r, kDensity, -1);
    ps.velocity[0] = Vec3(0.5, 0, 0);
    ps.velocity[1] = Vec3(-0.2, 0, 0);
    const std::vector<Wall> walls = {Wall{Vec3(-3 * r, 0, 0), Vec3::UnitX(), Vec3::Zero(), {}},
                                     Wall{Vec3(3 * r, 0, 0), -Vec3::UnitX(), Vec3::Zero(), {}}};
    const double critical = stableTimeStep(ps, kn);
    Simulation sim(ps, walls, elastic(kn, factor * critical));
    const double start = totalEnergy(sim);
    const StepStatus status = sim.step(200000);
    QVERIFY(stateIsFinite(sim) || !status.ok);
    if (status.ok) {
      // Stable: the energy does not grow (at such coarse steps the scheme loses some at
      // each contact's start and end: 14 % over the run at 0.5x).
      QVERIFY2(totalEnergy(sim) <= 1.01 * start,
               qPrintable(QString("%1 -> %2 J").arg(start).arg(totalEnergy(sim))));
    } else {
      QVERIFY2(QString::fromStdString(status.message).contains("time step"),
               status.message.c_str());
    }
    if (factor <= 0.5) QVERIFY2(status.ok, status.message.c_str());
    if (factor >= 1.5) QVERIFY(!status.ok);
  }

  void sizeRatioOneToFifty() {
    // A 50 mm sphere and a 1 mm one collide head on at the small one's step: restitution 1.
    const double big = 25e-3, small = 0.5e-3, kn = 2e7;
    ParticleSet ps;
    ps.add(Vec3::Zero(), big, kDensity, -1);
    ps.add(Vec3(big + small + 1e-5, 0, 0), small, kDensity, -1);
    ps.velocity[1] = Vec3(-1.0, 0, 0);
    Simulation sim(ps, {}, elastic(kn, 0.1 * std::sqrt(mass(small) / kn)));
    const double start = sim.kineticEnergy();
    QVERIFY(sim.step(20000).ok);
    QVERIFY(sim.contacts().empty());  // they have separated
    QVERIFY(stateIsFinite(sim));
    // The tolerance is the scheme's: contact onset and end fall between steps.
    QVERIFY2(std::abs(sim.kineticEnergy() - start) <= 5e-3 * start,
             qPrintable(QString("%1 -> %2 J").arg(start).arg(sim.kineticEnergy())));
  }

  void stiffnessFromOneThousandToTenBillion_data() {
    QTest::addColumn<double>("kn");
    for (double kn : {1e3, 1e5, 1e7, 1e9, 1e10})
      QTest::newRow(qPrintable(QString::number(kn))) << kn;
  }
  void stiffnessFromOneThousandToTenBillion() {
    // Head-on elastic impact at a tenth of sqrt(m/k): restitution 1 to 2e-3 at any stiffness.
    QFETCH(double, kn);
    const double r = 1e-3;
    ParticleSet ps;
    ps.add(Vec3(-r - 1e-6, 0, 0), r, kDensity, -1);
    ps.add(Vec3(r + 1e-6, 0, 0), r, kDensity, -1);
    ps.velocity[0] = Vec3(0.1, 0, 0);
    ps.velocity[1] = Vec3(-0.1, 0, 0);
    const double dt = 0.1 * std::sqrt(mass(r) / kn);
    Simulation sim(ps, {}, elastic(kn, dt));
    // Contact time pi sqrt(m_eff / kn) plus the approach; run well past it.
    const double contact = std::numbers::pi * std::sqrt(0.5 * mass(r) / kn);
    const double approach = 2e-6 / 0.2;  // the gap closing at 0.2 m/s
    QVERIFY(sim.step(static_cast<std::int64_t>((approach + 3.0 * contact) / dt) + 100).ok);
    QVERIFY(sim.contacts().empty());
    const ParticleSet out = sim.state();
    QVERIFY2(std::abs(out.velocity[1].x() - 0.1) <= 2e-3 * 0.1,
             qPrintable(QString::number(out.velocity[1].x())));
  }

  void initialOverlaps_data() {
    QTest::addColumn<double>("overlap");
    QTest::newRow("1 %") << 0.01;
    QTest::newRow("10 %") << 0.10;
    QTest::newRow("30 %") << 0.30;
  }
  void initialOverlaps() {
    // Two spheres overlapping at rest push apart: their kinetic energy afterwards is at most
    // the elastic energy they started with, and nothing becomes non-finite.
    QFETCH(double, overlap);
    const double r = 1e-3, kn = 2e7;
    ParticleSet ps;
    ps.add(Vec3(-r + 0.5 * overlap * r, 0, 0), r, kDensity, -1);
    ps.add(Vec3(r - 0.5 * overlap * r, 0, 0), r, kDensity, -1);
    Simulation sim(ps, {}, elastic(kn, 0.1 * std::sqrt(mass(r) / kn)));
    const double stored = 0.5 * kn * std::pow(overlap * r, 2);
    QVERIFY(std::abs(sim.elasticEnergy() - stored) <= 1e-9 * stored);
    QVERIFY(sim.step(5000).ok);
    QVERIFY(sim.contacts().empty());
    QVERIFY(stateIsFinite(sim));
    QVERIFY2(sim.kineticEnergy() <= stored * (1.0 + 1e-3),
             qPrintable(QString("%1 J from %2 J").arg(sim.kineticEnergy()).arg(stored)));
  }

  void particleLaunchedAtAWall() {
    // 100 m/s into a floor: it bounces back at the same speed and stays on the inside.
    const double r = 1e-3, kn = 2e7;
    ParticleSet ps;
    ps.add(Vec3(0, 0, 2 * r), r, kDensity, -1);
    ps.velocity[0] = Vec3(0, 0, -100.0);
    const std::vector<Wall> floor = {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}};
    Simulation sim(ps, floor, elastic(kn, 0.1 * std::sqrt(mass(r) / kn)));
    QVERIFY(sim.step(20000).ok);
    const ParticleSet out = sim.state();
    QVERIFY(out.position[0].z() > r);
    QVERIFY2(std::abs(out.velocity[0].z() - 100.0) <= 1e-3 * 100.0,
             qPrintable(QString::number(out.velocity[0].z())));
  }

  void nanInTheInputIsRefusedOrStopped() {
    const double r = 1e-3, kn = 2e7;
    ParticleSet ps;
    ps.add(Vec3::Zero(), r, kDensity, -1);
    ps.add(Vec3(3 * r, 0, 0), r, kDensity, -1);
    // A NaN position is bad input, named.
    ParticleSet bad_position = ps;
    bad_position.position[1].y() = std::nan("");
    bool refused = false;
    try {
      Simulation sim(bad_position, {}, elastic(kn, 1e-7));
    } catch (const InputError& e) {
      refused = QString(e.what()).contains("particles[1]");
    }
    QVERIFY(refused);
    // A NaN velocity stops the run at the guard's next check, with a message.
    ParticleSet bad_velocity = ps;
    bad_velocity.velocity[0].x() = std::nan("");
    Simulation sim(bad_velocity, {}, elastic(kn, 1e-7));
    const StepStatus status = sim.step(100);
    QVERIFY(!status.ok);
    QVERIFY2(QString::fromStdString(status.message).contains("not finite"), status.message.c_str());
    QVERIFY(sim.stepCount() < 100);
  }

  void zeroMassAndZeroRadiusAreRefused() {
    for (const auto& [radius, density] : {std::pair{0.0, kDensity}, std::pair{1e-3, 0.0}}) {
      ParticleSet ps;
      ps.add(Vec3::Zero(), 1e-3, kDensity, -1);
      ps.add(Vec3(3e-3, 0, 0), radius, density, -1);
      bool refused = false;
      try {
        Simulation sim(ps, {}, elastic(2e7, 1e-7));
      } catch (const InputError& e) {
        refused =
            QString(e.what()).contains("particles[1]") && QString(e.what()).contains("must be > 0");
      }
      QVERIFY(refused);
    }
  }

  void particlesLeavingAnOpenDomainAndTheTrivialScenes() {
    // No walls: particles fly off to large distances without breaking the cell list.
    ParticleSet ps;
    ps.add(Vec3::Zero(), 1e-3, kDensity, -1);
    ps.add(Vec3(3e-3, 0, 0), 1e-3, kDensity, -1);
    ps.velocity[1] = Vec3(1e3, 0, 0);
    Simulation flying(ps, {}, elastic(2e7, 1e-6));
    QVERIFY(flying.step(10000).ok);  // 10 m away
    QVERIFY(stateIsFinite(flying));
    QVERIFY(flying.state().position[1].x() > 9.0);
    // One particle.
    ParticleSet one;
    one.add(Vec3::Zero(), 1e-3, kDensity, -1);
    one.velocity[0] = Vec3(0.1, 0, 0);
    Simulation single(one, {}, elastic(2e7, 1e-7));
    QVERIFY(single.step(1000).ok);
    QVERIFY(std::abs(single.state().position[0].x() - 1e-5) < 1e-15);
    // No particles.
    Simulation empty(ParticleSet{}, boxWalls(Vec3::Constant(-1e-3), Vec3::Constant(1e-3)),
                     elastic(2e7, 1e-7));
    QVERIFY(empty.step(100).ok);
    QCOMPARE(empty.kineticEnergy(), 0.0);
    QVERIFY(empty.contacts().empty());
  }

  void longRunEnergyDriftIsBounded() {
    // A dense box without damping over 1e6 steps at a tenth of sqrt(m/k): kinetic plus
    // elastic energy stays within 1 % of its start (measured drift printed).
    const double kn = 2e7;
    const DenseBox box = denseBox(0.05);
    Simulation sim(box.particles, box.walls, elastic(kn, 0.1 * std::sqrt(mass(1e-3) / kn)));
    const double start = totalEnergy(sim);
    double low = start, high = start;
    for (int chunk = 0; chunk < 100; ++chunk) {
      const StepStatus status = sim.step(10000);
      QVERIFY2(status.ok, status.message.c_str());
      low = std::min(low, totalEnergy(sim));
      high = std::max(high, totalEnergy(sim));
    }
    QVERIFY(stateIsFinite(sim));
    qInfo("energy over 1e6 steps: start %.6g J, min %.6g J, max %.6g J, end %.6g J (drift %.2e)",
          start, low, high, totalEnergy(sim), (totalEnergy(sim) - start) / start);
    QVERIFY(high - start <= 0.01 * start);
    QVERIFY(start - low <= 0.01 * start);
  }
};

QTEST_APPLESS_MAIN(TestStability)
#include "test_stability.moc"
