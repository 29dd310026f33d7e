// soilfabric-cli as scripts use it: exit codes, messages naming the field, outputs.
#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "io/result_file.hpp"

namespace {

struct CliResult {
  int exit_code = -1;
  QString out, err;
};

CliResult runCli(const QStringList& args, bool without_display = false) {
  QProcess p;
  if (without_display) {  // as on a server: no DISPLAY, so no X server can be reached
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    p.setProcessEnvironment(env);
  }
  p.start(SOILFABRIC_CLI_PATH, args);
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    return {};
  }
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

// Width and height from a PNG's header (IHDR), or (0, 0) if the file is not a PNG.
std::pair<int, int> pngSize(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {0, 0};
  const QByteArray head = f.read(24);
  if (head.size() < 24 || !head.startsWith("\x89PNG\r\n\x1a\n")) return {0, 0};
  auto be32 = [&head](int at) {
    return (static_cast<unsigned char>(head[at]) << 24) |
           (static_cast<unsigned char>(head[at + 1]) << 16) |
           (static_cast<unsigned char>(head[at + 2]) << 8) |
           static_cast<unsigned char>(head[at + 3]);
  };
  return {be32(16), be32(20)};
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& content) {
  const QString path = dir.filePath(name);
  QFile f(path);
  f.open(QIODevice::WriteOnly);
  f.write(content);
  return path;
}

// A 41-grain scene that settles in seconds (shared with the GUI tests).
QByteArray smallScene() {
  QFile f(SOILFABRIC_SOURCE_DIR "/tests/data/small_scene.json");
  f.open(QIODevice::ReadOnly);
  return f.readAll();
}
const QByteArray kSmallScene = smallScene();

}  // namespace

class TestCli : public QObject {
  Q_OBJECT
 private slots:
  void badSceneExitsWithCode2AndNamesTheField_data() {
    QTest::addColumn<QByteArray>("scene");
    QTest::addColumn<QString>("field");
    QTest::newRow("syntax error") << QByteArray("{\"gsd\": [1,}") << "line 1";
    QTest::newRow("not an object") << QByteArray("[1, 2]") << "scene";
    QTest::newRow("unknown top-level key") << QByteArray(R"({"gravty": [0,0,0]})") << "gravty";
    QTest::newRow("unknown nested key")
        << QByteArray(R"({"specimen": {"porosty": 0.3}})") << "specimen.porosty";
    QTest::newRow("wrong format tag")
        << QByteArray(R"({"format": "soilfabric-scene/9"})") << "format";
    QTest::newRow("GSD not monotonic")
        << QByteArray(R"({"gsd": {"points_mm_percent": [[0.5, 0], [1, 60], [2, 40], [3, 100]]}})")
        << "gsd.points_mm_percent[2]";
    QTest::newRow("GSD one point")
        << QByteArray(R"({"gsd": {"points_mm_percent": [[1, 100]]}})") << "gsd.points_mm_percent";
    QTest::newRow("GSD empty") << QByteArray(R"({"gsd": {"points_mm_percent": []}})")
                               << "gsd.points_mm_percent";
    QTest::newRow("GSD not reaching 100")
        << QByteArray(R"({"gsd": {"points_mm_percent": [[0.5, 0], [2, 90]]}})")
        << "gsd.points_mm_percent[1]";
    QTest::newRow("GSD negative size")
        << QByteArray(R"({"gsd": {"points_mm_percent": [[-0.5, 0], [2, 100]]}})")
        << "gsd.points_mm_percent[0]";
    QTest::newRow("GSD point not a pair")
        << QByteArray(R"({"gsd": {"points_mm_percent": [[0.5, 0, 1], [2, 100]]}})")
        << "gsd.points_mm_percent[0]";
    QTest::newRow("intervals zero")
        << QByteArray(R"({"gsd": {"intervals": 0}})") << "gsd.intervals";
    QTest::newRow("intervals fractional")
        << QByteArray(R"({"gsd": {"intervals": 2.5}})") << "gsd.intervals";
    QTest::newRow("porosity 1") << QByteArray(R"({"specimen": {"porosity": 1.0}})")
                                << "specimen.porosity";
    QTest::newRow("porosity string")
        << QByteArray(R"({"specimen": {"porosity": "0.35"}})") << "specimen.porosity";
    QTest::newRow("negative density")
        << QByteArray(R"({"specimen": {"density": -2650}})") << "specimen.density";
    QTest::newRow("arrangement unknown")
        << QByteArray(R"({"specimen": {"arrangement": "random"}})") << "specimen.arrangement";
    QTest::newRow("fill unknown") << QByteArray(R"({"specimen": {"fill": "dense"}})")
                                  << "specimen.fill";
    QTest::newRow("box two edges")
        << QByteArray(R"({"specimen": {"container": {"box": [0.02, 0.02]}}})")
        << "specimen.container.box";
    QTest::newRow("box zero edge")
        << QByteArray(R"({"specimen": {"container": {"box": [0.02, 0, 0.02]}}})")
        << "specimen.container.box[1]";
    QTest::newRow("box and cylinder")
        << QByteArray(
               R"({"specimen": {"container": {"box": [1,1,1], "cylinder": {"diameter": 1, "height": 1}}}})")
        << "specimen.container";
    QTest::newRow("container smaller than grain")
        << QByteArray(R"({"specimen": {"container": {"box": [0.001, 0.02, 0.02]}}})")
        << "specimen.container";
    QTest::newRow("container far too big (units)")
        << QByteArray(R"({"specimen": {"container": {"box": [20, 20, 20]}}})")
        << "specimen.container";
    QTest::newRow("negative seed")
        << QByteArray(R"({"specimen": {"seed": -1}})") << "specimen.seed";
    QTest::newRow("kn zero") << QByteArray(R"({"contact": {"kn": 0}})") << "contact.kn";
    QTest::newRow("restitution above 1")
        << QByteArray(R"({"contact": {"restitution": 1.5}})") << "contact.restitution";
    QTest::newRow("tension not boolean")
        << QByteArray(R"({"contact": {"tension": "no"}})") << "contact.tension";
    QTest::newRow("negative friction")
        << QByteArray(R"({"contact": {"mu": -0.1}})") << "contact.mu";
    QTest::newRow("wall key unknown")
        << QByteArray(R"({"contact": {"wall": {"stiffness": 1}}})") << "contact.wall.stiffness";
    QTest::newRow("gravity wrong length") << QByteArray(R"({"gravity": [0, -9.81]})") << "gravity";
    QTest::newRow("dt negative") << QByteArray(R"({"time": {"dt": -1e-6}})") << "time.dt";
    QTest::newRow("dt word") << QByteArray(R"({"time": {"dt": "fast"}})") << "time.dt";
    QTest::newRow("t_end and steps")
        << QByteArray(R"({"time": {"t_end": 0.01, "steps": 10}})") << "time.steps";
    QTest::newRow("dt_check unknown")
        << QByteArray(R"({"time": {"dt_check": "ignore"}})") << "time.dt_check";
    QTest::newRow("velocity mode without speed")
        << QByteArray(R"({"oedometer": {"mode": "velocity"}})") << "oedometer.velocity";
    QTest::newRow("negative stress")
        << QByteArray(R"({"oedometer": {"stress": -1e5}})") << "oedometer.stress";
    QTest::newRow("negative stop energy")
        << QByteArray(R"({"stop": {"kinetic_energy": -1}})") << "stop.kinetic_energy";
    QTest::newRow("min_contacts zero")
        << QByteArray(R"({"fabric": {"min_contacts": 0}})") << "fabric.min_contacts";
    QTest::newRow("particle radius zero")
        << QByteArray(R"({"particles": [{"radius": 0}]})") << "particles[0].radius";
    QTest::newRow("wall zero normal")
        << QByteArray(R"({"walls": [{"normal": [0, 0, 0]}]})") << "walls[0].normal";
    QTest::newRow("huge number") << QByteArray(R"({"contact": {"kn": 1e999}})") << "contact.kn";
  }
  void badSceneExitsWithCode2AndNamesTheField() {
    QFETCH(QByteArray, scene);
    QFETCH(QString, field);
    QTemporaryDir dir;
    const QString path = writeFile(dir, "scene.json", scene);
    for (const QString& command : {QString("gsd"), QString("run")}) {
      QStringList args = {command, path};
      if (command == "run") args << "--out" << dir.filePath("out");
      const CliResult r = runCli(args);
      QVERIFY2(
          r.exit_code == 2,
          qPrintable(QString("%1: exit %2, stderr: %3").arg(command).arg(r.exit_code).arg(r.err)));
      // One clear error line (progress lines may come before it), naming the field.
      const QStringList errors = r.err.split('\n').filter("error:");
      QCOMPARE(errors.size(), 1);
      QVERIFY2(errors.front().contains(field), qPrintable(r.err));
      QVERIFY(!QFile::exists(dir.filePath("out/specimen.h5")));
    }
  }

  void missingSceneFileAndUnknownOptionAreBadInput() {
    QCOMPARE(runCli({"gsd", "/no/such/scene.json"}).exit_code, 2);
    const CliResult unknown = runCli({"gsd", "--frobnicate"});
    QCOMPARE(unknown.exit_code, 2);
    QVERIFY(unknown.err.contains("--frobnicate"));
    QCOMPARE(runCli({"nonsense"}).exit_code, 2);
  }

  void packIsDeterministicAndStoresItsFigures() {
    QTemporaryDir dir;
    // The default scene in a 10 mm box (1161 grains, densified in a few seconds).
    QFile base(SOILFABRIC_SOURCE_DIR "/resources/scenes/default.json");
    QVERIFY(base.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(base.readAll()).object();
    QJsonObject specimen = root["specimen"].toObject();
    specimen["container"] = QJsonObject{{"box", QJsonArray{0.01, 0.01, 0.01}}};
    root["specimen"] = specimen;
    const QString scene = writeFile(dir, "scene.json", QJsonDocument(root).toJson());
    const CliResult a = runCli({"pack", scene, "--out", dir.filePath("a.h5"), "--json"});
    const CliResult b = runCli({"pack", scene, "--out", dir.filePath("b.h5")});
    QVERIFY2(a.exit_code == 0 && b.exit_code == 0, qPrintable(a.err + b.err));
    QFile fa(dir.filePath("a.h5")), fb(dir.filePath("b.h5"));
    QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
    QVERIFY(fa.readAll() == fb.readAll());  // same seed, same bytes
    const QJsonObject o = QJsonDocument::fromJson(a.out.toUtf8()).object();
    for (const char* key : {"placed", "asked", "porosity", "porosity_profile", "worst_overlap",
                            "mean_abs_log_size_ratio", "size_distance_correlation", "intervals"}) {
      QVERIFY2(o.contains(key), key);
    }
    QVERIFY(b.out.contains("Placed:"));
    QVERIFY(b.out.contains("Densified:"));
    QVERIFY(o["densification"].toObject()["applied"].toBool());
    QCOMPARE(runCli({"pack", scene}).exit_code, 2);  // --out is required
  }

  void simulateTracesEveryOutputTime() {
    QTemporaryDir dir;
    // A sphere dropped onto the floor, bouncing with restitution 0.5.
    const QString scene = writeFile(dir, "drop.json", R"({
      "particles": [{"x": [0, 0, 0.0011], "radius": 0.001, "v": [0, 0, -0.5]}],
      "walls": [{"point": [0, 0, 0], "normal": [0, 0, 1]}],
      "contact": {"restitution": 0.5, "tension": true},
      "time": {"t_end": 0.001, "output_every": 1e-4, "frame_every": 4e-4, "dt_safety": 0.01}})");
    const CliResult r =
        runCli({"simulate", scene, "--out", dir.filePath("s.h5"), "--trace", dir.filePath("t.csv"),
                "--trace-contacts", dir.filePath("c.csv"), "--csv", dir.filePath("csv")});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    QFile trace(dir.filePath("t.csv"));
    QVERIFY(trace.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString(trace.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.front(), QString("t,id,x,y,z,vx,vy,vz,wx,wy,wz"));
    QCOMPARE(lines.size(), 1 + 11);  // t = 0 and ten output times, one particle
    const double vz_end = lines.back().split(',')[7].toDouble();
    QVERIFY2(std::abs(vz_end - 0.25) < 0.25 * 0.01,
             qPrintable(lines.back()));  // bounced at e = 0.5
    QFile contacts(dir.filePath("c.csv"));
    QVERIFY(contacts.open(QIODevice::ReadOnly | QIODevice::Text));
    QVERIFY(QString(contacts.readAll()).startsWith("t,a,b,fn,ft,overlap\n"));
    const soilfabric::ResultFile state =
        soilfabric::readResultFile(dir.filePath("s.h5").toStdString());
    QCOMPARE(state.stage, std::string("simulation"));
    QCOMPARE(state.time_series.time.size(), std::size_t{11});
    // Frames at t = 0, 0.4 ms, 0.8 ms and the final 1 ms, the last one the final state.
    const std::vector<double>& t = state.time_series.time;
    QCOMPARE(state.frames.size(), std::size_t{4});
    for (std::size_t k = 0; k < 4; ++k)
      QCOMPARE(state.frames[k].time, t[std::min<std::size_t>(4 * k, 10)]);
    QCOMPARE(state.frames.back().position, state.particles.position);
    QVERIFY(QFile::exists(dir.filePath("csv/contacts.csv")));
  }

  void simulateRefusesAnUnstableStep() {
    QTemporaryDir dir;
    const QString scene =
        writeFile(dir, "fast.json", R"({"particles": [{"radius": 0.001}], "time": {"dt": 1e-3}})");
    const CliResult r = runCli({"simulate", scene, "--out", dir.filePath("s.h5")});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("time.dt") && r.err.contains("stable limit"), qPrintable(r.err));
    QVERIFY(!QFile::exists(dir.filePath("s.h5")));
    const QString warned = writeFile(
        dir, "warn.json",
        R"({"particles": [{"radius": 0.001}], "time": {"dt": 1e-5, "steps": 10, "dt_check": "warn"}})");
    const CliResult w = runCli({"simulate", warned, "--out", dir.filePath("w.h5")});
    QCOMPARE(w.exit_code, 0);
    QVERIFY(w.err.contains("warning"));
  }

  void simulateRefusesAnImpossibleStartAndWarnsOfADeepOverlap_data() {
    QTest::addColumn<QString>("particles");
    QTest::addColumn<QString>("walls");
    QTest::addColumn<int>("exit_code");
    QTest::addColumn<QString>("said");
    QTest::newRow("centre behind a wall") << R"([{"x": [0, 0, 0.002]}, {"x": [0, 0, -0.0005]}])"
                                          << R"([{"point": [0, 0, 0], "normal": [0, 0, 1]}])" << 2
                                          << "particles[1] = centre 0.0005 m beyond walls[0]";
    QTest::newRow("centre outside a cylinder cell") << R"([{"x": [0.0055, 0, 0]}], "oedometer": {},
              "specimen": {"container": {"cylinder": {"diameter": 0.01, "height": 0.01}}})"
                                                    << "null" << 2 << "inside the cylinder";
    QTest::newRow("two at one point") << R"([{"x": [0, 0, 0]}, {"x": [0, 0, 0]}])"
                                      << "[]" << 2 << "particles[0] and particles[1]";
    QTest::newRow("both fixed at one point")
        << R"([{"x": [0, 0, 0], "fixed": true}, {"x": [0, 0, 0], "fixed": true}])"
        << "[]" << 0 << "";
    QTest::newRow("fixed behind a wall")
        << R"([{"x": [0, 0, -0.003], "fixed": true}])"
        << R"([{"point": [0, 0, 0], "normal": [0, 0, 1]}])" << 0 << "";
    QTest::newRow("deep overlap") << R"([{"x": [0, 0, 0]}, {"x": [0.0015, 0, 0]}])"
                                  << "[]" << 0
                                  << "overlapping by 0.0005 m (50 % of the smaller radius)";
    QTest::newRow("shallow overlap") << R"([{"x": [0, 0, 0]}, {"x": [0.00199, 0, 0]}])"
                                     << "[]" << 0 << "";
  }
  void simulateRefusesAnImpossibleStartAndWarnsOfADeepOverlap() {
    QFETCH(QString, particles);
    QFETCH(QString, walls);
    QFETCH(int, exit_code);
    QFETCH(QString, said);
    QTemporaryDir dir;
    const QString scene =
        writeFile(dir, "s.json",
                  QString(R"({"particles": %1, "time": {"steps": 10}%2})")
                      .arg(particles, walls == "null" ? "" : ", \"walls\": " + walls)
                      .toUtf8());
    const CliResult r = runCli({"simulate", scene, "--out", dir.filePath("s.h5")});
    QCOMPARE(r.exit_code, exit_code);
    QCOMPARE(QFile::exists(dir.filePath("s.h5")), exit_code == 0);
    if (said.isEmpty()) {
      QVERIFY2(!r.err.contains("warning") && !r.err.contains("error"), qPrintable(r.err));
    } else {
      QVERIFY2(r.err.contains(said), qPrintable(r.err));
    }
  }

  void helpAndVersion() {
    for (const QString& c :
         {QString("gsd"), QString("pack"), QString("compact"), QString("analyse"),
          QString("simulate"), QString("run"), QString("snapshot")}) {
      const CliResult r = runCli({c, "--help"});
      QCOMPARE(r.exit_code, 0);
      QVERIFY(r.out.contains("usage: soilfabric-cli " + c));
    }
    const CliResult v = runCli({"--version"});
    QCOMPARE(v.exit_code, 0);
    QVERIFY(v.out.startsWith("soilfabric-cli "));
  }

  void gsdJsonFollowsTheInterface() {
    const CliResult r =
        runCli({"gsd", SOILFABRIC_SOURCE_DIR "/resources/scenes/wg-cu3.5.json", "--json"});
    QCOMPARE(r.exit_code, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    for (const char* key : {"d10", "d30", "d60", "cu", "cc", "class", "particles", "intervals"}) {
      QVERIFY2(o.contains(key), key);
    }
    QCOMPARE(o["class"].toString(), QString("WG"));
    QVERIFY(std::abs(o["cu"].toDouble() - 3.5) < 0.07);
    const QJsonArray intervals = o["intervals"].toArray();
    QCOMPARE(intervals.size(), 20);
    qint64 total = 0;
    for (const auto& v : intervals) {
      const QJsonObject i = v.toObject();
      QVERIFY(i["d_begin"].toDouble() < i["d_end"].toDouble());
      QVERIFY(i["d"].toDouble() < 0.01);  // metres, not mm
      total += i["count"].toInteger();
    }
    QCOMPARE(total, o["particles"].toInteger());
    QCOMPARE(intervals[0].toObject()["index"].toInt(), 0);
    QVERIFY(intervals[0].toObject()["d"].toDouble() > intervals[19].toObject()["d"].toDouble());
  }

  void runWritesEveryStageAndAnalyseRepeatsIt() {
    QTemporaryDir dir;
    const QString scene = writeFile(dir, "small.json", kSmallScene);
    const CliResult r = runCli({"run", scene, "--out", dir.filePath("out")});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    for (const char* f : {"scene.json", "gsd.json", "packing.json", "intervals.csv",
                          "particles.csv", "contacts.csv", "fabric_intervals.csv",
                          "time_series.csv", "specimen.h5", "state.h5", "report.json"}) {
      QVERIFY2(QFile::exists(dir.filePath(QString("out/") + f)), f);
    }
    for (const char* picture : {"packing.png", "fabric.png", "chains.png"})
      QCOMPARE(pngSize(dir.filePath(QString("out/") + picture)), std::make_pair(1600, 1200));
    const soilfabric::ResultFile state =
        soilfabric::readResultFile(dir.filePath("out/state.h5").toStdString());
    QCOMPARE(state.stage, std::string("compaction"));
    QCOMPARE(state.compaction_end, std::string("settled"));
    QVERIFY(!state.time_series.piston_stress.empty());
    QCOMPARE(state.walls.size(), std::size_t{6});
    for (soilfabric::FabricClass c : state.particles.fabric)
      QVERIFY(c != soilfabric::FabricClass::Unknown);  // every particle classified
    QFile report_file(dir.filePath("out/report.json"));
    QVERIFY(report_file.open(QIODevice::ReadOnly));
    const QByteArray report_bytes = report_file.readAll();
    const QJsonObject report = QJsonDocument::fromJson(report_bytes).object();
    for (const char* key :
         {"pf_fraction_number", "pf_fraction_mass", "coordination_number", "porosity", "intervals",
          "overlap_zone", "empirical_criteria", "sensitivity", "parameters"}) {
      QVERIFY2(report.contains(key), key);
    }
    qint64 count = 0, pf = 0;
    for (const auto& v : report["intervals"].toArray()) {
      count += v.toObject()["count"].toInteger();
      pf += v.toObject()["pf_count"].toInteger();
    }
    QCOMPARE(count, static_cast<qint64>(state.particles.size()));
    QCOMPARE(pf, report["pf_count"].toInteger());
    QCOMPARE(report["sensitivity"].toArray().size(), 9);
    // analyse on the state gives the same report, byte for byte, every time.
    for (const char* name : {"a.json", "b.json"}) {
      const CliResult a =
          runCli({"analyse", "--in", dir.filePath("out/state.h5"), "--report", dir.filePath(name)});
      QVERIFY2(a.exit_code == 0, qPrintable(a.err));
      QFile f(dir.filePath(name));
      QVERIFY(f.open(QIODevice::ReadOnly));
      QVERIFY(f.readAll() == report_bytes);
    }
    // A stricter criterion from the command line can only shrink the PF.
    const CliResult strict = runCli({"analyse", "--in", dir.filePath("out/state.h5"), "--report",
                                     dir.filePath("c.json"), "--min-contacts", "6"});
    QCOMPARE(strict.exit_code, 0);
    QFile c(dir.filePath("c.json"));
    QVERIFY(c.open(QIODevice::ReadOnly));
    QVERIFY(QJsonDocument::fromJson(c.readAll()).object()["pf_count"].toInteger() <=
            report["pf_count"].toInteger());
  }

  void snapshotNeedsNoDisplay() {
    QTemporaryDir dir;
    const QString scene = writeFile(dir, "small.json", kSmallScene);
    QCOMPARE(runCli({"pack", scene, "--out", dir.filePath("s.h5")}).exit_code, 0);
    const CliResult r =
        runCli({"snapshot", "--in", dir.filePath("s.h5"), "--png", dir.filePath("s.png"), "--width",
                "320", "--height", "240", "--view", "top", "--colour", "interval", "--slab", "z"},
               true);
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    QCOMPARE(pngSize(dir.filePath("s.png")), std::make_pair(320, 240));
    QVERIFY2(!r.err.contains("ERR"), qPrintable(r.err));  // VTK stayed quiet
  }

  void snapshotRefusesBadOptions_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("named");
    QTest::newRow("colour") << QStringList{"--colour", "pink"} << "--colour";
    QTest::newRow("width") << QStringList{"--width", "0"} << "--width";
    QTest::newRow("height") << QStringList{"--height", "1.5"} << "--height";
    QTest::newRow("view") << QStringList{"--view", "under"} << "--view";
    QTest::newRow("camera") << QStringList{"--camera-position", "1,2"} << "--camera-position";
    QTest::newRow("chains") << QStringList{"--chains", "yes"} << "--chains";
    QTest::newRow("both thresholds")
        << QStringList{"--chain-relative", "1", "--chain-force", "2"} << "--chain-force";
    QTest::newRow("clip and slab") << QStringList{"--clip", "x", "--slab", "y"} << "--slab";
    QTest::newRow("axis") << QStringList{"--clip", "w"} << "--clip";
    QTest::newRow("slab width") << QStringList{"--slab", "x", "--slab-width", "-1"}
                                << "--slab-width";
  }

  void snapshotRefusesBadOptions() {
    QFETCH(QStringList, options);
    QFETCH(QString, named);
    QTemporaryDir dir;
    const QString scene = writeFile(dir, "small.json", kSmallScene);
    QCOMPARE(runCli({"pack", scene, "--out", dir.filePath("s.h5")}).exit_code, 0);
    const CliResult r = runCli(
        QStringList{"snapshot", "--in", dir.filePath("s.h5"), "--png", dir.filePath("s.png")} +
            options,
        true);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains(named), qPrintable(r.err));
    QVERIFY(!QFile::exists(dir.filePath("s.png")));
  }

  void studyWritesTablesAndFiguresAndResumes() {
    QTemporaryDir dir;
    const QStringList args{"study",    "--out",   dir.filePath("s"), "--presets", "ng-cu2.0",
                           "--scale",  "0.2",     "--seeds",         "2",         "--arrangements",
                           "discrete", "--fills", "complete",        "--t-end",   "0.0003"};
    const CliResult first = runCli(args, true);
    QVERIFY2(first.exit_code == 0, qPrintable(first.err));
    for (const char* f : {"study_runs.csv", "study_summary.csv", "study_contributions.csv",
                          "study.md", "runs/ng-cu2.0_discrete_complete_seed-2/state.h5",
                          "runs/ng-cu2.0_discrete_complete_seed-2/run.json"})
      QVERIFY2(QFile::exists(dir.filePath(QString("s/") + f)), f);
    for (const char* f : {"pf_number_vs_cu.png", "pf_mass_vs_cu.png", "overlap_zone_vs_cu.png",
                          "contributions_ng-cu2.0.png"})
      QCOMPARE(pngSize(dir.filePath(QString("s/") + f)), std::make_pair(1000, 700));
    QFile runs(dir.filePath("s/study_runs.csv"));
    QVERIFY(runs.open(QIODevice::ReadOnly));
    QCOMPARE(runs.readAll().count('\n'), 3);  // header and two seeds
    QFile summary(dir.filePath("s/study_summary.csv"));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    const QByteArray before = summary.readAll();
    summary.close();
    // Again: the finished runs are taken as they are, and the tables come out the same.
    const CliResult again = runCli(args, true);
    QCOMPARE(again.exit_code, 0);
    QCOMPARE(again.err.count("done before"), 2);
    QVERIFY(summary.open(QIODevice::ReadOnly));
    QVERIFY(summary.readAll() == before);
    summary.close();
    // A run interrupted after its packing: it resumes from its packed specimen, and the
    // tables come out the same. A finished run leaves no checkpoint behind.
    const QString seed2 = dir.filePath("s/runs/ng-cu2.0_discrete_complete_seed-2/");
    QVERIFY(!QFile::exists(seed2 + "checkpoint.h5"));
    QVERIFY(QFile::exists(seed2 + "specimen.h5"));
    QVERIFY(QFile::remove(seed2 + "run.json") && QFile::remove(seed2 + "state.h5"));
    const CliResult resumed = runCli(args, true);
    QVERIFY2(resumed.exit_code == 0, qPrintable(resumed.err));
    QCOMPARE(resumed.err.count("done before"), 1);
    QCOMPARE(resumed.err.count("the packed specimen of an earlier start"), 1);
    QVERIFY2(resumed.err.contains("compact: "), qPrintable(resumed.err));  // its progress
    QVERIFY(summary.open(QIODevice::ReadOnly));
    QVERIFY(summary.readAll() == before);
    summary.close();
    // Seeds shared among machines: seed 1's record (run.json and scene.json, as kept in
    // docs/study-results) copied beside a run of seed 2 alone; --tables-only over both
    // gives the tables of the study that ran both.
    const QString merged = dir.filePath("m");
    QStringList merged_args = args;
    merged_args[merged_args.indexOf("--out") + 1] = merged;
    QStringList tables_only = merged_args;
    tables_only << "--tables-only";
    const CliResult empty = runCli(tables_only, true);
    QCOMPARE(empty.exit_code, 2);
    QVERIFY2(empty.err.contains("no finished run"), qPrintable(empty.err));
    QVERIFY(!QFile::exists(merged + "/study_summary.csv"));
    QVERIFY(!QFile::exists(merged + "/runs"));
    const QString seed1 = "/runs/ng-cu2.0_discrete_complete_seed-1/";
    QVERIFY(QDir().mkpath(merged + seed1));
    for (const char* f : {"run.json", "scene.json"})
      QVERIFY(QFile::copy(dir.filePath("s") + seed1 + f, merged + seed1 + f));
    QStringList second = merged_args;
    second[second.indexOf("--seeds") + 1] = "2-2";
    const CliResult one_of_two = runCli(tables_only, true);  // seed 2 not there yet
    QVERIFY2(one_of_two.exit_code == 0, qPrintable(one_of_two.err));
    QVERIFY2(one_of_two.err.contains("1 of 2 runs not finished") &&
                 one_of_two.err.contains("  ng-cu2.0_discrete_complete_seed-2"),
             qPrintable(one_of_two.err));
    const CliResult only_two = runCli(second, true);
    QVERIFY2(only_two.exit_code == 0, qPrintable(only_two.err));
    QVERIFY2(only_two.err.contains("study: 1/1 ng-cu2.0_discrete_complete_seed-2"),
             qPrintable(only_two.err));
    const CliResult both = runCli(tables_only, true);
    QVERIFY2(both.exit_code == 0, qPrintable(both.err));
    QCOMPARE(both.err.count("done before"), 2);
    QVERIFY(!both.err.contains("not finished"));
    QFile merged_summary(merged + "/study_summary.csv");
    QVERIFY(merged_summary.open(QIODevice::ReadOnly));
    QVERIFY(merged_summary.readAll() == before);
    for (const char* bad : {"0", "3-2", "2-", "-2", "1-101", "x"}) {
      QStringList b = merged_args;
      b[b.indexOf("--seeds") + 1] = bad;
      const CliResult refused = runCli(b, true);
      QCOMPARE(refused.exit_code, 2);
      QVERIFY2(refused.err.contains("--seeds"), qPrintable(refused.err));
    }
    QCOMPARE(runCli({"study", "--presets", "ng-cu2.0", "--fills", "sideways"}).exit_code, 2);
    QCOMPARE(runCli({"study", "--presets", "ng-cu9"}).exit_code, 2);
    // Resumed with another time limit: refused before anything runs, naming the run, and
    // the tables are left as they were.
    QStringList other = args;
    other[other.indexOf("--t-end") + 1] = "0.0002";
    const CliResult mixed = runCli(other, true);
    QCOMPARE(mixed.exit_code, 2);
    QVERIFY2(mixed.err.contains("ng-cu2.0_discrete_complete_seed-1") &&
                 mixed.err.contains("another scene"),
             qPrintable(mixed.err));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    QVERIFY(summary.readAll() == before);
    summary.close();
    // A packed specimen left by an interrupted run is refused the same way.
    QVERIFY(QFile::remove(dir.filePath("s/runs/ng-cu2.0_discrete_complete_seed-1/run.json")));
    const CliResult stale = runCli(other, true);
    QCOMPARE(stale.exit_code, 2);
    QVERIFY2(stale.err.contains("seed-1/specimen.h5"), qPrintable(stale.err));
    QStringList quasi = args;
    quasi << "--loading"
          << "sideways";
    const CliResult bad_loading = runCli(quasi, true);
    QCOMPARE(bad_loading.exit_code, 2);
    QVERIFY2(bad_loading.err.contains("--loading"), qPrintable(bad_loading.err));
  }

  void analyseAndCompactRefuseWrongInput() {
    QTemporaryDir dir;
    const QString scene = writeFile(dir, "small.json", kSmallScene);
    QCOMPARE(runCli({"pack", scene, "--out", dir.filePath("s.h5")}).exit_code, 0);
    const CliResult packed = runCli({"analyse", "--in", dir.filePath("s.h5")});
    QCOMPARE(packed.exit_code, 2);
    QVERIFY2(packed.err.contains("no contacts"), qPrintable(packed.err));
    const CliResult bad = runCli({"analyse", "--in", dir.filePath("s.h5"), "--min-contacts", "0"});
    QCOMPARE(bad.exit_code, 2);
    QVERIFY(bad.err.contains("--min-contacts"));
    QCOMPARE(runCli({"compact", "--in", dir.filePath("none.h5"), "--out", dir.filePath("x.h5")})
                 .exit_code,
             2);
    // Damaged bytes: refused with exit 2 and SoilFabric's one-line message, not followed
    // by HDF5's complaints at exit (a damaged superblock left a file it could not close,
    // and it printed a list of its internals after the error); or, where the damage hit
    // bytes the file does not use, run as the intact file is.
    QFile packed_file(dir.filePath("s.h5"));
    QVERIFY(packed_file.open(QIODevice::ReadOnly));
    const QByteArray bytes = packed_file.readAll();
    int refused = 0;
    for (qsizetype at = 0; at + 8 <= bytes.size(); at += bytes.size() / 7) {
      QByteArray damaged = bytes;
      for (qsizetype k = 0; k < 8; ++k) damaged[at + k] = static_cast<char>(0xff - k);
      const QString path = dir.filePath(QString("damaged-%1.h5").arg(at));
      QFile out(path);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(damaged);
      out.close();
      const CliResult r = runCli({"export", "--in", path, "--csv", dir.filePath("csv")});
      QVERIFY2(!r.err.contains("closing library"), qPrintable(r.err));
      if (r.exit_code == 2) {
        ++refused;
        QVERIFY2(r.err.trimmed().count('\n') == 0 && r.err.contains("damaged-"), qPrintable(r.err));
      }
    }
    QVERIFY2(refused >= 4, qPrintable(QString::number(refused)));
    // Too short to settle: exit 1, the state still written, the reason said.
    const QString short_scene = writeFile(
        dir, "short.json", QByteArray(kSmallScene).replace("\"t_end\": 0.02", "\"t_end\": 1e-5"));
    const CliResult unsettled = runCli(
        {"compact", short_scene, "--in", dir.filePath("s.h5"), "--out", dir.filePath("x.h5")});
    QCOMPARE(unsettled.exit_code, 1);
    QVERIFY2(unsettled.err.contains("time limit"), qPrintable(unsettled.err));
    QVERIFY(QFile::exists(dir.filePath("x.h5")));
  }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
