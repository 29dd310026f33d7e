// The LAMMPS round trip with Debian's `lmp`: a small specimen is compacted by SoilFabric
// and, exported, by LAMMPS; imported back, both must give the same stresses and primary
// fabric. The PF difference is printed; it must stay within 5 percentage points, the
// scatter of a specimen this size (docs/lammps.md: rounding-level changes alone moved
// SoilFabric's own PF by 3 points on 595 grains). Exits with 77 (CTest: skipped, never
// passed) when lmp is missing.
#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <cstdio>

#include "analysis/fabric_report.hpp"
#include "io/result_file.hpp"
#include "scene/scene_reader.hpp"

using namespace soilfabric;

namespace {

bool run(const QString& program, const QStringList& args, const QString& dir, int timeout_ms,
         QString* output = nullptr) {
  QProcess p;
  p.setWorkingDirectory(dir);
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(program, args);
  const bool finished = p.waitForFinished(timeout_ms);
  if (!finished) p.kill(), p.waitForFinished();
  const QString text = QString::fromUtf8(p.readAll());
  if (output != nullptr) *output = text;
  const bool ok = finished && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  if (!ok) qWarning().noquote() << program << args.join(' ') << "failed:\n" << text.right(3000);
  return ok;
}

analysis::FabricResult fabricOf(const QString& path) {
  const ResultFile state = readResultFile(path.toStdString());
  const Scene scene = parseScene(state.scene_json, "state");
  return analysis::makeFabricReport(state, analysis::FabricCriterion::fromScene(scene.fabric))
      .fabric;
}

}  // namespace

class TestLammpsRoundTrip : public QObject {
  Q_OBJECT

 private slots:
  void lammpsCompactionGivesTheSamePrimaryFabric() {
    QTemporaryDir tmp;
    const QString cli = SOILFABRIC_CLI_PATH;
    // The default grading in a 10 mm box (1161 grains), without rolling resistance, which
    // gran/hooke/history does not have.
    QFile in(QString(SOILFABRIC_SOURCE_DIR) + "/resources/scenes/default.json");
    QVERIFY(in.open(QIODevice::ReadOnly));
    QJsonObject scene = QJsonDocument::fromJson(in.readAll()).object();
    QJsonObject specimen = scene["specimen"].toObject();
    specimen["container"] = QJsonObject{{"box", QJsonArray{0.01, 0.01, 0.01}}};
    scene["specimen"] = specimen;
    QJsonObject contact = scene["contact"].toObject();
    contact["beta"] = 0.0;
    scene["contact"] = contact;
    QFile out(tmp.filePath("small.json"));
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(scene).toJson());
    out.close();

    QVERIFY(run(cli, {"pack", "small.json", "--out", "specimen.h5"}, tmp.path(), 120000));
    QVERIFY(
        run(cli, {"compact", "--in", "specimen.h5", "--out", "soilfabric.h5"}, tmp.path(), 300000));
    QVERIFY(run(cli, {"export", "--in", "specimen.h5", "--lammps", "deck"}, tmp.path(), 60000));
    QString log;
    QVERIFY(run(QStandardPaths::findExecutable("lmp"),
                {"-in", "in.oedometer", "-var", "frames", "0", "-log", "none"},
                tmp.filePath("deck"), 600000, &log));
    QVERIFY(run(cli, {"import", "--lammps", "deck", "--out", "lammps.h5"}, tmp.path(), 60000));

    const ResultFile ours = readResultFile(tmp.filePath("soilfabric.h5").toStdString());
    const ResultFile theirs = readResultFile(tmp.filePath("lammps.h5").toStdString());
    QCOMPARE(ours.compaction_end, std::string("settled"));
    QCOMPARE(theirs.compaction_end, std::string("settled"));
    // Both servos hold the piston stress within the scene's 1 % tolerance.
    QVERIFY(std::abs(theirs.time_series.piston_stress.back() - 1e5) <= 1e3);
    const double base_ours = ours.time_series.base_stress.back();
    const double base_theirs = theirs.time_series.base_stress.back();

    const analysis::FabricResult a = fabricOf(tmp.filePath("soilfabric.h5"));
    const analysis::FabricResult b = fabricOf(tmp.filePath("lammps.h5"));
    const double d_number = 100 * (b.pfFractionNumber() - a.pfFractionNumber());
    const double d_mass = 100 * (b.pfFractionMass() - a.pfFractionMass());
    std::printf("PF by number: SoilFabric %.2f %%, LAMMPS %.2f %% (difference %+.2f pp)\n",
                100 * a.pfFractionNumber(), 100 * b.pfFractionNumber(), d_number);
    std::printf("PF by mass:   SoilFabric %.2f %%, LAMMPS %.2f %% (difference %+.2f pp)\n",
                100 * a.pfFractionMass(), 100 * b.pfFractionMass(), d_mass);
    std::printf(
        "Base stress:  SoilFabric %.0f Pa, LAMMPS %.0f Pa; coordination %.3f / %.3f; "
        "mean normal force %.4g / %.4g N\n",
        base_ours, base_theirs, a.coordination_number, b.coordination_number, a.forces.mean,
        b.forces.mean);
    QVERIFY(a.pfFractionNumber() > 0.1);  // a loaded specimen, not a trivial agreement
    QVERIFY(std::abs(d_number) <= 5.0);
    QVERIFY(std::abs(d_mass) <= 5.0);
    QVERIFY(std::abs(base_theirs - base_ours) <= 0.05 * base_ours);
    // Forces read back at their size (a factor lost in the import would show here).
    QVERIFY(std::abs(b.forces.mean - a.forces.mean) <= 0.1 * a.forces.mean);
  }
};

int main(int argc, char** argv) {
  if (QStandardPaths::findExecutable("lmp").isEmpty()) {
    std::printf("SKIP: no lmp on PATH (Debian package lammps); the round trip was not run\n");
    return 77;
  }
  TestLammpsRoundTrip test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_lammps_round_trip.moc"
