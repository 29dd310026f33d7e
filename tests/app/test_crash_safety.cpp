// Crash safety (issue 8): `soilfabric-cli pack` killed with SIGKILL at random moments
// while it packs and writes its results, 100 times. Whatever the moment, every file under
// its final name is complete: the HDF5 specimen reads back with every particle, the XDMF
// and CSV files end where they should.
#include <QtTest>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <random>

#include "io/result_file.hpp"

using namespace soilfabric;

namespace {

// The default scene in a 20 mm box, not densified: about 9,000 grains packed in a fraction
// of a second, so a good share of the kills land while the files are being written.
QByteArray crashScene() {
  QFile base(SOILFABRIC_SOURCE_DIR "/resources/scenes/default.json");
  base.open(QIODevice::ReadOnly);
  QJsonObject root = QJsonDocument::fromJson(base.readAll()).object();
  QJsonObject specimen = root["specimen"].toObject();
  specimen["container"] = QJsonObject{{"box", QJsonArray{0.02, 0.02, 0.02}}};
  specimen["densify"] = false;
  root["specimen"] = specimen;
  return QJsonDocument(root).toJson();
}

QStringList packArguments(const QString& scene, const QString& out) {
  return {"pack", scene, "--out", out + "/specimen.h5", "--csv", out + "/csv"};
}

// Lines of a text file, or -1 if it does not end with a newline (cut short).
qint64 completeLines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return -1;
  const QByteArray text = f.readAll();
  if (text.isEmpty() || !text.endsWith('\n')) return -1;
  return text.count('\n');
}

}  // namespace

class TestCrashSafety : public QObject {
  Q_OBJECT
 private slots:
  void killedAtRandomMomentsLeavesNoTruncatedFile() {
    QTemporaryDir dir;
    const QString scene = dir.filePath("scene.json");
    {
      QFile f(scene);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(crashScene());
    }
    // A full run: how long it takes and what complete files look like.
    const QString full = dir.filePath("full");
    QVERIFY(QDir().mkpath(full));
    QElapsedTimer clock;
    clock.start();
    QProcess p;
    p.start(SOILFABRIC_CLI_PATH, packArguments(scene, full));
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 0);
    const qint64 duration = clock.elapsed();
    const std::size_t grains =
        readResultFile((full + "/specimen.h5").toStdString()).particles.size();
    QVERIFY(grains > 5000);
    const qint64 particle_lines = completeLines(full + "/csv/particles.csv");
    const qint64 interval_lines = completeLines(full + "/csv/intervals.csv");
    QCOMPARE(particle_lines, static_cast<qint64>(grains) + 1);

    std::mt19937 random(20261215);
    std::uniform_int_distribution<qint64> moment(0, duration + duration / 5);
    int killed_running = 0, complete_files_seen = 0;
    for (int run = 0; run < 100; ++run) {
      const QString out = dir.filePath(QString("run%1").arg(run));
      QVERIFY(QDir().mkpath(out));
      QProcess victim;
      victim.start(SOILFABRIC_CLI_PATH, packArguments(scene, out));
      QVERIFY(victim.waitForStarted());
      QTest::qSleep(static_cast<int>(moment(random)));
      if (victim.state() == QProcess::Running) ++killed_running;
      victim.kill();  // SIGKILL
      victim.waitForFinished();

      if (QFile::exists(out + "/specimen.h5")) {
        ++complete_files_seen;
        const ResultFile back = readResultFile((out + "/specimen.h5").toStdString());
        QCOMPARE(back.particles.size(), grains);
      }
      if (QFile::exists(out + "/specimen.xdmf")) {
        QFile x(out + "/specimen.xdmf");
        QVERIFY(x.open(QIODevice::ReadOnly));
        QVERIFY(x.readAll().trimmed().endsWith("</Xdmf>"));
      }
      if (QFile::exists(out + "/csv/particles.csv"))
        QCOMPARE(completeLines(out + "/csv/particles.csv"), particle_lines);
      if (QFile::exists(out + "/csv/intervals.csv"))
        QCOMPARE(completeLines(out + "/csv/intervals.csv"), interval_lines);
      QDir(out).removeRecursively();
    }
    qInfo(
        "100 kills, %d of them while the process ran; %d left a complete specimen.h5 "
        "(killed after writing it), the others none; a full run takes %lld ms",
        killed_running, complete_files_seen, static_cast<long long>(duration));
    // The moments must cover both sides of the writing for the test to mean anything.
    QVERIFY(killed_running > 20);
    QVERIFY(complete_files_seen > 0);
  }
};

QTEST_APPLESS_MAIN(TestCrashSafety)
#include "test_crash_safety.moc"
