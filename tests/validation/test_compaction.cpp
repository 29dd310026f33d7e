// Oedometric compaction: the stress servo reaches and holds its target within the
// tolerance, staged loading, velocity-driven piston, the time limit, bad input, and
// identical results on a rerun, and the frames it records.
#include <QtTest>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/error.hpp"
#include "oedometer/compaction.hpp"

using namespace soilfabric;
using namespace soilfabric::oedometer;

namespace {

constexpr double kR = 0.001;     // m
constexpr double kEdge = 0.006;  // m: a 3 x 3 x 3 stack of touching spheres fills it

// A simple cubic stack of 27 touching spheres centred in the 6 mm box: nine columns
// carrying the piston load straight to the base.
ParticleSet cubicStack() {
  ParticleSet ps;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) ps.add(2 * kR * Vec3(i - 1, j - 1, k - 1), kR, 2650.0, 0);
  return ps;
}

Scene oedometerScene() {
  Scene s;
  s.specimen.container = Container::box(Vec3::Constant(kEdge));
  s.contact.restitution = 0.2;  // strong damping: settles in a few thousand steps
  s.time.t_end = 0.02;
  s.stop.kinetic_energy = 1e-12;
  OedometerSection o;
  o.stress = 1e4;
  s.oedometer = o;
  return s;
}

double pistonArea() { return kEdge * kEdge; }

}  // namespace

class TestCompaction : public QObject {
  Q_OBJECT

 private slots:
  void servoHoldsTargetStress() {
    const Scene scene = oedometerScene();
    const CompactionResult r = compact(cubicStack(), scene);
    QVERIFY2(r.end == CompactionEnd::Settled, r.end_reason.c_str());
    const double target = scene.oedometer->stress;
    const double piston = r.series.piston_stress.back();
    QVERIFY2(std::abs(piston - target) <= scene.oedometer->tolerance * target,
             qPrintable(QString("piston %1 Pa").arg(piston)));
    // Columns without friction against the side walls: the base carries the same load.
    QVERIFY(std::abs(r.series.base_stress.back() - piston) < 0.02 * target);
    QVERIFY(r.series.kinetic_energy.back() < scene.stop.kinetic_energy);
    // The wall record agrees with the stress: load / area.
    QVERIFY(std::abs(r.walls[kPistonWall].load / r.walls[kPistonWall].area - piston) <
            1e-9 * target);
    QCOMPARE(r.walls[kPistonWall].area, pistonArea());
    // Strain of nine columns of three spheres, four springs in series each, in the
    // linear law: load per column F = sigma A / 9, shortening 4 F / kn.
    const double shortening = 4.0 * piston * pistonArea() / 9.0 / scene.contact.kn;
    const double strain = shortening / kEdge;
    QVERIFY2(
        std::abs(r.series.vertical_strain.back() - strain) < 0.05 * strain,
        qPrintable(
            QString("strain %1, expected %2").arg(r.series.vertical_strain.back()).arg(strain)));
    QVERIFY(r.end_reason.find("settled") != std::string::npos);
  }

  void stagedLoadingEndsOnTheLastStage() {
    Scene scene = oedometerScene();
    scene.oedometer->stages = {5e3, 2e4};
    const CompactionResult r = compact(cubicStack(), scene);
    QVERIFY2(r.end == CompactionEnd::Settled, r.end_reason.c_str());
    QVERIFY(std::abs(r.series.piston_stress.back() - 2e4) <= 0.01 * 2e4);
    QCOMPARE(r.series.stage.front(), 0.0);
    QCOMPARE(r.series.stage.back(), 1.0);
    for (std::size_t k = 1; k < r.series.stage.size(); ++k)
      QVERIFY(r.series.stage[k] >= r.series.stage[k - 1]);
  }

  void progressFollowsSettlingNotTheTimeLimit() {
    // Two stages that settle in a small share of the time limit: the progress never goes
    // back, is past half once the second stage runs, ends at 1, and runs well ahead of the
    // time used (by time alone it would end near r.steps / total steps).
    Scene scene = oedometerScene();
    scene.oedometer->stages = {5e3, 2e4};
    std::vector<CompactionProgress> seen;
    CompactionControl control;
    control.progress = [&](const CompactionProgress& p) { seen.push_back(p); };
    control.progress_every = std::chrono::milliseconds(0);  // at every check
    const CompactionResult r = compact(cubicStack(), scene, control);
    QVERIFY2(r.end == CompactionEnd::Settled, r.end_reason.c_str());
    QVERIFY(seen.size() >= 2);
    for (std::size_t k = 1; k < seen.size(); ++k) {
      QVERIFY(seen[k].fraction >= seen[k - 1].fraction);
      QVERIFY(seen[k].fraction <= (k + 1 < seen.size() ? 0.99 : 1.0));  // 1 only at the end
      // t_end, rounded up to whole steps.
      QVERIFY(seen[k].time_limit >= scene.time.t_end &&
              seen[k].time_limit < scene.time.t_end * (1 + 1e-5));
      if (seen[k].stage == 1) QVERIFY2(seen[k].fraction >= 0.5, qPrintable(QString::number(k)));
    }
    QCOMPARE(seen.back().fraction, 1.0);
    // Settled: the last check's unbalanced force ratio was measured and below its limit.
    QVERIFY(scene.stop.unbalanced_force.has_value());
    QVERIFY2(seen.back().unbalanced_force > 0.0 &&
                 seen.back().unbalanced_force < *scene.stop.unbalanced_force,
             qPrintable(QString::number(seen.back().unbalanced_force)));
    const double time_share = r.series.time.back() / scene.time.t_end;
    QVERIFY2(time_share < 0.5, qPrintable(QString::number(time_share)));
    QVERIFY(std::any_of(seen.begin(), seen.end(), [&](const CompactionProgress& p) {
      return p.fraction > p.time / scene.time.t_end + 0.25 && p.fraction < 1.0;
    }));
  }

  void quasiStaticLoadingReachesTheSameStateInFewerSteps() {
    // Nearly elastic grains (the method's damping): the servo's dynamic loading rings for a
    // long time before the energy is below the limit; FIRE's loading arrives at rest.
    Scene scene = oedometerScene();
    scene.contact.restitution.reset();  // the method's gn: restitution about 0.99
    const CompactionResult dynamic = compact(cubicStack(), scene);
    scene.oedometer->loading = Loading::QuasiStatic;
    const CompactionResult loaded = compact(cubicStack(), scene);
    QVERIFY2(dynamic.end == CompactionEnd::Settled, dynamic.end_reason.c_str());
    QVERIFY2(loaded.end == CompactionEnd::Settled, loaded.end_reason.c_str());
    QCOMPARE(dynamic.quasi_static_steps, std::int64_t{0});
    QVERIFY(loaded.quasi_static_steps > 0 && loaded.quasi_static_steps < loaded.steps);
    QVERIFY(loaded.end_reason.find("quasi-static loading") != std::string::npos);
    // Steps until settled, not counting the checks that confirm it (2400 against 1150 when
    // written, 1000 of each confirming).
    constexpr std::int64_t confirming = kSettledChecks * kSettlingCheckEvery;
    QVERIFY2(2 * (loaded.steps - confirming) < dynamic.steps - confirming,
             qPrintable(QString("%1 against %2 steps").arg(loaded.steps).arg(dynamic.steps)));
    // The same end state: the stack's analytic strain (see servoHoldsTargetStress), the
    // stress held by the servo after the minimisation.
    const double target = scene.oedometer->stress;
    const double strain = 4.0 * target * pistonArea() / 9.0 / scene.contact.kn / kEdge;
    for (const CompactionResult* r : {&dynamic, &loaded}) {
      QVERIFY(std::abs(r->series.piston_stress.back() - target) <= 0.01 * target);
      QVERIFY2(std::abs(r->series.vertical_strain.back() - strain) < 0.05 * strain,
               qPrintable(QString::number(r->series.vertical_strain.back())));
    }
    // A sample marks the end of the loading; time never goes back.
    QVERIFY(loaded.series.time.size() >= 3);
    for (std::size_t k = 1; k < loaded.series.time.size(); ++k)
      QVERIFY(loaded.series.time[k] > loaded.series.time[k - 1]);
  }

  void quasiStaticLoadingClosesALooseStackWithoutAGas() {
    // The stack's three layers half a radius apart, nearly elastic grains: the piston
    // knocks the top layer onto the next. The minimisation's damped collisions bring
    // them to rest on each other, at the touching stack's analytic strain.
    ParticleSet loose = cubicStack();
    for (std::size_t i = 0; i < loose.size(); ++i) loose.position[i].z() *= 1.25;
    Scene scene = oedometerScene();
    scene.contact.restitution.reset();  // the method's gn: restitution about 0.99
    scene.oedometer->loading = Loading::QuasiStatic;
    const CompactionResult r = compact(loose, scene);
    QVERIFY2(r.end == CompactionEnd::Settled, r.end_reason.c_str());
    const double target = scene.oedometer->stress;
    QVERIFY(std::abs(r.series.piston_stress.back() - target) <= 0.01 * target);
    const double h0 = 7.0 * kR;  // grain bottoms to tops as built
    const double compression = 4.0 * target * pistonArea() / 9.0 / scene.contact.kn;
    const double height = h0 * (1.0 - r.series.vertical_strain.back());
    QVERIFY2(std::abs(height - (kEdge - compression)) < 0.05 * compression,
             qPrintable(QString("height %1 m").arg(height)));
    QVERIFY2(r.steps < 20000, qPrintable(QString("%1 steps").arg(r.steps)));
  }

  void quasiStaticLoadingStopsAtTheTimeLimit() {
    // FIRE's steps grow past the scene's, so a step count alone let a loose specimen's run
    // go on past t_end. With a limit shorter than the loading needs: it ends there.
    ParticleSet loose = cubicStack();
    for (std::size_t i = 0; i < loose.size(); ++i) loose.position[i].z() *= 1.25;
    Scene scene = oedometerScene();
    scene.contact.restitution.reset();
    scene.oedometer->loading = Loading::QuasiStatic;
    const CompactionResult full = compact(loose, scene);
    QVERIFY2(full.end == CompactionEnd::Settled, full.end_reason.c_str());
    scene.time.t_end = 0.3 * full.series.time.back();
    const CompactionResult cut = compact(loose, scene);
    QVERIFY2(cut.end == CompactionEnd::TimeLimit, cut.end_reason.c_str());
    QVERIFY2(cut.series.time.back() <= scene.time.t_end * (1 + 1e-5),
             qPrintable(
                 QString("t %1 s, limit %2 s").arg(cut.series.time.back()).arg(scene.time.t_end)));
  }

  void quasiStaticLoadingLoadsEveryStage() {
    Scene scene = oedometerScene();
    scene.contact.restitution.reset();  // the method's gn: restitution about 0.99
    scene.oedometer->loading = Loading::QuasiStatic;
    scene.oedometer->stages = {5e3, 2e4};
    const CompactionResult two = compact(cubicStack(), scene);
    scene.oedometer->stages = {5e3};
    const CompactionResult one = compact(cubicStack(), scene);
    QVERIFY2(two.end == CompactionEnd::Settled, two.end_reason.c_str());
    QVERIFY(std::abs(two.series.piston_stress.back() - 2e4) <= 0.01 * 2e4);
    QCOMPARE(two.series.stage.back(), 1.0);
    QVERIFY(two.quasi_static_steps > one.quasi_static_steps);
    QVERIFY(two.quasi_static_minimisations >= 2);  // one per stage, more if one collapsed
    QVERIFY(one.quasi_static_minimisations >= 1);
    QVERIFY(two.end_reason.find("minimisations") != std::string::npos);
  }

  void quasiStaticLoadingMinimisesAgainWhenTheConfirmationDoesNotSettle() {
    // An unbalanced force limit no rounded state reaches: every kConfirmChecks checks
    // of the scene's dynamics without settling, the stage is minimised again.
    Scene scene = oedometerScene();
    scene.contact.restitution.reset();  // the method's gn: restitution about 0.99
    scene.oedometer->loading = Loading::QuasiStatic;
    scene.stop.unbalanced_force = 1e-300;
    constexpr std::int64_t window = kConfirmChecks * kSettlingCheckEvery;
    scene.time.steps = 3 * window + 2 * kSettlingCheckEvery;
    const CompactionResult r = compact(cubicStack(), scene);
    QVERIFY2(r.end == CompactionEnd::TimeLimit, r.end_reason.c_str());
    const std::int64_t confirming = r.steps - r.quasi_static_steps;
    QVERIFY2(confirming >= 3 * window, qPrintable(QString("%1 steps").arg(confirming)));
    QVERIFY2(r.quasi_static_minimisations == 1 + confirming / window,
             qPrintable(QString("%1 minimisations in %2 confirming steps")
                            .arg(r.quasi_static_minimisations)
                            .arg(confirming)));
  }

  void quasiStaticLoadingMinimisesAgainWhenTheEnergyRises() {
    // A kinetic energy limit the dynamics pass at once (a collapse, as far as the stage can
    // tell): every check after a minimisation begins another.
    Scene scene = oedometerScene();
    scene.oedometer->loading = Loading::QuasiStatic;
    scene.stop.kinetic_energy = 1e-40;
    scene.time.steps = 10 * kSettlingCheckEvery;
    const CompactionResult r = compact(cubicStack(), scene);
    QVERIFY2(r.end == CompactionEnd::TimeLimit, r.end_reason.c_str());
    const std::int64_t confirming = r.steps - r.quasi_static_steps;
    QVERIFY2(r.quasi_static_minimisations >= confirming / kSettlingCheckEvery,
             qPrintable(QString("%1 minimisations in %2 confirming steps")
                            .arg(r.quasi_static_minimisations)
                            .arg(confirming)));
    QVERIFY(r.quasi_static_minimisations >= 2);
  }

  void quasiStaticLoadingCanBeCancelled() {
    std::atomic<bool> cancel{false};
    CompactionControl control;
    control.cancel = &cancel;
    control.progress_every = std::chrono::milliseconds(0);
    control.progress = [&](const CompactionProgress&) { cancel = true; };
    Scene scene = oedometerScene();
    scene.oedometer->loading = Loading::QuasiStatic;
    const CompactionResult r = compact(cubicStack(), scene, control);
    QCOMPARE(r.end, CompactionEnd::Cancelled);
    QVERIFY(r.quasi_static_steps > 0);
    QVERIFY(r.steps == r.quasi_static_steps);
  }

  void velocityPistonStopsAtTheStress() {
    Scene scene = oedometerScene();
    scene.oedometer->mode = PistonMode::Velocity;
    scene.oedometer->velocity = 0.002;
    const CompactionResult r = compact(cubicStack(), scene);
    QVERIFY2(r.end == CompactionEnd::Settled, r.end_reason.c_str());
    QVERIFY(r.series.piston_stress.back() >= 0.5 * scene.oedometer->stress);
    QCOMPARE(r.walls[kPistonWall].velocity.norm(), 0.0);
  }

  void timeLimitIsReportedAsSuch() {
    Scene scene = oedometerScene();
    scene.time.t_end = 2e-5;
    scene.time.output_every = 1e-5;
    const CompactionResult r = compact(cubicStack(), scene);
    QCOMPARE(r.end, CompactionEnd::TimeLimit);
    QVERIFY(r.end_reason.find("time limit") != std::string::npos);
    QVERIFY(std::abs(r.series.time.back() - 2e-5) < r.dt);
    QCOMPARE(r.series.time.size(), r.series.porosity.size());
  }

  void cancelStopsTheRun() {
    std::atomic<bool> cancel{true};
    CompactionControl control;
    control.cancel = &cancel;
    const CompactionResult r = compact(cubicStack(), oedometerScene(), control);
    QCOMPARE(r.end, CompactionEnd::Cancelled);
    QVERIFY(r.steps <= 200);
  }

  void badInputIsRefused() {
    Scene scene = oedometerScene();
    QVERIFY_THROWS_EXCEPTION(InputError, compact(ParticleSet{}, scene));
    scene = oedometerScene();
    scene.time.dt = 1e-5;  // far above the stable limit
    QVERIFY_THROWS_EXCEPTION(InputError, compact(cubicStack(), scene));
  }

  void framesAreRecordedAtTheirIntervalFromFirstToFinalState() {
    Scene scene = oedometerScene();
    scene.time.t_end = 1e-4;
    scene.time.output_every = 1e-5;
    scene.time.frame_every = 3e-5;  // every third sample
    const CompactionResult r = compact(cubicStack(), scene);
    const std::vector<double>& t = r.series.time;
    QCOMPARE(r.end, CompactionEnd::TimeLimit);
    QCOMPARE(t.size(), std::size_t{11});                                   // 0, 10 us, ..., 100 us
    const std::vector<double> expected = {t[0], t[3], t[6], t[9], t[10]};  // and the final
    QCOMPARE(r.frames.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) QCOMPARE(r.frames[k].time, expected[k]);
    QCOMPARE(r.frames.front().position, cubicStack().position);
    QCOMPARE(r.frames.back().position, r.particles.position);
    QCOMPARE(r.frames.back().velocity, r.particles.velocity);
    // The final frame's lines are the final particle-particle contacts.
    std::size_t pairs = 0;
    for (const ContactRow& c : r.contacts) pairs += c.b >= 0 ? 1 : 0;
    QCOMPARE(r.frames.back().pair_fn.size(), pairs);
    QVERIFY(pairs > 0);
    scene.time.frame_every = 0.0;
    QVERIFY(compact(cubicStack(), scene).frames.empty());
  }

  void identicalForOneAndTwoThreads() {
    // 5,832 grains (18^3: above the engine's serial limit of 2,048 grains and over two of
    // its chunks of 4,096), radii 0.97-1.03 mm on a 2 mm lattice, so that about half the
    // neighbours start overlapping and every chunk has forces from the first step:
    // collisions, the servo, wall loads, the energy check and, quasi-statically, FIRE's
    // global sums. Cut at the time limit: the series, contacts, walls and end state are
    // the same to the bit for one and two threads.
    constexpr int kSide = 18;
    ParticleSet lattice;
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> radius(0.97 * kR, 1.03 * kR);
    for (int k = 0; k < kSide; ++k)
      for (int j = 0; j < kSide; ++j)
        for (int i = 0; i < kSide; ++i)
          lattice.add(2 * kR * (Vec3(i, j, k) - Vec3::Constant(0.5 * (kSide - 1))), radius(random),
                      2650.0, 0);
    Scene scene = oedometerScene();
    scene.specimen.container = Container::box(Vec3::Constant(2 * kR * kSide));
    scene.oedometer->stress = 1e5;
    scene.time.t_end = 1e-4;
    const int threads = omp_get_max_threads();
    for (Loading loading : {Loading::Dynamic, Loading::QuasiStatic}) {
      scene.oedometer->loading = loading;
      omp_set_num_threads(1);
      const CompactionResult one = compact(lattice, scene);
      omp_set_num_threads(2);
      const CompactionResult two = compact(lattice, scene);
      omp_set_num_threads(threads);
      QCOMPARE(one.end, CompactionEnd::TimeLimit);
      QVERIFY(one.steps > 500);
      QVERIFY(one.series.piston_stress.back() > 0.0);  // the piston reached the grains
      QVERIFY(!one.contacts.empty());
      QVERIFY(one.series == two.series);
      QVERIFY(one.contacts == two.contacts);
      QVERIFY(one.walls == two.walls);
      QVERIFY(one.particles == two.particles);
      QCOMPARE(one.steps, two.steps);
    }
  }

  void rerunGivesIdenticalSeries() {
    const CompactionResult a = compact(cubicStack(), oedometerScene());
    const CompactionResult b = compact(cubicStack(), oedometerScene());
    QVERIFY(a.series == b.series);
    QVERIFY(a.contacts == b.contacts);
  }
};

QTEST_APPLESS_MAIN(TestCompaction)
#include "test_compaction.moc"
