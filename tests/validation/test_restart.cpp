// Checkpoint and restart of a compaction (issue 9): a run stopped at a checkpoint and
// resumed ends with the same bytes as a run never stopped, in memory, through the
// checkpoint file, and from the command line after a SIGKILL; damaged or foreign
// checkpoints are refused.
#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "io/checkpoint_file.hpp"
#include "oedometer/compaction.hpp"
#include "pipeline/pipeline_stages.hpp"
#include "scene/scene_writer.hpp"

using namespace soilfabric;
using namespace soilfabric::oedometer;

namespace {

// The default grading in a 5 mm box (about 200 grains), friction and rolling resistance
// on, loaded in two stages: every kind of history a checkpoint must carry.
Scene restartScene() {
  Scene s;
  s.specimen.container = Container::box(Vec3::Constant(0.005));
  OedometerSection o;
  o.stages = {5e4, 1e5};
  s.oedometer = o;
  return s;
}

const ParticleSet& specimen() {
  static const ParticleSet p = pipeline::packScene(restartScene()).packing.particles;
  return p;
}

// Bitwise equality of doubles (== would call -0.0 and 0.0 equal, NaN unequal to itself).
bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool sameResult(const CompactionResult& a, const CompactionResult& b) {
  bool same = a.particles == b.particles && a.contacts == b.contacts && a.series == b.series &&
              a.frames == b.frames && a.end == b.end && a.end_reason == b.end_reason &&
              a.steps == b.steps;
  for (std::size_t i = 0; same && i < a.particles.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      same = same && sameBits({a.particles.position[i][k], a.particles.velocity[i][k]},
                              {b.particles.position[i][k], b.particles.velocity[i][k]});
    }
  }
  return same && sameBits(a.series.kinetic_energy, b.series.kinetic_energy) &&
         sameBits(a.series.piston_stress, b.series.piston_stress);
}

// Takes the checkpoint at the `at`-th settling check.
CompactionControl checkpointAt(int at, std::optional<CompactionCheckpoint>& taken) {
  CompactionControl c;
  auto checks = std::make_shared<int>(0);
  c.checkpoint_due = [checks, at] { return ++*checks == at; };
  c.checkpoint = [&taken](const CompactionCheckpoint& cp) { taken = cp; };
  return c;
}

}  // namespace

class TestRestart : public QObject {
  Q_OBJECT

 private slots:
  void resumedRunEndsWithTheSameBytes() {
    const Scene scene = restartScene();
    std::optional<CompactionCheckpoint> taken;
    const CompactionResult whole = compact(specimen(), scene, checkpointAt(25, taken));
    QVERIFY(taken.has_value());
    QVERIFY(taken->simulation.steps > 0 && taken->simulation.steps < whole.steps);
    QVERIFY(!taken->simulation.pair_i.empty());
    QVERIFY(!taken->frames.empty() && taken->frames.size() < whole.frames.size());
    const CompactionResult resumed = resumeCompaction(specimen(), scene, *taken);
    QVERIFY(sameResult(whole, resumed));
    // Taken in the second stage as well.
    std::optional<CompactionCheckpoint> late;
    compact(specimen(), scene, checkpointAt(static_cast<int>(whole.steps / 200) - 8, late));
    QVERIFY(late.has_value());
    QCOMPARE(late->stage, 1);
    QVERIFY(sameResult(whole, resumeCompaction(specimen(), scene, *late)));
  }

  void resumedRunWithoutRollingResistanceEndsWithTheSameBytes() {
    // Without the rolling law the simulation keeps no rolling springs; its checkpoint
    // still has them, as zeros, in the file's shape.
    Scene scene = restartScene();
    scene.contact.beta = 0.0;
    std::optional<CompactionCheckpoint> taken;
    const CompactionResult whole = compact(specimen(), scene, checkpointAt(25, taken));
    QVERIFY(taken.has_value());
    const auto& c = taken->simulation;
    QCOMPARE(c.rolling.size(), c.pair_i.size());
    QVERIFY(std::all_of(c.rolling.begin(), c.rolling.end(),
                        [](const Vec3& r) { return r == Vec3::Zero(); }));
    QVERIFY(std::any_of(c.shear.begin(), c.shear.end(),
                        [](const Vec3& s) { return s != Vec3::Zero(); }));
    QVERIFY(sameResult(whole, resumeCompaction(specimen(), scene, *taken)));
  }

  void resumedQuasiStaticRunEndsWithTheSameBytes() {
    // Checkpoints come after a stage's minimisation: the second stage's happens after
    // the resume, and the count of its steps carries over.
    Scene scene = restartScene();
    scene.oedometer->loading = Loading::QuasiStatic;
    std::optional<CompactionCheckpoint> taken;
    const CompactionResult whole = compact(specimen(), scene, checkpointAt(2, taken));
    QVERIFY(taken.has_value());
    QVERIFY(taken->stage == 0 && taken->quasi_static_steps > 0);
    QVERIFY(whole.quasi_static_steps > taken->quasi_static_steps);
    QVERIFY(taken->quasi_static_minimisations >= 1);
    QVERIFY(whole.quasi_static_minimisations > taken->quasi_static_minimisations);
    const CompactionResult resumed = resumeCompaction(specimen(), scene, *taken);
    QVERIFY(sameResult(whole, resumed));
    QCOMPARE(resumed.quasi_static_minimisations, whole.quasi_static_minimisations);
  }

  void runMinimisingAtEveryCheckIsCheckpointedAndResumes() {
    // A loose specimen whose energy rises past the collapse limit after every minimisation
    // begins a new one at every check: it must still be checkpointed (a 40-minute run of
    // the study was not), and resume to the same bytes.
    Scene scene = restartScene();
    scene.oedometer->loading = Loading::QuasiStatic;
    scene.stop.kinetic_energy = 1e-40;
    scene.time.steps = 30 * 200;
    std::optional<CompactionCheckpoint> taken;
    const CompactionResult whole = compact(specimen(), scene, checkpointAt(3, taken));
    QVERIFY2(whole.end == CompactionEnd::TimeLimit, whole.end_reason.c_str());
    QVERIFY(whole.quasi_static_minimisations >= 3);
    QVERIFY(taken.has_value());
    QVERIFY(taken->quasi_static_minimisations >= 2);
    QVERIFY(taken->simulation.steps < whole.steps);
    const CompactionResult resumed = resumeCompaction(specimen(), scene, *taken);
    QVERIFY(sameResult(whole, resumed));
    QCOMPARE(resumed.quasi_static_minimisations, whole.quasi_static_minimisations);
  }

  void checkpointFileKeepsEveryBit() {
    QTemporaryDir tmp;
    const Scene scene = restartScene();
    std::optional<CompactionCheckpoint> taken;
    const CompactionResult whole = compact(specimen(), scene, checkpointAt(10, taken));
    QVERIFY(taken.has_value());
    const std::string path = tmp.filePath("ck.h5").toStdString();
    writeCheckpointFile(path, {dumpScene(scene), *taken});
    const CheckpointFile back = readCheckpointFile(path);
    QCOMPARE(back.scene_json, dumpScene(scene));
    QVERIFY(back.state == *taken);
    QVERIFY(sameResult(whole, resumeCompaction(specimen(), scene, back.state)));
  }

  void foreignOrDamagedCheckpointsAreRefused() {
    QTemporaryDir tmp;
    const Scene scene = restartScene();
    std::optional<CompactionCheckpoint> taken;
    compact(specimen(), scene, checkpointAt(3, taken));
    QVERIFY(taken.has_value());
    ParticleSet other = specimen();
    other.radius[0] *= 1.01;
    QVERIFY_THROWS_EXCEPTION(InputError, resumeCompaction(other, scene, *taken));
    CompactionCheckpoint broken = *taken;
    broken.simulation.shear.pop_back();
    QVERIFY_THROWS_EXCEPTION(InputError, resumeCompaction(specimen(), scene, broken));

    const std::string path = tmp.filePath("ck.h5").toStdString();
    writeCheckpointFile(path, {dumpScene(scene), *taken});
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, size / 2);
    QVERIFY_THROWS_EXCEPTION(InputError, readCheckpointFile(path));
    std::ofstream(path) << "not a checkpoint";
    QVERIFY_THROWS_EXCEPTION(InputError, readCheckpointFile(path));
  }

  // As on a cluster: the process is killed mid-run, the same command run again resumes.
  void killedCommandResumesToTheSameFiles() {
    QTemporaryDir tmp;
    const QString cli = SOILFABRIC_CLI_PATH;
    const Scene scene = restartScene();
    ResultFile file;
    file.stage = "packing";
    file.scene_json = dumpScene(scene);
    file.particles = specimen();
    writeResultFile(tmp.filePath("specimen.h5").toStdString(), file);
    const auto compactArgs = [&](const QString& name, bool checkpoint) {
      QStringList a = {"compact",
                       "--in",
                       tmp.filePath("specimen.h5"),
                       "--out",
                       tmp.filePath(name + ".h5"),
                       "--csv",
                       tmp.filePath(name)};
      if (checkpoint)
        a << "--checkpoint" << tmp.filePath("ck.h5") << "--checkpoint-every"
          << "0";
      return a;
    };
    QProcess whole;
    whole.start(cli, compactArgs("whole", false));
    QVERIFY(whole.waitForFinished(300000));
    QCOMPARE(whole.exitCode(), 0);

    QProcess killed;
    killed.start(cli, compactArgs("resumed", true));
    QVERIFY(killed.waitForStarted());
    for (int k = 0; k < 600 && !QFile::exists(tmp.filePath("ck.h5")); ++k) QTest::qWait(20);
    QVERIFY(QFile::exists(tmp.filePath("ck.h5")));
    QTest::qWait(300);
    killed.kill();  // SIGKILL
    killed.waitForFinished();
    QVERIFY(!QFile::exists(tmp.filePath("resumed.h5")));  // it really was stopped mid-run

    QProcess again;
    again.setProcessChannelMode(QProcess::MergedChannels);
    again.start(cli, compactArgs("resumed", true));
    QVERIFY(again.waitForFinished(300000));
    QCOMPARE(again.exitCode(), 0);
    QVERIFY(QString::fromUtf8(again.readAll()).contains("resuming from"));
    QVERIFY(!QFile::exists(tmp.filePath("ck.h5")));  // removed once the state is written
    for (const char* table : {"particles.csv", "contacts.csv", "time_series.csv"}) {
      QFile a(tmp.filePath(QString("whole/") + table)),
          b(tmp.filePath(QString("resumed/") + table));
      QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
      QVERIFY2(a.readAll() == b.readAll(), table);
    }
  }
};

QTEST_APPLESS_MAIN(TestRestart)
#include "test_restart.moc"
