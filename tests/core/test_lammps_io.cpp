// LAMMPS interop without LAMMPS: the data file and deck an export writes, and the import
// of dumps in the format the deck asks LAMMPS for (hand-written here, with known values).
#include <QtTest>

#include <QFile>
#include <QTemporaryDir>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "io/lammps_deck.hpp"
#include "io/lammps_dump.hpp"
#include "io/lammps_import.hpp"
#include "io/result_file.hpp"
#include "scene/scene.hpp"
#include "scene/scene_writer.hpp"

using namespace soilfabric;

namespace {

// Three grains in a column on the base of a 4 mm box, the top one under the piston.
Scene columnScene() {
  Scene s;
  s.specimen.container = Container::box(Vec3(0.004, 0.004, 0.006));
  s.contact.beta = 0.0;
  s.contact.kn = 1.5e7;
  s.contact.gn = 1.2e4;
  s.time.t_end = 1e-3;
  return s;
}

ResultFile columnSpecimen(const Scene& scene) {
  ResultFile r;
  r.stage = "packing";
  r.scene_json = dumpScene(scene);
  r.gsd = makeGsdReport(scene.gsd, scene.specimen);
  const double z0 = -0.003;
  r.particles.add(Vec3(0, 0, z0 + 0.001), 0.001, 2650.0, 0);
  r.particles.add(Vec3(0, 0, z0 + 0.0028), 0.0008, 2650.0, 3);
  r.particles.add(Vec3(0, 0, z0 + 0.0041), 0.0005, 2650.0, 7);
  return r;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

const char* kWallColumns =
    " f_w0[1] f_w0[2] f_w0[3] f_w0[4] f_w1[1] f_w1[2] f_w1[3] f_w1[4] f_w2[1] f_w2[2] f_w2[3]"
    " f_w2[4] f_w3[1] f_w3[2] f_w3[3] f_w3[4] f_w4[1] f_w4[2] f_w4[3] f_w4[4] f_w5[1] f_w5[2]"
    " f_w5[3] f_w5[4]";

std::string header(const char* count_item, std::size_t rows, const std::string& columns) {
  return "ITEM: TIMESTEP\n5000\nITEM: " + std::string(count_item) + "\n" + std::to_string(rows) +
         "\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\nITEM: " +
         (std::string(count_item) == "NUMBER OF ATOMS" ? "ATOMS " : "ENTRIES ") + columns + "\n";
}

// The final dumps of a run in which the column was squeezed: each grain 1 um into its
// neighbour, the bottom one 2 um into the base, the piston (marker, id 4) 1.5 um into the top.
void writeFinalDumps(const std::string& dir, const std::string& atoms_extra = "") {
  const std::string cols = "id type radius mass x y z vx vy vz omegax omegay omegaz fx fy fz";
  std::string a = header("NUMBER OF ATOMS", 4, cols + kWallColumns);
  const auto zeros = [](int n) {
    std::string s;
    for (int k = 0; k < n; ++k) s += " 0";
    return s;
  };
  // Grain 1 on the base (w4): 30 N up on the grain, 2 N sideways (friction).
  a += "1 1 0.001 1.1e-05 0 0 -0.002002 0 0 0 0 0 0 0 0 0" + zeros(16) + " 1 2 0 30" + zeros(4) +
       "\n";
  a += "2 4 0.0008 5.7e-06 0 0 -0.000203 0 0 0 0 0 0 0 0 0" + zeros(24) + "\n";
  // Grain 3 under the piston (w5): 20 N down on the grain.
  a += "3 8 0.0005 1.4e-06 0 0 0.0010945 0 0 0 0 0 0 0 0 0" + zeros(20) + " 1 0 0 -20\n";
  a += "4 21 0.0005 1.4e-06 0 0 0.001593 0 0 -0.001 0 0 0 0 0 0" + zeros(24) + "\n" + atoms_extra;
  writeText(dir + "/" + kLammpsFinalAtomsFile, a);
  std::string c = header("NUMBER OF ENTRIES", 3,
                         "index c_pair_atoms[1] c_pair_atoms[2] c_pair_forces[1] c_pair_forces[2] "
                         "c_pair_forces[3] c_pair_forces[4] c_pair_forces[5] c_pair_forces[6]");
  c += "1 1 2 0.001799 25 0 0 0 0.5\n";
  c += "2 2 3 0.0012975 21 0 0 0 0\n";
  c += "3 1 3 0.0031 0 0 0 0 0\n";  // within the cutoff, not touching: no contact
  writeText(dir + "/" + kLammpsFinalContactsFile, c);
  writeText(dir + "/" + kLammpsEndFile,
            "settled 1\nstage 0\nstep 5000\ntime 6.5e-05\npiston_z 0.001593\npiston_vz -1e-06\n");
}

QString importError(const std::string& dir, const LammpsDumpPaths& paths = {}) {
  try {
    importLammps(dir, paths);
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace

class TestLammpsIo : public QObject {
  Q_OBJECT

 private slots:
  void dataFileHoldsEveryGrainAndTheMarker() {
    QTemporaryDir tmp;
    const Scene scene = columnScene();
    const LammpsExport e = exportLammps(columnSpecimen(scene), scene, tmp.path().toStdString());
    QCOMPARE(e.particles, std::size_t{3});
    const std::string data = readText(tmp.filePath(kLammpsDataFile).toStdString());
    QVERIFY(data.find("4 atoms\n") != std::string::npos);
    // Types are interval + 1 up to the largest interval (7), then one for the marker.
    QVERIFY(data.find("9 atom types\n") != std::string::npos);
    QVERIFY(data.find("Atoms # sphere") != std::string::npos);
    // id type diameter density x y z, in round-trip precision
    QVERIFY(data.find("\n2 4 0.0016 2650 0 0 -0.0002000000000000001\n") != std::string::npos);
    QVERIFY(data.find("\n3 8 0.001 2650 0 0 0.0011000000000000003\n") != std::string::npos);
    QVERIFY(data.find("\n4 9 0.001 2650 0 0 0.0016") != std::string::npos);  // the marker
    QVERIFY(data.find("Velocities") != std::string::npos);
  }

  void deckCarriesTheScenesLawWallsAndStopRule() {
    QTemporaryDir tmp;
    const Scene scene = columnScene();
    const LammpsExport e = exportLammps(columnSpecimen(scene), scene, tmp.path().toStdString());
    const std::string deck = readText(tmp.filePath(kLammpsDeckFile).toStdString());
    QVERIFY(deck.find("pair_style gran/hooke/history " + formatRoundTrip(1.5e7) + " " +
                      formatRoundTrip(2e7) + " 12000 8000 0.5 1 limit_damping\n") !=
            std::string::npos);
    for (const char* wall :
         {"fix w0 grains wall/gran", "fix w1 grains wall/gran", "fix w2 grains wall/gran",
          "fix w3 grains wall/gran", "fix w4 grains wall/gran", "fix w5 grains wall/gran/region"}) {
      QVERIFY2(deck.find(wall) != std::string::npos, wall);
    }
    QVERIFY(deck.find("variable steps index " + std::to_string(e.steps)) != std::string::npos);
    QVERIFY(std::abs(static_cast<double>(e.steps) * e.dt - 1e-3) <= e.dt);  // time.t_end
    QVERIFY(deck.find("variable target equal " + formatRoundTrip(1e5) + "\n") != std::string::npos);
    QVERIFY(deck.find("fix settling all ave/time 200 5 1000 v_settling_ok") != std::string::npos);
    QVERIFY(deck.find("(v_kinetic_energy<1e-07)*(v_unbalanced<0.01)") != std::string::npos);
    QVERIFY(deck.find("timestep " + formatRoundTrip(e.dt) + "\n") != std::string::npos);
    QVERIFY(e.differences.size() == 1);  // the wall tension; no rolling (beta 0)
  }

  void rollingResistanceAndStagesAreStated() {
    QTemporaryDir tmp;
    Scene scene = columnScene();
    scene.contact.beta = 0.12;
    OedometerSection o;
    o.stages = {5e4, 2e5};
    scene.oedometer = o;
    const LammpsExport e = exportLammps(columnSpecimen(scene), scene, tmp.path().toStdString());
    QVERIFY(std::any_of(e.differences.begin(), e.differences.end(), [](const std::string& d) {
      return d.find("rolling") != std::string::npos;
    }));
    const std::string deck = readText(tmp.filePath(kLammpsDeckFile).toStdString());
    QVERIFY(deck.find("# Stage 1 of 2: " + formatRoundTrip(5e4) + " Pa") != std::string::npos);
    QVERIFY(deck.find("# Stage 2 of 2: " + formatRoundTrip(2e5) + " Pa") != std::string::npos);
  }

  void cylinderAndEmptySpecimensAreRefused() {
    QTemporaryDir tmp;
    Scene scene = columnScene();
    scene.specimen.container = Container::cylinder(0.004, 0.006);
    QVERIFY_THROWS_EXCEPTION(InputError,
                             exportLammps(columnSpecimen(scene), scene, tmp.path().toStdString()));
    ResultFile empty = columnSpecimen(columnScene());
    empty.particles = ParticleSet{};
    QVERIFY_THROWS_EXCEPTION(InputError,
                             exportLammps(empty, columnScene(), tmp.path().toStdString()));
  }

  void importReadsContactsWallsAndTheEnd() {
    QTemporaryDir tmp;
    const std::string dir = tmp.path().toStdString();
    const Scene scene = columnScene();
    exportLammps(columnSpecimen(scene), scene, dir);
    writeFinalDumps(dir);
    const ResultFile state = importLammps(dir);
    QCOMPARE(state.stage, std::string("compaction"));
    QCOMPARE(state.compaction_end, std::string("settled"));
    QCOMPARE(state.particles.size(), std::size_t{3});
    QCOMPARE(state.particles.position[2].z(), 0.0010945);
    QCOMPARE(state.particles.interval[1], 3);  // kept from the specimen
    // Two grain contacts (the third pair does not touch) and two wall contacts.
    QCOMPARE(state.contacts.size(), std::size_t{4});
    double base_fn = 0, piston_fn = 0, base_ft = 0, base_overlap = 0, pair_overlap = 0;
    for (const ContactRow& c : state.contacts) {
      if (c.b == -5) base_fn = c.fn, base_ft = c.ft, base_overlap = c.overlap;
      if (c.b == -6) piston_fn = c.fn;
      if (c.a == 0 && c.b == 1) {
        QCOMPARE(c.fn, 25.0);
        QCOMPARE(c.ft, 0.5);
        pair_overlap = c.overlap;
      }
    }
    QCOMPARE(base_fn, 30.0);
    QCOMPARE(base_ft, 2.0);
    QCOMPARE(piston_fn, 20.0);  // pushes the grain down, away from the piston: repulsive
    QVERIFY(std::abs(base_overlap - 2e-6) < 1e-12);  // base at z = -0.003, r = 1 mm
    QVERIFY(std::abs(pair_overlap - 1e-6) < 1e-12);
    for (const ContactRow& c : state.contacts) {
      if (c.b == -6) QVERIFY(std::abs(c.overlap - 1.5e-6) < 1e-12);
    }
    // The piston where the marker is, its load the sum of its contacts.
    QCOMPARE(state.walls.size(), std::size_t{6});
    QCOMPARE(state.walls[5].point.z(), 0.001593);
    QVERIFY(std::abs(state.walls[4].point.z() + 0.003) < 1e-15);
    QCOMPARE(state.walls[5].load, 20.0);
    QCOMPARE(state.walls[4].load, 30.0);
    QCOMPARE(state.walls[5].velocity.z(), -1e-6);
  }

  void importOfAFrameIsNotCalledItsEnd() {
    QTemporaryDir tmp;
    const std::string dir = tmp.path().toStdString();
    const Scene scene = columnScene();
    exportLammps(columnSpecimen(scene), scene, dir);
    writeFinalDumps(dir);
    writeText(dir + "/" + kLammpsEndFile, "settled 1\nstep 9000\ntime 1e-4\npiston_z 0.0015\n");
    QCOMPARE(importLammps(dir).compaction_end, std::string("frame"));
  }

  void importRefusesBrokenOrForeignDumps() {
    QTemporaryDir tmp;
    const std::string dir = tmp.path().toStdString();
    const Scene scene = columnScene();
    exportLammps(columnSpecimen(scene), scene, dir);
    writeFinalDumps(dir);
    const std::string atoms = dir + "/" + kLammpsFinalAtomsFile;
    const std::string good = readText(atoms);

    writeText(atoms, good.substr(0, good.rfind("\n3 8")));  // cut short
    QVERIFY2(importError(dir).contains("rows its header announces"), qPrintable(importError(dir)));

    std::string bad = good;
    bad.replace(bad.find("0.0008"), 6, "0.0009");  // another specimen
    writeText(atoms, bad);
    QVERIFY2(importError(dir).contains("radius"), qPrintable(importError(dir)));

    bad = good;
    bad.replace(bad.find("0.0010945"), 9, "1.0.0.945");
    writeText(atoms, bad);
    QVERIFY2(importError(dir).contains("is not a number"), qPrintable(importError(dir)));

    bad = good;
    bad.replace(bad.find("0.0010945"), 9, "nan");
    writeText(atoms, bad);
    QVERIFY2(importError(dir).contains("must be finite"), qPrintable(importError(dir)));

    writeText(atoms, "ITEM: TIMESTEP\nhello\n");
    QVERIFY2(importError(dir).contains("timestep"), qPrintable(importError(dir)));

    writeText(atoms, good);
    writeFinalDumps(
        dir,
        "5 1 0.001 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n");
    QVERIFY2(importError(dir).contains("more rows"), qPrintable(importError(dir)));

    writeFinalDumps(dir);
    std::filesystem::remove(dir + "/" + kLammpsManifestFile);
    QVERIFY2(importError(dir).contains("no manifest"), qPrintable(importError(dir)));
  }

  void dumpReaderGivesNanForAbsentColumnsAndRefusesMissingRequiredOnes() {
    QTemporaryDir tmp;
    const std::string path = tmp.filePath("x.dump").toStdString();
    writeText(path, header("NUMBER OF ATOMS", 2, "id x") + "1 0.5\n2 -0.25\n");
    std::vector<std::pair<double, double>> rows;
    const LammpsDumpHeader h = readLammpsDump(
        path, {"x", "vx"}, {"x"}, [&](const double* v) { rows.emplace_back(v[0], v[1]); });
    QCOMPARE(h.timestep, std::int64_t{5000});
    QCOMPARE(rows.size(), std::size_t{2});
    QCOMPARE(rows[1].first, -0.25);
    QVERIFY(std::isnan(rows[0].second));
    QCOMPARE(h.index_of_requested[1], -1);
    QVERIFY_THROWS_EXCEPTION(InputError, readLammpsDump(path, {"x"}, {"vx"}, [](const double*) {}));
  }
};

QTEST_APPLESS_MAIN(TestLammpsIo)
#include "test_lammps_io.moc"
