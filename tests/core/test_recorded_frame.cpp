// Frames of a run: recorded from the state (wall contacts left out), one every
// frame_every, and thinned to stay within the memory budget with the first and final
// states kept and the interval doubling.
#include <QtTest>

#include "model/recorded_frame.hpp"

using namespace soilfabric;

namespace {

ParticleSet grains(std::size_t n) {
  ParticleSet ps;
  for (std::size_t i = 0; i < n; ++i) ps.add(Vec3(double(i), 0, 0), 0.5, 2650.0, 0);
  return ps;
}

}  // namespace

class TestRecordedFrame : public QObject {
  Q_OBJECT

 private slots:
  void frameHoldsTheStateAndTheParticleContactsOnly() {
    ParticleSet ps = grains(3);
    ps.velocity[1] = Vec3(1, 2, 3);
    ps.angular_velocity[2] = Vec3(4, 5, 6);
    const RecordedFrame f = recordFrame(0.5, ps, {{0, 1, 2.0, 0.5, 1e-6}, {2, -5, 9.0, 0, 0}});
    QCOMPARE(f.time, 0.5);
    QCOMPARE(f.position, ps.position);
    QCOMPARE(f.velocity, ps.velocity);
    QCOMPARE(f.angular_velocity, ps.angular_velocity);
    QCOMPARE(f.pair_nodes, (std::vector<std::int32_t>{0, 1}));  // the wall contact is left out
    QCOMPARE(f.pair_fn, std::vector<double>{2.0});
    QCOMPARE(f.pair_ft, std::vector<double>{0.5});
    QCOMPARE(f.bytes(), 3 * 3 * sizeof(Vec3) + 2 * sizeof(std::int32_t) + 2 * sizeof(double));
  }

  void intervalIsFrameEveryInSamplesAndZeroTurnsFramesOff() {
    QCOMPARE(FrameRecorder(3.2e-4, 3.2e-4).outputs_per_frame, std::int64_t{1});
    QCOMPARE(FrameRecorder(1e-3, 3.2e-4).outputs_per_frame, std::int64_t{3});  // rounded
    QCOMPARE(FrameRecorder(1e-5, 3.2e-4).outputs_per_frame, std::int64_t{1});  // at least 1
    FrameRecorder off(0.0, 3.2e-4);
    QVERIFY(!off.dueAt(0));
    off.addFinal(1.0, grains(2), {});
    QVERIFY(off.frames.empty());
  }

  void framesAreThinnedToTheBudgetKeepingTheFirstAndTheFinal() {
    const ParticleSet ps = grains(100);
    const std::size_t frame_bytes = recordFrame(0, ps, {}).bytes();
    FrameRecorder r(1.0, 1.0, 4 * frame_bytes);  // room for four frames
    for (std::int64_t sample = 0; sample <= 20; ++sample) {
      if (r.dueAt(sample)) r.add(recordFrame(double(sample), ps, {}));
      std::size_t held = 0;
      for (const RecordedFrame& f : r.frames) held += f.bytes();
      QVERIFY(held <= 4 * frame_bytes);
    }
    // 0..4 overflowed at the fifth: kept 0, 2, 4 (every 2); then 6 fits, 8 overflows:
    // kept 0, 4, 8 (every 4); 12, 16 overflow at 16: kept 0, 8, 16 (every 8).
    QCOMPARE(r.outputs_per_frame, std::int64_t{8});
    std::vector<double> times;
    for (const RecordedFrame& f : r.frames) times.push_back(f.time);
    QCOMPARE(times, (std::vector<double>{0, 8, 16}));
    r.addFinal(20.5, ps, {});
    r.addFinal(20.5, ps, {});  // already there: not added twice
    QCOMPARE(r.frames.size(), std::size_t{4});
    QCOMPARE(r.frames.back().time, 20.5);
  }
};

QTEST_APPLESS_MAIN(TestRecordedFrame)
#include "test_recorded_frame.moc"
