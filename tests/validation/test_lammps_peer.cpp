// SoilFabric's DEM engine against a peer code, step for step: the same particles, walls,
// law and time step run by dem::Simulation and by Debian's LAMMPS (pair gran/hooke/history,
// fix wall/gran hooke/history, fix nve/sphere), and the final states compared grain by
// grain. The two codes implement the same linear law (docs/lammps.md) and the same
// velocity Verlet; what remains is rounding and one documented difference: SoilFabric
// turns the tangential spring into the new tangent plane keeping its length, LAMMPS
// projects it (a second-order difference in the contact's rotation per step). The
// tolerances below are stated per case with the differences measured (docs/TESTING.md).
// Exits with 77 (CTest: skipped, never passed) when lmp is missing.
#include <QtTest>

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "common/number_format.hpp"
#include "dem/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/lammps_deck.hpp"
#include "validation/analytic_setup.hpp"

using namespace soilfabric;
using namespace soilfabric::dem;
using namespace soilfabric::test;

namespace {

// Final state of one grain as LAMMPS wrote it.
struct PeerState {
  Vec3 position, velocity, angular_velocity;
};

// The LAMMPS walls for SoilFabric's axis-aligned plane walls ("xplane lo NULL" for a wall
// facing +x, and so on) and for a cylinder about the z axis ("zcylinder R").
std::string wallFixes(const std::vector<Wall>& walls, const std::string& law) {
  std::string s;
  static const char* axes[] = {"xplane", "yplane", "zplane"};
  for (std::size_t w = 0; w < walls.size(); ++w) {
    if (walls[w].cylinder()) {
      s += "fix wall" + std::to_string(w) + " all wall/gran " + law + " zcylinder " +
           formatRoundTrip(walls[w].radius) + "\n";
      continue;
    }
    int axis = 0;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(walls[w].normal[a]) == 1.0) axis = a;
    }
    const std::string at = formatRoundTrip(walls[w].point[axis]);
    const bool facing_up = walls[w].normal[axis] > 0.0;
    s += "fix wall" + std::to_string(w) + " all wall/gran " + law + " " + axes[axis] + " " +
         (facing_up ? at + " NULL" : "NULL " + at) + "\n";
  }
  return s;
}

// Runs `steps` steps of the scene in LAMMPS inside `dir`; the final state by grain, in
// the order of `particles`. Empty when lmp failed (the reason is printed).
std::vector<PeerState> runLammps(const QString& dir, const ParticleSet& particles,
                                 const std::vector<Wall>& walls, const SimulationSettings& s,
                                 std::int64_t steps, const Vec3& lo, const Vec3& hi) {
  const std::string d = dir.toStdString();
  writeTextFileAtomically(d + "/peer.data", lammpsDataFile(particles, lo, hi, 1, std::nullopt));
  double r_min = 1e300;
  for (double r : particles.radius) r_min = std::min(r_min, r);
  std::string deck = lammpsRunHead("peer.data", s.skin_fraction * r_min, s.particle, s.dt);
  deck += wallFixes(walls, lammpsHookeLaw(s.wall, s.wall.gn));
  deck += "fix integrate all nve/sphere\nthermo 1000000000\nrun " + std::to_string(steps) + "\n";
  deck +=
      "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz modify sort id "
      "format float %.17g\n";
  writeTextFileAtomically(d + "/in.peer", deck);
  QProcess lmp;
  lmp.setWorkingDirectory(dir);
  lmp.setProcessChannelMode(QProcess::MergedChannels);
  lmp.start(QStandardPaths::findExecutable("lmp"), {"-in", "in.peer", "-log", "log.lammps"});
  const bool finished = lmp.waitForFinished(300000);
  const QString out = QString::fromUtf8(lmp.readAll());
  if (!finished || lmp.exitStatus() != QProcess::NormalExit || lmp.exitCode() != 0) {
    qWarning().noquote() << "lmp failed:\n" << out.right(3000);
    return {};
  }
  std::ifstream in(d + "/final.dump");
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  std::vector<PeerState> states(particles.size());
  std::size_t read = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::size_t id = 0;
    PeerState st;
    row >> id >> st.position.x() >> st.position.y() >> st.position.z() >> st.velocity.x() >>
        st.velocity.y() >> st.velocity.z() >> st.angular_velocity.x() >> st.angular_velocity.y() >>
        st.angular_velocity.z();
    if (!row || id < 1 || id > states.size()) return {};
    states[id - 1] = st;
    ++read;
  }
  if (read != states.size()) return {};
  return states;
}

// Largest differences between the two codes' final states, each over the scale given.
struct Difference {
  double position = 0.0, velocity = 0.0, angular_velocity = 0.0;
};

Difference compare(const ParticleSet& ours, const std::vector<PeerState>& theirs,
                   double length_scale, double speed_scale) {
  Difference d;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    d.position =
        std::max(d.position, (ours.position[i] - theirs[i].position).norm() / length_scale);
    d.velocity = std::max(d.velocity, (ours.velocity[i] - theirs[i].velocity).norm() / speed_scale);
    d.angular_velocity = std::max(d.angular_velocity,
                                  (ours.angular_velocity[i] - theirs[i].angular_velocity).norm() *
                                      ours.radius[i] / speed_scale);
  }
  return d;
}

ContactParameters frictionalLaw(double kn, bool tension) {
  ContactParameters c;
  c.kn = kn;
  c.kt = 0.8 * kn;
  c.gn = 2000.0;  // 1/s, about 0.1 of critical for the grains below
  c.gt = 1000.0;
  c.mu = 0.3;
  c.tension = tension;
  c.beta = 0.0;  // gran/hooke/history has no rolling resistance
  return c;
}

// What the contacts of a run did: collisions begun, and steps of contacts that slid
// (tangential force on the Coulomb limit) or stuck (below it).
struct ContactHistory {
  int collisions = 0;
  std::int64_t sliding = 0, sticking = 0;
};

// Runs `steps` steps one at a time, recording the contacts of each.
ContactHistory runRecording(Simulation& sim, std::int64_t steps, double mu) {
  ContactHistory h;
  std::vector<std::pair<std::int32_t, std::int32_t>> before;
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.step(1);
    std::vector<std::pair<std::int32_t, std::int32_t>> now;
    for (const ContactRow& c : sim.contacts()) {
      now.emplace_back(c.a, c.b);
      if (std::find(before.begin(), before.end(), now.back()) == before.end()) ++h.collisions;
      if (c.ft >= (1.0 - 1e-9) * mu * std::abs(c.fn)) {
        ++h.sliding;
      } else {
        ++h.sticking;
      }
    }
    before = std::move(now);
  }
  return h;
}

}  // namespace

class TestLammpsPeer : public QObject {
  Q_OBJECT

  QString lmp_;

 private slots:
  void initTestCase() {
    lmp_ = QStandardPaths::findExecutable("lmp");
    if (lmp_.isEmpty()) {
      std::fprintf(stderr, "lmp not found (Debian package lammps): skipped\n");
      std::exit(77);
    }
  }

  void obliqueWallImpactsWithSpin() {
    // Spheres hit a floor at incidence angles from normal to grazing, some spinning
    // before impact; damped, friction 0.3: contacts that stick and contacts that slide.
    // The floor's normal does not turn, so the codes do the same operations: measured
    // 2e-16 of vn apart (2026-12-21).
    const double r = 1e-3, kn = 1e3, vn = 0.2;
    SimulationSettings s;
    s.particle = frictionalLaw(kn, true);
    s.wall = s.particle;
    s.dt = std::sqrt(mass(r) / kn) / 50.0;
    const std::vector<Wall> floor = {{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}}};
    ParticleSet ps;
    for (int k = 0; k < 8; ++k) {
      // Far apart along y: each meets only the floor.
      ps.add(Vec3(0, 10 * r * k, r + 2e-5), r, kDensity, -1);
      ps.velocity.back() = Vec3(vn * std::tan(k * 0.2), 0, -vn);
      ps.angular_velocity.back() = Vec3(0, k % 2 == 0 ? 0.0 : 40.0 * k, 10.0 * k);
    }
    Simulation sim(ps, floor, s);
    const ContactHistory h = runRecording(sim, 400, s.wall.mu);  // a contact: 160 steps
    QCOMPARE(h.collisions, 8);
    QVERIFY(h.sliding > 0 && h.sticking > 0);
    QTemporaryDir tmp;
    const auto theirs =
        runLammps(tmp.path(), ps, floor, s, 400, Vec3(-0.1, -0.01, -0.01), Vec3(0.1, 0.09, 0.05));
    QVERIFY(!theirs.empty());
    const Difference d = compare(sim.state(), theirs, r, vn);
    std::printf("wall impacts: apart by %.3g r, %.3g vn, spin %.3g vn/r\n", d.position, d.velocity,
                d.angular_velocity);
    QVERIFY(d.position < 1e-12 && d.velocity < 1e-12 && d.angular_velocity < 1e-12);
  }

  void obliquePairImpactsTurnTheContact() {
    // Unequal spheres meet off-centre with spin about every axis, so the line of centres
    // turns during the contact and the tangential spring must follow it; damped without
    // tension (LAMMPS's limit_damping) and with it. Measured 7e-8 of v apart, all from
    // the spring's turning: with LAMMPS's projection in SoilFabric's law, 1e-14
    // (2026-12-21, docs/lammps.md).
    for (bool tension : {false, true}) {
      const double r = 1e-3, kn = 1e3, v = 0.2;
      SimulationSettings s;
      s.particle = frictionalLaw(kn, tension);
      s.wall = s.particle;
      s.dt = std::sqrt(mass(0.6 * r) / kn) / 50.0;
      ParticleSet ps;
      for (int k = 0; k < 6; ++k) {
        // B meets A along a line tilted by k x 12 degrees from the approach, 20 um apart.
        const double tilt = 0.21 * k;
        const Vec3 a(0, 20 * r * k, 0);
        const Vec3 line = Vec3(std::cos(tilt), std::sin(tilt), 0.2 * std::sin(tilt)).normalized();
        ps.add(a, r, kDensity, -1);
        ps.velocity.back() = Vec3(v, 0, 0);
        ps.angular_velocity.back() = Vec3(30.0 * k, -20.0, 50.0);
        ps.add(a + (1.6 * r + 2e-5) * line, 0.6 * r, 1.5 * kDensity, -1);
        ps.velocity.back() = Vec3(-v, 0.3 * v, 0);
        ps.angular_velocity.back() = Vec3(0, 60.0, -40.0 * k);
      }
      Simulation sim(ps, {}, s);
      const std::int64_t steps = 4000;  // a contact: about 140 steps
      const ContactHistory h = runRecording(sim, steps, s.particle.mu);
      QCOMPARE(h.collisions, 6);
      QVERIFY(h.sliding > 0 && h.sticking > 0);
      QTemporaryDir tmp;
      const auto theirs = runLammps(tmp.path(), ps, {}, s, steps, Vec3(-0.05, -0.05, -0.05),
                                    Vec3(0.05, 0.15, 0.05));
      QVERIFY(!theirs.empty());
      const Difference d = compare(sim.state(), theirs, r, v);
      std::printf("pair impacts (tension %d): apart by %.3g r, %.3g v, spin %.3g v/r\n", tension,
                  d.position, d.velocity, d.angular_velocity);
      QVERIFY(d.position < 1e-6 && d.velocity < 1e-6 && d.angular_velocity < 1e-6);
    }
  }

  void spinningSpheresInACylinder() {
    // Twelve spheres thrown at the curved wall of a cylinder (axis z through the origin)
    // and at each other, spinning, between a base and a lid: the curved wall's normal
    // turns with the sphere's position, so its springs turn as the pairs' do. Measured
    // 46 collisions and 1e-6 of v apart; with LAMMPS's projection, 5e-13 (2026-12-21).
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1e-3, kn = 1e3, v = 0.5, radius = 4 * r, h = 3 * r;
    ParticleSet ps;
    for (int k = 0; k < 12; ++k) {
      // Two rings of six, moving outwards and at random.
      const double angle = 2.0 * std::numbers::pi * (k % 6) / 6.0 + (k < 6 ? 0.0 : 0.5);
      const Vec3 out(std::cos(angle), std::sin(angle), 0.0);
      ps.add(2.6 * r * out + Vec3(0, 0, k < 6 ? -1.2 * r : 1.2 * r), r * (0.6 + 0.1 * (k % 4)),
             kDensity, -1);
      ps.velocity.back() = 0.6 * v * out + Vec3(u(rng), u(rng), u(rng)) * (0.4 * v);
      ps.angular_velocity.back() = Vec3(u(rng), u(rng), u(rng)) * (v / r);
    }
    const std::vector<Wall> cell = {{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), {}, radius},
                                    {Vec3(0, 0, -h), Vec3::UnitZ(), Vec3::Zero(), {}},
                                    {Vec3(0, 0, h), -Vec3::UnitZ(), Vec3::Zero(), {}}};
    SimulationSettings s;
    s.particle = frictionalLaw(kn, true);
    s.wall = s.particle;
    s.dt = std::sqrt(mass(0.6 * r) / kn) / 50.0;
    Simulation sim(ps, cell, s);
    const std::int64_t steps = 20000;
    const ContactHistory c = runRecording(sim, steps, s.particle.mu);
    QTemporaryDir tmp;
    const auto theirs = runLammps(tmp.path(), ps, cell, s, steps, Vec3::Constant(-2 * radius),
                                  Vec3::Constant(2 * radius));
    QVERIFY(!theirs.empty());
    const Difference d = compare(sim.state(), theirs, r, v);
    std::printf("cylinder, %d collisions: apart by %.3g r, %.3g v, spin %.3g v/r\n", c.collisions,
                d.position, d.velocity, d.angular_velocity);
    QVERIFY(c.collisions >= 20);
    QVERIFY(c.sliding > 0 && c.sticking > 0);
    QVERIFY(d.position < 1e-5 && d.velocity < 1e-5 && d.angular_velocity < 1e-5);
  }

  void frictionalGasInABox() {
    // 64 grains of three sizes at random speeds and spins in a box of six walls: 60
    // collisions in 5,000 steps, with walls, sliding and sticking. Measured
    // 2e-7 of v apart, 1e-7 of r (2026-12-21). The gas is chaotic: run longer, the
    // codes part as any two orders of summation would (printed at 20,000 steps;
    // docs/lammps.md).
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1e-3, kn = 1e3, v = 0.2, h = 4.5 * r;
    ParticleSet ps;
    for (int k = 0; k < 64; ++k) {
      const Vec3 at = Vec3(k % 4, k / 4 % 4, k / 16) * 2.2 * r - Vec3::Constant(3.3 * r);
      ps.add(at, r * (0.6 + 0.2 * (k % 3)), kDensity, -1);
      ps.velocity.back() = Vec3(u(rng), u(rng), u(rng)) * v;
      ps.angular_velocity.back() = Vec3(u(rng), u(rng), u(rng)) * (v / r);
    }
    std::vector<Wall> box;
    for (int axis = 0; axis < 3; ++axis) {
      for (double side : {-1.0, 1.0}) {
        const Vec3 normal = -side * Vec3::Unit(axis);
        box.push_back({side * h * Vec3::Unit(axis), normal, Vec3::Zero(), {}});
      }
    }
    SimulationSettings s;
    s.particle = frictionalLaw(kn, true);
    s.wall = s.particle;
    s.dt = std::sqrt(mass(0.6 * r) / kn) / 50.0;
    for (std::int64_t steps : {5000, 20000}) {
      Simulation sim(ps, box, s);
      const ContactHistory c = runRecording(sim, steps, s.particle.mu);
      QTemporaryDir tmp;
      const auto theirs =
          runLammps(tmp.path(), ps, box, s, steps, Vec3::Constant(-2 * h), Vec3::Constant(2 * h));
      QVERIFY(!theirs.empty());
      const Difference d = compare(sim.state(), theirs, r, v);
      std::printf("gas, %lld steps, %d collisions: apart by %.3g r, %.3g v, spin %.3g v/r\n",
                  static_cast<long long>(steps), c.collisions, d.position, d.velocity,
                  d.angular_velocity);
      if (steps == 5000) {
        QVERIFY(c.collisions >= 50);
        QVERIFY(c.sliding > 0 && c.sticking > 0);
        QVERIFY(d.position < 1e-5 && d.velocity < 1e-5 && d.angular_velocity < 1e-5);
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestLammpsPeer)
#include "test_lammps_peer.moc"
