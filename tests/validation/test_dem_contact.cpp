// DEM engine against analytic answers (tolerances stated per test), and determinism
// across thread counts.
#include <QtTest>

#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/rolling_resistance.hpp"
#include "dem/simulation.hpp"
#include "validation/analytic_setup.hpp"

using namespace soilfabric;
using namespace soilfabric::dem;

using namespace soilfabric::test;

namespace {

ParticleSet spheres(const std::vector<std::pair<Vec3, double>>& centres_radii) {
  ParticleSet ps;
  for (const auto& [x, r] : centres_radii) ps.add(x, r, kDensity, -1);
  return ps;
}

// 6,144 spheres (above the parallel threshold, and more than one chunk of the chunked
// sums and list build) on a lattice, moving at random up to `speed` (m/s) per axis, in a
// box of six walls, one moving in, one servo-driven: every parallel loop runs.
struct CollidingLattice {
  ParticleSet particles;
  std::vector<Wall> box;
};
CollidingLattice collidingLattice(std::uint64_t seed = 11, double speed = 0.5) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CollidingLattice c;
  for (int k = 0; k < 6144; ++k) {
    c.particles.add(Vec3(k % 16, k / 16 % 16, k / 256) * 1.05e-3, 4e-4 + 5e-5 * (k % 3), kDensity,
                    -1);  // no overlaps
    c.particles.velocity.back() = Vec3(u(rng), u(rng), u(rng)) * speed;
  }
  const double lo = -0.6e-3, hi = 15 * 1.05e-3 + 0.6e-3;  // m, 0.1 mm from the largest
  const double top = 23 * 1.05e-3 + 0.6e-3;
  c.box = {{Vec3(lo, 0, 0), Vec3::UnitX(), Vec3::Zero(), {}},
           {Vec3(hi, 0, 0), -Vec3::UnitX(), Vec3::Zero(), WallServo{0.5, 0.5, 0.05}},
           {Vec3(0, lo, 0), Vec3::UnitY(), Vec3::Zero(), {}},
           {Vec3(0, hi, 0), -Vec3::UnitY(), Vec3::Zero(), {}},
           {Vec3(0, 0, lo), Vec3::UnitZ(), Vec3::Zero(), {}},
           {Vec3(0, 0, top), -Vec3::UnitZ(), Vec3(0, 0, -0.05), {}}};
  return c;
}

// 125 spheres of three sizes in a closed box, thrown about fast and spinning: contacts
// with walls and particles open, slide, roll and part within a few hundred steps.
CollidingLattice agitatedBox() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CollidingLattice c;
  for (int k = 0; k < 125; ++k) {
    c.particles.add(Vec3(k % 5 - 2, k / 5 % 5 - 2, k / 25 - 2) * 2.05e-3, 1e-3 - 1e-4 * (k % 3),
                    kDensity, -1);
    c.particles.velocity.back() = Vec3(u(rng), u(rng), u(rng)) * 2.0;
    c.particles.angular_velocity.back() = Vec3(u(rng), u(rng), u(rng)) * 500.0;
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
      point[axis] = side * 5.2e-3;
      normal[axis] = -side;
      c.box.push_back({point, normal, Vec3::Zero(), {}});
    }
  }
  return c;
}

// Runs a two-body collision until the bodies separate; returns the contact duration.
double collide(Simulation& sim, std::int64_t max_steps) {
  double start = -1.0, end = -1.0;
  for (std::int64_t k = 0; k < max_steps; ++k) {
    sim.step(1);
    const bool touching = !sim.contacts().empty();
    if (touching && start < 0.0) start = sim.time() - sim.dt();
    if (!touching && start >= 0.0) {
      end = sim.time() - sim.dt();
      break;
    }
  }
  return end - start;
}

}  // namespace

class TestDemContact : public QObject {
  Q_OBJECT
 private slots:
  void headOnElasticImpact() {
    // Two equal spheres, no damping: restitution 1 and contact time pi sqrt(m_eff/kn).
    const double r = 1e-3, kn = 2e7, v = 0.1;
    ParticleSet ps = spheres({{Vec3(-1.001e-3, 0, 0), r}, {Vec3(1.001e-3, 0, 0), r}});
    ps.velocity[0] = Vec3(v, 0, 0);
    ps.velocity[1] = Vec3(-v, 0, 0);
    const double m_eff = 0.5 * mass(r);
    const double t_contact = std::numbers::pi * std::sqrt(m_eff / kn);
    Simulation sim(ps, {}, frictionless(kn, t_contact / 2000.0));
    const double measured = collide(sim, 200000);
    QVERIFY2(std::abs(measured - t_contact) < 2e-3 * t_contact,  // one step of 1/2000
             qPrintable(QString("%1 vs %2").arg(measured).arg(t_contact)));
    const ParticleSet after = sim.state();
    QVERIFY(std::abs(after.velocity[0].x() + v) < 1e-6 * v);
    QVERIFY(std::abs(after.velocity[1].x() - v) < 1e-6 * v);
  }

  void aSphereFromAfarStillMeetsItsPartner() {
    // The list builds keep a wider search's pairs until a particle has moved too far for
    // them to be complete: a sphere that starts 40 radii away, far beyond that search,
    // must still be listed in time to hit the other one (equal masses, no damping: they
    // exchange velocities).
    const double r = 1e-3, kn = 1e4, v = 10.0;
    ParticleSet ps = spheres({{Vec3::Zero(), r}, {Vec3(42.0 * r, 0, 0), r}});
    ps.velocity[1] = Vec3(-v, 0, 0);
    const double t_contact = std::numbers::pi * std::sqrt(0.5 * mass(r) / kn);
    Simulation sim(ps, {}, frictionless(kn, t_contact / 50.0));
    QVERIFY(sim.contacts().empty());
    const auto steps = static_cast<std::int64_t>((40.0 * r / v + 2.0 * t_contact) / sim.dt());
    QVERIFY(sim.step(steps).ok);
    const ParticleSet after = sim.state();
    QVERIFY2(std::abs(after.velocity[0].x() + v) < 1e-3 * v,
             qPrintable(QString::number(after.velocity[0].x())));
    QVERIFY(std::abs(after.velocity[1].x()) < 1e-3 * v);
  }

  void dampedImpactGivesTheRestitutionAsked_data() {
    QTest::addColumn<double>("e");
    QTest::addColumn<double>("r2");
    QTest::addColumn<bool>("tension");
    QTest::newRow("e 0.5 equal") << 0.5 << 1e-3 << true;
    QTest::newRow("e 0.5 unequal") << 0.5 << 1.6e-3 << true;
    QTest::newRow("e 0.9 unequal") << 0.9 << 0.7e-3 << true;
    QTest::newRow("e 0.2 unequal") << 0.2 << 1.3e-3 << true;
    // Without tension the contact ends when the force reaches zero, before the overlap
    // closes: the conversion solves for that law (underdamped, critical, overdamped).
    QTest::newRow("no tension, e 0.5 equal") << 0.5 << 1e-3 << false;
    QTest::newRow("no tension, e 0.9 unequal") << 0.9 << 0.7e-3 << false;
    QTest::newRow("no tension, e 0.2 unequal") << 0.2 << 1.3e-3 << false;
    QTest::newRow("no tension, e 0.1 overdamped") << 0.1 << 1.3e-3 << false;
    QTest::newRow("no tension, e 0.02 overdamped") << 0.02 << 1.6e-3 << false;
  }
  void dampedImpactGivesTheRestitutionAsked() {
    QFETCH(double, e);
    QFETCH(double, r2);
    QFETCH(bool, tension);
    const double r1 = 1e-3, kn = 2e7;
    ParticleSet ps = spheres({{Vec3(-r1 - 1e-6, 0, 0), r1}, {Vec3(r2 + 1e-6, 0, 0), r2}});
    ps.velocity[0] = Vec3(0.2, 0, 0);
    SimulationSettings s = frictionless(kn, 0.0);
    s.particle.restitution = e;
    s.particle.tension = tension;
    const double m_eff = mass(r1) * mass(r2) / (mass(r1) + mass(r2));
    s.dt = std::sqrt(m_eff / kn) / 2000.0;
    Simulation sim(ps, {}, s);
    collide(sim, 2000000);
    const ParticleSet after = sim.state();
    const double measured = (after.velocity[1].x() - after.velocity[0].x()) / 0.2;
    QVERIFY2(std::abs(measured - e) < 2e-3 * std::max(e, 0.2),
             qPrintable(QString::number(measured)));
    // Momentum is conserved whatever the damping.
    const double p0 = mass(r1) * 0.2;
    const double p1 = mass(r1) * after.velocity[0].x() + mass(r2) * after.velocity[1].x();
    QVERIFY(std::abs(p1 - p0) < 1e-9 * p0);
  }

  void restitutionOverrideDampsContactsUntilRestored() {
    // An undamped law overridden to e = 0.4, for a wall bounce and a pair collision; once
    // restored, a bounce is elastic again (tolerance as above).
    const double r = 1e-3, kn = 1e7, speed = 0.3;
    ParticleSet ps = spheres({{Vec3(0, 0, r + 1e-6), r}, {Vec3(0, 0, 3 * r + 3e-6), r}});
    ps.velocity[0] = Vec3(0, 0, -speed);
    SimulationSettings s = frictionless(kn, std::sqrt(mass(r) / kn) / 2000.0);
    Simulation sim(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
    sim.setNormalRestitution(0.4);
    collide(sim, 2000000);  // off the wall
    const double bounced = sim.state().velocity[0].z() / speed;
    QVERIFY2(std::abs(bounced - 0.4) < 2e-3, qPrintable(QString::number(bounced)));
    const double v_up = sim.state().velocity[0].z();
    collide(sim, 2000000);  // into the sphere above, at rest
    const ParticleSet after = sim.state();
    const double pair = (after.velocity[1].z() - after.velocity[0].z()) / v_up;
    QVERIFY2(std::abs(pair - 0.4) < 2e-3, qPrintable(QString::number(pair)));
    // Overridden and restored before the bounce: elastic.
    Simulation restored(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
    restored.setNormalRestitution(0.4);
    restored.setNormalRestitution(std::nullopt);
    collide(restored, 2000000);
    const double elastic = restored.state().velocity[0].z() / speed;
    QVERIFY2(std::abs(elastic - 1.0) < 2e-3, qPrintable(QString::number(elastic)));
    for (const double bad : {0.0, -0.5, 1.5}) {
      QVERIFY_THROWS_EXCEPTION(InputError, sim.setNormalRestitution(bad));
    }
  }

  void restitutionWithoutTensionMatchesTheIntegratedContact_data() {
    QTest::addColumn<double>("zeta");
    for (double z : {0.02, 0.3, 0.7071, 0.95, 1.0, 1.05, 2.0, 6.0})
      QTest::newRow(qPrintable(QString("zeta %1").arg(z))) << z;
  }
  void restitutionWithoutTensionMatchesTheIntegratedContact() {
    // x'' + 2 zeta x' + x = 0 from x = 0, x' = 1 (unit approach speed and 1/omega),
    // integrated by RK4 at 1/20000 of the time scale until the force x + 2 zeta x' is zero:
    // the rebound speed there against the closed form.
    QFETCH(double, zeta);
    const double h = 5e-5 / std::max(1.0, zeta);
    double x = 0.0, v = 1.0;
    const auto acceleration = [&](double xs, double vs) { return -2.0 * zeta * vs - xs; };
    while (true) {
      const double k1x = v, k1v = acceleration(x, v);
      const double k2x = v + 0.5 * h * k1v,
                   k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v,
                   k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
      const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
      const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (xn + 2.0 * zeta * vn <= 0.0 || xn <= 0.0) break;
      x = xn;
      v = vn;
    }
    const double closed = dem::restitutionWithoutTension(zeta);
    QVERIFY2(std::abs(-v - closed) < 1e-3 * closed,
             qPrintable(QString("%1 vs %2").arg(-v).arg(closed)));
    // The conversion inverts it; with tension it is the textbook formula's inverse.
    QVERIFY(std::abs(dem::dampingRatio(closed, false) - zeta) < 1e-9 * zeta);
    if (zeta < 1.0) {
      const double e_tension = std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
      QVERIFY(std::abs(dem::dampingRatio(e_tension, true) - zeta) < 1e-9 * zeta);
      QVERIFY(closed > e_tension);  // the contact ends before the overlap closes
    }
  }

  void sphereBouncesOffAWall() {
    const double r = 1e-3, kn = 1e7, e = 0.7;
    ParticleSet ps = spheres({{Vec3(0, 0, r + 1e-6), r}});
    ps.velocity[0] = Vec3(0, 0, -0.3);
    SimulationSettings s = frictionless(kn, std::sqrt(mass(r) / kn) / 2000.0);
    s.wall.restitution = e;
    Simulation sim(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
    collide(sim, 2000000);
    const double measured = sim.state().velocity[0].z() / 0.3;
    QVERIFY2(std::abs(measured - e) < 2e-3, qPrintable(QString::number(measured)));
  }

  void sphereRestingUnderGravity() {
    // Static overlap m g / kn, within 0.1 %.
    const double r = 1e-3, kn = 1e5, g = 9.81;
    ParticleSet ps = spheres({{Vec3(0, 0, r), r}});
    SimulationSettings s = frictionless(kn, 0.05 * std::sqrt(mass(r) / kn));
    s.gravity = Vec3(0, 0, -g);
    s.wall.restitution = 0.3;
    s.particle.tension = s.wall.tension = false;
    Simulation sim(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
    sim.step(200000);
    const double overlap = r - sim.state().position[0].z();
    const double expected = mass(r) * g / kn;
    QVERIFY2(std::abs(overlap - expected) < 1e-3 * expected,
             qPrintable(QString("%1 vs %2").arg(overlap).arg(expected)));
    QVERIFY(std::abs(sim.wallForce(0).z() + mass(r) * g) <
            1e-3 * mass(r) * g);  // pushes down on the wall
  }

  void energyIsConservedWithoutDamping() {
    // 64 frictionless spheres rattling in a closed box for 50,000 steps.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleSet ps;
    const double r = 1e-3, kn = 1e6;
    for (int k = 0; k < 64; ++k) {
      ps.add(Vec3((k % 4 - 1.5) * 2.5e-3, (k / 4 % 4 - 1.5) * 2.5e-3, (k / 16 - 1.5) * 2.5e-3),
             r * (0.8 + 0.2 * (k % 3)), kDensity, -1);
      ps.velocity.back() = Vec3(u(rng), u(rng), u(rng)) * 0.2;
    }
    std::vector<Wall> box;
    for (int axis = 0; axis < 3; ++axis) {
      for (double side : {-1.0, 1.0}) {
        Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
        point[axis] = side * 5.5e-3;
        normal[axis] = -side;
        box.push_back({point, normal, Vec3::Zero(), {}});
      }
    }
    Simulation sim(ps, box, frictionless(kn, 0.02 * std::sqrt(mass(0.8 * r) / kn)));
    const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
    double worst = 0.0;
    for (int block = 0; block < 50; ++block) {
      QVERIFY(sim.step(1000).ok);
      worst = std::max(worst, std::abs(sim.kineticEnergy() + sim.elasticEnergy() - e0) / e0);
    }
    QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));
    QVERIFY(!sim.contacts().empty() || worst >= 0.0);
  }

  void slidingFrictionCapsTheTangentialForce() {
    // A sphere pressed onto a wall and dragged sideways: |Ft| = mu Fn once it slides.
    const double r = 1e-3, kn = 1e6, mu = 0.3, g = 1000.0;
    // Start at the static overlap m g / kn, so the normal force is steady.
    ParticleSet ps = spheres({{Vec3(0, 0, r - mass(r) * g / kn), r}});
    ps.velocity[0] = Vec3(0.5, 0, 0);
    SimulationSettings s;
    s.particle = {kn, kn, 0.0, 0.0, mu, std::nullopt, true};
    s.wall = s.particle;
    s.dt = 0.02 * std::sqrt(mass(r) / kn);
    s.gravity = Vec3(0, 0, -g);  // keeps it pressed on the wall
    Simulation sim(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
    sim.step(200);
    const auto c = sim.contacts();
    QCOMPARE(c.size(), std::size_t{1});
    QVERIFY2(std::abs(c[0].ft - mu * c[0].fn) < 1e-9 * c[0].fn,
             qPrintable(QString("%1 vs %2").arg(c[0].ft).arg(mu * c[0].fn)));
  }

  void rollingMomentGrowsThenCapsAtEtaMuFnR() {
    // Contact normal z, the first body spinning about x relative to the second.
    const Vec3 n = Vec3::UnitZ(), omega(10.0, 0, 0);
    const double r_eff = 5e-4, fn = 2.0, kr = 0.12 * 2e7, eta_mu = 1.0 * 0.5, dt = 1e-7;
    Vec3 rolling = Vec3::Zero();
    const Vec3 first = rollingMoment(n, omega, r_eff, fn, kr, eta_mu, dt, rolling);
    // Elastic stage: M = -kr r_eff^2 omega_t dt after one step, opposing the spin.
    QVERIFY((first - (-kr * r_eff * r_eff * dt * omega)).norm() < 1e-12 * first.norm());
    Vec3 m = first;
    for (int k = 0; k < 100000; ++k)
      m = rollingMoment(n, omega, r_eff, fn, kr, eta_mu, dt, rolling);
    const double cap = eta_mu * fn * r_eff;
    QVERIFY2(std::abs(m.norm() - cap) < 1e-12 * cap,
             qPrintable(QString("%1 vs %2").arg(m.norm()).arg(cap)));
    QVERIFY(m.dot(omega) < 0.0);
    // A spin about the normal is twisting, not rolling: no moment.
    Vec3 twist = Vec3::Zero();
    QVERIFY(rollingMoment(n, Vec3(0, 0, 50.0), r_eff, fn, kr, eta_mu, dt, twist).norm() == 0.0);
  }

  void rollingResistanceStopsARollingSphere() {
    // A sphere rolling on the floor under gravity keeps its speed without rolling
    // resistance; with it, the capped moment eta mu m g r decelerates it at
    // a = eta mu g / (1 + 2/5) (moment over r (m + I / r^2)), once the rolling spring is
    // saturated (a few microseconds here).
    const double r = 1e-3, kn = 1e6, g = 9.81;
    const auto final_speed = [&](double beta) {
      ParticleSet ps = spheres({{Vec3(0, 0, r - mass(r) * g / kn), r}});
      ps.velocity[0] = Vec3(0.05, 0, 0);
      ps.angular_velocity[0] = Vec3(0, 0.05 / r, 0);  // rolling without slip
      SimulationSettings s;
      s.particle = {kn, kn, 0.0, 0.0, 0.5, std::nullopt, false, beta, 1.0};
      s.wall = s.particle;
      s.wall.gn = 1e3;
      s.gravity = Vec3(0, 0, -g);
      s.dt = 0.02 * std::sqrt(mass(r) / kn);
      Simulation sim(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
      sim.step(100000);
      return std::pair{sim.state().velocity[0].x(), sim.time()};
    };
    const double free_roll = final_speed(0.0).first;
    QVERIFY2(std::abs(free_roll - 0.05) < 1e-3 * 0.05, qPrintable(QString::number(free_roll)));
    const auto [resisted, t] = final_speed(0.12);
    const double expected = 0.05 - 1.0 * 0.5 * g / 1.4 * t;
    QVERIFY2(std::abs(resisted - expected) < 0.02 * expected,
             qPrintable(QString("%1 vs %2").arg(resisted).arg(expected)));
  }

  void unstableStepIsStoppedWithAReason() {
    // 1.5 times the stable limit: the contact spring blows up; the guard must stop it.
    const double r = 1e-3, kn = 2e7;
    ParticleSet ps = spheres({{Vec3(-1.001e-3, 0, 0), r}, {Vec3(1.001e-3, 0, 0), r}});
    ps.velocity[0] = Vec3(0.1, 0, 0);
    ps.velocity[1] = Vec3(-0.1, 0, 0);
    const double limit = stableTimeStep(ps, kn);
    Simulation stable(ps, {}, frictionless(kn, 0.9 * limit));
    QVERIFY(stable.step(20000).ok);
    Simulation sim(ps, {}, frictionless(kn, 1.5 * limit));
    const StepStatus status = sim.step(20000);
    QVERIFY(!status.ok);
    QVERIFY2(QString::fromStdString(status.message).contains("time step"), status.message.c_str());
    QVERIFY(sim.stepCount() < 20000);
  }

  void movingWallWorkIsNotMistakenForInstability() {
    // A piston squeezes a column of two spheres onto the floor: energy rises by the
    // piston's work only, and the forces balance along the column.
    const double r = 1e-3, kn = 2e7;
    ParticleSet ps = spheres({{Vec3(0, 0, r), r}, {Vec3(0, 0, 3 * r), r}});
    SimulationSettings s = frictionless(kn, 0.05 * std::sqrt(mass(r) / kn));
    s.particle.gn = s.wall.gn = 2e4;
    const std::vector<Wall> walls = {
        Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}},
        Wall{Vec3(0, 0, 4.05e-3), -Vec3::UnitZ(), Vec3(0, 0, -0.05), {}}};
    Simulation sim(ps, walls, s);
    const StepStatus status = sim.step(static_cast<std::int64_t>(4e-3 / s.dt));
    QVERIFY2(status.ok, status.message.c_str());
    const auto contacts = sim.contacts();
    QCOMPARE(contacts.size(), std::size_t{3});
    for (const ContactRow& c : contacts) {
      QVERIFY(std::abs(c.fn - contacts[0].fn) < 0.05 * contacts[0].fn);  // quasi-static column
    }
    QVERIFY(std::abs(sim.wallForce(0).z() + contacts[0].fn) < 0.05 * contacts[0].fn);
  }

  void obliqueImpactSlidingVersusSticking() {
    // A sphere hits the floor obliquely (tangential damping off, no tension). Sliding
    // throughout, the tangential impulse is mu times the normal one: dv_t = -mu dv_n and
    // dw = 5/2 mu dv_n / r. Sticking (small v_t) takes less than that impulse.
    const double r = 1e-3, kn = 1e7, e = 0.5, mu = 0.1, vn = 0.1;
    const auto impact = [&](double vt) {
      ParticleSet ps = spheres({{Vec3(0, 0, r + 1e-7), r}});
      ps.velocity[0] = Vec3(vt, 0, -vn);
      SimulationSettings s;
      s.particle = {kn, kn, 0.0, 0.0, mu, e, false, 0.0, 1.0};
      s.wall = s.particle;
      s.dt = std::sqrt(mass(r) / kn) / 2000.0;
      Simulation sim(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
      collide(sim, 4000000);
      return sim.state();
    };
    const ParticleSet slid = impact(1.0);
    const double impulse = mu * (vn + slid.velocity[0].z());  // mu times the normal dv
    QVERIFY2(std::abs((1.0 - slid.velocity[0].x()) - impulse) < 0.01 * impulse,
             qPrintable(QString::number(1.0 - slid.velocity[0].x())));
    QVERIFY(std::abs(std::abs(slid.angular_velocity[0].y()) - 2.5 * impulse / r) <
            0.01 * 2.5 * impulse / r);
    const ParticleSet stuck = impact(0.002);
    QVERIFY(std::abs(0.002 - stuck.velocity[0].x()) < 0.999 * impulse);
    QVERIFY(std::abs(stuck.velocity[0].z() - slid.velocity[0].z()) <
            1e-3 * vn);  // normal part unchanged
    // Without tension too, the wall contact's damping gives the restitution asked.
    QVERIFY2(std::abs(slid.velocity[0].z() - e * vn) < 2e-3 * e * vn,
             qPrintable(QString::number(slid.velocity[0].z() / vn)));
  }

  void obliqueImpactWithTangentialPeriodOfTheNormalOne() {
    // The linear law's analytic oblique impact (no damping, no rolling resistance): with
    // kt/kn = 2/7 the tangential spring, loaded through the effective mass m I/(I + m R^2)
    // = 2m/7 of a solid sphere at its contact point (m/7 for two equal spheres, against
    // m/2 normally), oscillates with the normal contact's own period. So the ratio Ft/Fn is
    // (2/7) v_t/v_n throughout the impact. Above that friction the contact sticks, and it
    // leaves with the contact point's tangential velocity exactly reversed: the sphere
    // keeps 3/7 of its tangential velocity and spins at 10/7 v_t / R. Below it, the contact
    // slides from the start: dv_t = -mu dv_n = -2 mu v_n. Tolerances: 1e-8 of v_t on the
    // wall, whose normal stays put (measured 1e-10 at steps of 1/2000 of the contact time);
    // 1e-3 for the pair, whose line of centres turns by about 3e-4 rad during the contact
    // (measured 3e-4).
    const double r = 1e-3, kn = 1e7, kt = kn * 2.0 / 7.0, vn = 0.1, vt = 0.1;
    const double threshold = 2.0 / 7.0 * vt / vn;
    const auto law = [&](double mu) {
      SimulationSettings s;
      s.particle = {kn, kt, 0.0, 0.0, mu, std::nullopt, false, 0.0, 1.0};
      s.wall = s.particle;
      s.dt = std::numbers::pi * std::sqrt(mass(r) / kn) / 2000.0;
      return s;
    };
    const auto onWall = [&](double mu) {
      ParticleSet ps = spheres({{Vec3(0, 0, r + 1e-7), r}});
      ps.velocity[0] = Vec3(vt, 0, -vn);
      Simulation sim(ps, {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}}, law(mu));
      collide(sim, 1000000);
      return sim.state();
    };
    const double tol = 1e-8 * vt;
    const ParticleSet stuck = onWall(1.05 * threshold);
    QVERIFY2(std::abs(stuck.velocity[0].x() - 3.0 / 7.0 * vt) < tol,
             qPrintable(QString::number(stuck.velocity[0].x() / vt, 'g', 10)));
    QVERIFY2(std::abs(stuck.angular_velocity[0].y() * r - 10.0 / 7.0 * vt) < tol,
             qPrintable(QString::number(stuck.angular_velocity[0].y() * r / vt, 'g', 10)));
    QVERIFY(std::abs(stuck.velocity[0].z() - vn) < 1e-3 * vn);  // elastic normal rebound
    const double mu_slide = 0.95 * threshold;
    const ParticleSet slid = onWall(mu_slide);
    QVERIFY2(std::abs(slid.velocity[0].x() - (vt - 2.0 * mu_slide * vn)) < tol,
             qPrintable(QString::number(slid.velocity[0].x() / vt, 'g', 10)));
    QVERIFY(std::abs(slid.angular_velocity[0].y() * r - 2.5 * 2.0 * mu_slide * vn) < tol);

    // Two equal spheres meeting head on along x, sliding past each other along y.
    ParticleSet pair = spheres({{Vec3(-r - 1e-7, 0, 0), r}, {Vec3(r + 1e-7, 0, 0), r}});
    pair.velocity[0] = Vec3(vn, vt, 0);
    pair.velocity[1] = Vec3(-vn, -vt, 0);
    Simulation sim(pair, {}, law(1.05 * threshold));
    collide(sim, 1000000);
    const ParticleSet after = sim.state();
    const double pair_tol = 1e-3 * vt;
    for (int i = 0; i < 2; ++i) {
      const double sign = i == 0 ? 1.0 : -1.0;
      QVERIFY2(std::abs(after.velocity[i].y() - sign * 3.0 / 7.0 * vt) < pair_tol,
               qPrintable(QString::number(after.velocity[i].y() / vt, 'g', 10)));
      QVERIFY2(std::abs(after.angular_velocity[i].z() * r + 10.0 / 7.0 * vt) < pair_tol,
               qPrintable(QString::number(after.angular_velocity[i].z() * r / vt, 'g', 10)));
      QVERIFY(std::abs(after.velocity[i].x() + sign * vn) < 1e-3 * vn);
    }
  }

  void sphereRollingOffAFixedSphereLeavesAtTheAnalyticAngle() {
    // A sphere released near the top of a fixed, larger one under gravity. Rolling without
    // slipping, energy gives v^2 = 10/7 g (R + r)(cos a0 - cos a), and the sphere leaves
    // where gravity's normal part no longer supplies the centripetal force: cos a = 10/17
    // cos a0 (54.0 degrees here). Frictionless, it slides off at cos a = 2/3 cos a0 (48.2
    // degrees). The contact normal turns by 54 degrees while the tangential spring carries
    // the friction, so the spring must turn with the tangent plane. With mu = 50 slipping
    // starts only 2 / (17 mu) rad before the sphere leaves. Tolerance 0.02 degrees
    // (measured: 0.002 rolling, 0.0002 sliding; without the spring's turn, 57.7 degrees).
    // Damping is off: the energy it takes would delay the leaving (0.1 degrees at 1e4 1/s).
    const double big = 5e-3, r = 1e-3, kn = 1e4, g = 9.81, a0 = 0.05;
    const auto leave = [&](double mu) {
      const double m = mass(r);
      const double reach = big + r - m * g * std::cos(a0) / kn;  // at rest on its spring
      ParticleSet ps =
          spheres({{Vec3::Zero(), big}, {reach * Vec3(std::sin(a0), 0.0, std::cos(a0)), r}});
      ps.fixed[0] = 1;
      SimulationSettings s;
      s.particle = {kn, kn, 0.0, 0.0, mu, std::nullopt, false, 0.0, 1.0};  // undamped
      s.wall = s.particle;
      s.gravity = Vec3(0, 0, -g);
      s.dt = 0.05 * std::sqrt(m / kn);
      Simulation sim(ps, {}, s);
      std::int64_t steps = 0;
      do {
        sim.step(1);
      } while (++steps < 2000000 && !sim.contacts().empty());
      const ParticleSet after = sim.state();
      const Vec3 d = after.position[1] - after.position[0];
      struct Leaving {
        bool left;
        double angle;       // of the line of centres from the vertical (degrees)
        double spin_ratio;  // spin r / speed: 1 when rolling
      };
      return Leaving{sim.contacts().empty(), std::acos(d.z() / d.norm()) * 180.0 / std::numbers::pi,
                     after.angular_velocity[1].norm() * r / after.velocity[1].norm()};
    };
    const auto rolled = leave(50.0);
    const double expected_rolling = std::acos(10.0 / 17.0 * std::cos(a0)) * 180 / std::numbers::pi;
    QVERIFY(rolled.left);
    QVERIFY2(std::abs(rolled.angle - expected_rolling) < 0.02,
             qPrintable(QString("%1 vs %2 degrees").arg(rolled.angle).arg(expected_rolling)));
    QVERIFY2(std::abs(rolled.spin_ratio - 1.0) < 0.01,
             qPrintable(QString::number(rolled.spin_ratio)));
    const auto slid = leave(0.0);
    const double expected_sliding = std::acos(2.0 / 3.0 * std::cos(a0)) * 180 / std::numbers::pi;
    QVERIFY(slid.left);
    QVERIFY2(std::abs(slid.angle - expected_sliding) < 0.02,
             qPrintable(QString("%1 vs %2 degrees").arg(slid.angle).arg(expected_sliding)));
    QVERIFY(slid.spin_ratio < 1e-9);  // no friction, no spin
  }

  void identicalForOneTwoAndFourThreads() {
    const auto [ps, box] = collidingLattice();
    SimulationSettings s;
    s.dt = 2e-7;
    std::vector<ParticleSet> results;
    std::vector<std::vector<double>> loads;
    std::vector<std::vector<Wall>> walls;
    std::vector<std::vector<double>> energies;
    for (int threads : {1, 2, 4}) {
      omp_set_num_threads(threads);
      Simulation sim(ps, box, s);
      loads.emplace_back();
      const double start = sim.kineticEnergy();
      for (int chunk = 0; chunk < 15; ++chunk) {
        QVERIFY(sim.step(100).ok);
        for (std::size_t w = 0; w < box.size(); ++w) loads.back().push_back(sim.wallLoad(w));
      }
      QVERIFY(sim.kineticEnergy() < 0.999 * start);  // damped collisions did happen
      energies.push_back({sim.kineticEnergy(), sim.elasticEnergy()});
      results.push_back(sim.state());
      walls.push_back(sim.walls());
    }
    QVERIFY(results[0] == results[1]);
    QVERIFY(results[0] == results[2]);
    QCOMPARE(loads[1], loads[0]);
    QCOMPARE(loads[2], loads[0]);
    QVERIFY(walls[1] == walls[0] && walls[2] == walls[0]);
    QCOMPARE(energies[1], energies[0]);
    QCOMPARE(energies[2], energies[0]);
    QVERIFY(walls[0][1].point.x() < box[1].point.x());  // the servo drove its wall in
  }

  void releasingTheListScratchChangesNothing() {
    // The list builds' kept storage given back between calls (as before a final result
    // is gathered) and allocated again by the next build: the same states to the bit.
    const auto [ps, box] = collidingLattice();
    SimulationSettings s;
    s.dt = 2e-7;
    omp_set_num_threads(2);
    std::vector<ParticleSet> results;
    int released = 0;  // calls after which the scratch held something
    for (const bool release : {false, true}) {
      Simulation sim(ps, box, s);
      for (int chunk = 0; chunk < 15; ++chunk) {
        QVERIFY(sim.step(100).ok);
        if (!release) continue;
        const std::size_t held = sim.memoryBytes();
        sim.releaseListScratch();
        QVERIFY(sim.memoryBytes() <= held);
        if (sim.memoryBytes() < held) ++released;
      }
      results.push_back(sim.state());
    }
    QVERIFY(released >= 2);  // lists were built again after a release
    QVERIFY(results[0] == results[1]);
  }

  void whenTheListsAreBuiltChangesNoSum() {
    // A thicker skin lists more pairs that are apart, as a list built at another step
    // does (a resumed run builds at other steps than one never stopped): the forces and
    // their order in every sum (list order) must be the same, so the states are the same
    // to the bit. (These 300 steps need no rebuild after the first.)
    // 6,144 spheres squeezed on a lattice, each pressing on its six neighbours, so that
    // most sums have more than two terms (two terms add alike in either order).
    ParticleSet ps;
    for (int k = 0; k < 6144; ++k)
      ps.add(Vec3(k % 16, k / 16 % 16, k / 256) * 1.05e-3, 5.3e-4 + 2e-6 * (k % 5), kDensity, -1);
    SimulationSettings s;
    s.dt = 1e-8;
    s.particle.kn = s.particle.kt = 2e5;
    std::vector<ParticleSet> results;
    for (double skin : {0.2, 1.0}) {  // 1.0 also lists the diagonal neighbours
      s.skin_fraction = skin;
      omp_set_num_threads(2);
      Simulation sim(ps, {}, s);
      QVERIFY(sim.particleContactCount() > 2 * ps.size());
      QVERIFY(sim.step(300).ok);
      results.push_back(sim.state());
    }
    QVERIFY(results[0] == results[1]);
  }

  void pairForcesConserveMomentum() {
    // Above the parallel threshold: with no walls and no gravity every contact force has
    // its reaction, so the total momentum stays what it was, through damped, sliding and
    // rolling collisions, on one thread (the pair loop adds both sides) and on two (the
    // particle loop gathers them).
    const ParticleSet ps = collidingLattice(13, 2.0).particles;  // without its walls
    SimulationSettings s;
    s.dt = 2e-7;
    s.particle.kn = s.particle.kt = 2e5;  // N/m: contacts of some 25 steps, many at a time
    s.particle.mu = 0.5;
    s.particle.beta = 0.12;
    const auto momentum = [](const ParticleSet& p) {
      Vec3 total = Vec3::Zero();
      double scale = 0.0;  // sum of |m v| (kg m/s): what rounding is relative to
      for (std::size_t i = 0; i < p.size(); ++i) {
        total += p.mass(i) * p.velocity[i];
        scale += p.mass(i) * p.velocity[i].norm();
      }
      return std::pair{total, scale};
    };
    const auto [before, scale] = momentum(ps);
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      Simulation sim(ps, {}, s);
      const double start = sim.kineticEnergy();
      std::size_t most_contacts = 0;
      for (int chunk = 0; chunk < 20; ++chunk) {
        QVERIFY(sim.step(100).ok);
        most_contacts = std::max(most_contacts, sim.particleContactCount());
      }
      QVERIFY(most_contacts > 100);
      QVERIFY(sim.kineticEnergy() < 0.99 * start);  // the collisions were damped
      const Vec3 after = momentum(sim.state()).first;
      QVERIFY2((after - before).norm() < 1e-12 * scale,
               qPrintable(QString("momentum changed by %1 of %2 kg m/s")
                              .arg((after - before).norm())
                              .arg(scale)));
    }
  }

  void specialisedForceLoopsGiveTheSameResults_data() {
    QTest::addColumn<double>("mu");
    QTest::addColumn<double>("beta");
    QTest::addColumn<double>("gn");
    QTest::addColumn<double>("gt");
    QTest::addColumn<double>("g");
    QTest::newRow("frictionless, undamped") << 0.0 << 0.0 << 0.0 << 0.0 << 0.0;
    QTest::newRow("friction only") << 0.5 << 0.0 << 0.0 << 0.0 << 0.0;
    QTest::newRow("friction, damped, no rolling") << 0.5 << 0.0 << 1.6e4 << 0.8e4 << 0.0;
    QTest::newRow("damped, no friction") << 0.0 << 0.12 << 1.6e4 << 0.8e4 << 0.0;
    QTest::newRow("friction and rolling, gravity") << 0.5 << 0.12 << 0.0 << 0.0 << -9.81;
    QTest::newRow("everything") << 0.5 << 0.12 << 1.6e4 << 0.8e4 << -9.81;
  }

  void specialisedForceLoopsGiveTheSameResults() {
    // The loop instantiated for a scene's features against the loop that computes all of
    // them: the same bytes, contacts with walls and particles, sliding and rolling included.
    QFETCH(double, mu);
    QFETCH(double, beta);
    QFETCH(double, gn);
    QFETCH(double, gt);
    QFETCH(double, g);
    const auto [ps, box] = agitatedBox();
    SimulationSettings s;
    s.particle.mu = s.wall.mu = mu;
    s.particle.beta = s.wall.beta = beta;
    s.particle.gn = s.wall.gn = gn;
    s.particle.gt = s.wall.gt = gt;
    s.gravity = Vec3(0, 0, g);
    s.dt = 1e-7;
    const ContactFeatures features = contactFeatures(s);
    QCOMPARE(features.friction, mu > 0);
    QCOMPARE(features.rolling, beta > 0 && mu > 0);
    QCOMPARE(features.damping, gn > 0 || gt > 0);
    QCOMPARE(features.gravity, g != 0);
    s.specialise = true;
    Simulation fast(ps, box, s);
    s.specialise = false;
    Simulation full(ps, box, s);
    std::size_t seen = 0;  // contacts met along the way
    for (int block = 0; block < 400; ++block) {
      QVERIFY(fast.step(10).ok);
      QVERIFY(full.step(10).ok);
      const std::vector<ContactRow> c = fast.contacts();
      seen += c.size();
      QVERIFY(c == full.contacts());
      QVERIFY(fast.state() == full.state());
    }
    QVERIFY2(seen > 100, qPrintable(QString::number(seen)));
  }

  void pairKernelMatchesScalarLaw_data() {
    QTest::addColumn<double>("beta");
    QTest::addColumn<bool>("tension");
    QTest::newRow("no rolling") << 0.0 << false;
    QTest::newRow("rolling") << 0.12 << false;
    QTest::newRow("rolling, tension") << 0.12 << true;
  }

  void pairKernelMatchesScalarLaw() {
    // The AVX-512 pair law (pair_kernel.hpp) against the scalar loop: the same bytes
    // through contacts that open, stick, slide, roll against their cap and part, with
    // walls; a lane that did one operation otherwise (a fused multiply-add, another
    // association) shows here.
    if (!pairKernelAvailable()) QSKIP("this processor has no AVX-512: only the scalar loop runs");
    QFETCH(double, beta);
    QFETCH(bool, tension);
    const auto [ps, box] = agitatedBox();
    SimulationSettings s;
    s.particle.mu = s.wall.mu = 0.5;
    s.particle.beta = s.wall.beta = beta;
    s.particle.gn = s.wall.gn = 1.6e4;
    s.particle.gt = s.wall.gt = 0.8e4;
    s.particle.tension = s.wall.tension = tension;
    s.dt = 1e-7;
    s.vector_pairs = true;
    Simulation vector(ps, box, s);
    s.vector_pairs = false;
    Simulation scalar(ps, box, s);
    std::size_t seen = 0, sliding = 0, pulling = 0;
    for (int block = 0; block < 400; ++block) {
      QVERIFY(vector.step(10).ok);
      QVERIFY(scalar.step(10).ok);
      const std::vector<ContactRow> c = vector.contacts();
      QVERIFY(c == scalar.contacts());
      QVERIFY(vector.state() == scalar.state());
      seen += c.size();
      for (const ContactRow& row : c) {
        if (row.ft >= 0.999 * 0.5 * std::abs(row.fn) && row.ft > 0.0) ++sliding;
        if (row.fn < 0.0) ++pulling;
      }
    }
    QVERIFY2(seen > 100 && sliding > 10,
             qPrintable(QString("%1 contacts, %2 sliding").arg(seen).arg(sliding)));
    if (tension) QVERIFY2(pulling > 0, "no contact pulled: the tension branch went unchecked");
  }

  void memoryAccountsForParticlesAndWallSlots() {
    ParticleSet ps;
    for (int k = 0; k < 100; ++k) ps.add(Vec3(k * 3e-3, 0, 0), 1e-3, kDensity, -1);
    SimulationSettings s;
    s.dt = 1e-7;
    const Simulation bare(ps, {}, s);
    const Simulation walled(ps, {Wall{Vec3(0, 0, -1e-3), Vec3::UnitZ(), Vec3::Zero(), {}}}, s);
    QVERIFY(bare.memoryBytes() >= 100 * (3 * sizeof(Vec3) + 2 * sizeof(double)));
    // A wall every particle touches adds a contact entry per particle: two springs, the
    // force, the normal force and the overlap.
    QVERIFY(walled.memoryBytes() - bare.memoryBytes() >=
            100 * (3 * sizeof(Vec3) + 2 * sizeof(double)));
  }
};

QTEST_APPLESS_MAIN(TestDemContact)
#include "test_dem_contact.moc"
