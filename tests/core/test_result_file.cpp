// HDF5 result files: exact round trip, rejection of wrong, corrupt and truncated files,
// atomic replacement; CSV export.
#include <QtTest>

#include <hdf5.h>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QThread>
#include <QXmlStreamReader>
#include <random>

#include "common/error.hpp"
#include "io/csv_export.hpp"
#include "io/result_file.hpp"
#include "scene/scene.hpp"
#include "scene/scene_writer.hpp"

using namespace soilfabric;

namespace {

ResultFile sampleResult(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  ResultFile r;
  r.stage = "packing";
  r.scene_json = dumpScene(Scene{});
  r.gsd = makeGsdReport(Scene{}.gsd, Scene{}.specimen);
  for (std::size_t i = 0; i < n; ++i) {
    r.particles.add(Vec3(u(rng), u(rng), u(rng)), 1e-3 + 1e-4 * u(rng), 2650.0,
                    static_cast<std::int32_t>(i % 20));
    r.particles.velocity.back() = Vec3(u(rng), u(rng), u(rng));
    r.particles.angular_velocity.back() = Vec3(u(rng), u(rng), u(rng)) * 1e3;
    r.particles.fabric.back() = static_cast<FabricClass>(static_cast<int>(i % 3) - 1);
    r.particles.fixed.back() = i % 5 == 0;
  }
  for (std::int32_t k = 0; k + 1 < static_cast<std::int32_t>(n); k += 7) {
    r.contacts.push_back({k, k % 3 == 0 ? -1 - k % 6 : k + 1, 0.1 * k, 0.01 * k, 1e-7 * k});
  }
  for (int k = 0; k < 5; ++k) {
    r.time_series.time.push_back(1e-4 * k);
    r.time_series.kinetic_energy.push_back(1e-6 / (k + 1));
    r.time_series.elastic_energy.push_back(1e-7 * k);
  }
  // A cylinder cell's side, then five planes (the contacts name six walls).
  for (int w = 0; w < 6; ++w) {
    WallState wall;
    wall.point = Vec3(0, 0, 1e-3 * w);
    wall.load = 0.5 * w;
    wall.area = 1e-4;
    wall.radius = w == 0 ? 0.004 : 0.0;
    r.walls.push_back(wall);
  }
  // Two frames: the first with the contacts, the last without any.
  r.frames.push_back(recordFrame(0.0, r.particles, r.contacts));
  ParticleSet moved = r.particles;
  for (Vec3& p : moved.position) p *= 0.9;
  r.frames.push_back(recordFrame(4e-4, moved, {}));
  return r;
}

QString readError(const QString& path) {
  try {
    readResultFile(path.toStdString());
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

struct XdmfCount {
  int grids = 0, items = 0;
  QStringList polylines;  // NumberOfElements of each line topology
};

// Writes `r` to `h5` and walks its XDMF companion, checking that every data item names a
// dataset of the file beside it with the declared size.
XdmfCount checkXdmf(const QString& h5, const ResultFile& r) {
  writeResultFile(h5.toStdString(), r);
  XdmfCount count;
  QFile xml(QString(h5).replace(".h5", ".xdmf"));
  if (!xml.open(QIODevice::ReadOnly)) return count;
  QXmlStreamReader reader(&xml);
  hid_t file = H5Fopen(h5.toStdString().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  while (file >= 0 && !reader.atEnd()) {
    reader.readNext();
    if (!reader.isStartElement()) continue;
    if (reader.name() == QString("Grid")) ++count.grids;
    if (reader.name() == QString("Topology") &&
        reader.attributes().value("TopologyType") == QString("Polyline"))
      count.polylines << reader.attributes().value("NumberOfElements").toString();
    if (reader.name() != QString("DataItem")) continue;
    qint64 expected = 1;
    for (const QString& d : reader.attributes().value("Dimensions").toString().split(' '))
      expected *= d.toLongLong();
    const QStringList where = reader.readElementText().trimmed().split(':');
    if (where.size() != 2 || where[0] != QFileInfo(h5).fileName()) break;
    const hid_t set = H5Dopen2(file, where[1].toStdString().c_str(), H5P_DEFAULT);
    if (set < 0) break;
    const hid_t space = H5Dget_space(set);
    const bool size_ok = H5Sget_simple_extent_npoints(space) == expected;
    H5Sclose(space);
    H5Dclose(set);
    if (!size_ok) break;
    ++count.items;
  }
  if (file >= 0) H5Fclose(file);
  if (reader.hasError()) count.grids = -1;
  return count;
}

}  // namespace

class TestResultFile : public QObject {
  Q_OBJECT
 private slots:
  void roundTripIsExact() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("a.h5").toStdString();
    const ResultFile written = sampleResult(1000);
    writeResultFile(path, written);
    const ResultFile back = readResultFile(path);
    QVERIFY(back.particles == written.particles);  // bitwise, every array
    QVERIFY(back.contacts == written.contacts);
    QVERIFY(back.time_series == written.time_series);
    QVERIFY(back.frames == written.frames);
    QVERIFY(back.walls == written.walls);  // a cylinder's radius too
    QCOMPARE(back.stage, written.stage);
    QCOMPARE(back.scene_json, written.scene_json);
    QCOMPARE(QString::fromStdString(back.program_version).isEmpty(), false);
    QVERIFY(back.gsd.has_value());
    QVERIFY(back.gsd->curve.points() == written.gsd->curve.points());
    QCOMPARE(back.gsd->cu, written.gsd->cu);
    QCOMPARE(back.gsd->list.total_count, written.gsd->list.total_count);
    for (std::size_t i = 0; i < written.gsd->list.intervals.size(); ++i) {
      const IntervalCount& a = written.gsd->list.intervals[i];
      const IntervalCount& b = back.gsd->list.intervals[i];
      QCOMPARE(b.count, a.count);
      QCOMPARE(b.mass_realised, a.mass_realised);
      QCOMPARE(b.interval.d_begin, a.interval.d_begin);
      QCOMPARE(b.interval.d, a.interval.d);
    }
  }

  void sameContentGivesSameBytes() {
    QTemporaryDir dir;
    writeResultFile(dir.filePath("a.h5").toStdString(), sampleResult(200));
    // HDF5 records object modification times (1 s resolution) unless told not to.
    QThread::msleep(1100);
    writeResultFile(dir.filePath("b.h5").toStdString(), sampleResult(200));
    QFile a(dir.filePath("a.h5")), b(dir.filePath("b.h5"));
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QVERIFY(a.readAll() == b.readAll());
  }

  void emptySetRoundTrips() {
    QTemporaryDir dir;
    ResultFile r;
    r.stage = "particle-list";
    writeResultFile(dir.filePath("e.h5").toStdString(), r);
    const ResultFile back = readResultFile(dir.filePath("e.h5").toStdString());
    QVERIFY(back.particles.empty());
    QVERIFY(!back.gsd.has_value());
  }

  void truncatedFileIsRejectedAtEveryLength() {
    QTemporaryDir dir;
    const QString full = dir.filePath("full.h5");
    writeResultFile(full.toStdString(), sampleResult(500));
    QFile f(full);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    for (double keep : {0.0, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
      const QString cut = dir.filePath(QString("cut-%1.h5").arg(keep));
      QFile out(cut);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(bytes.left(static_cast<qsizetype>(keep * bytes.size())));
      out.close();
      const QString message = readError(cut);
      QVERIFY2(!message.isEmpty(), qPrintable(QString("accepted a file cut to %1").arg(keep)));
      QVERIFY2(message.contains("cut-"), qPrintable(message));  // names the file
    }
  }

  void corruptedBytesAreRejectedOrReadConsistently() {
    QTemporaryDir dir;
    const QString full = dir.filePath("full.h5");
    const ResultFile written = sampleResult(300);
    writeResultFile(full.toStdString(), written);
    QFile f(full);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    std::mt19937 rng(3);
    int refused = 0, read_back = 0;
    for (int trial = 0; trial < 40; ++trial) {
      QByteArray damaged = bytes;
      const qsizetype at = static_cast<qsizetype>(rng() % static_cast<unsigned>(bytes.size() - 64));
      for (int k = 0; k < 64; ++k) damaged[at + k] = static_cast<char>(rng());
      const QString path = dir.filePath(QString("bad-%1.h5").arg(trial));
      QFile out(path);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(damaged);
      out.close();
      // Either a clean InputError, or (damage in bytes the file does not use) exactly what
      // was written: data chunks and metadata carry checksums, so damaged values are
      // never read back as plausible wrong ones. Never a crash.
      try {
        const ResultFile r = readResultFile(path.toStdString());
        QVERIFY2(r.particles == written.particles && r.contacts == written.contacts &&
                     r.time_series == written.time_series && r.frames == written.frames &&
                     r.walls == written.walls && r.scene_json == written.scene_json &&
                     r.stage == written.stage &&
                     r.packing_report_json == written.packing_report_json,
                 qPrintable(QString("damage at byte %1 read back as other data").arg(at)));
        ++read_back;
      } catch (const InputError&) {
        ++refused;
      }
    }
    QVERIFY(refused > 20);  // most bytes of the file are data or metadata
    qInfo("%d damaged files refused, %d read back unchanged", refused, read_back);
  }

  void fuzzFindingsAreRefused() {
    // Inputs found by fuzz/fuzz_result_file, kept as regressions: each must be refused with
    // a message (the release build does not trap UB, so the check is on the outcome).
    // result_file-count-overflow.h5: interval counts near 2^62 whose sum overflowed.
    const QString bad =
        SOILFABRIC_SOURCE_DIR "/tests/data/fuzz-regressions/result_file-count-overflow.h5";
    QVERIFY(QFile::exists(bad));
    // Refused where the damage is, before the counts are summed (without the check the
    // overflowing sum passed and the file was refused only later, for another dataset).
    const QString message = readError(bad);
    QVERIFY2(message.contains("/gsd/intervals") && message.contains("impossible"),
             qPrintable(message));
  }

  void notHdf5AndWrongFormatAreRejected() {
    QTemporaryDir dir;
    const QString text = dir.filePath("text.h5");
    QFile t(text);
    QVERIFY(t.open(QIODevice::WriteOnly));
    t.write("this is not HDF5\n");
    t.close();
    QVERIFY(readError(text).contains("not a readable HDF5 file"));
    QVERIFY(readError(dir.filePath("missing.h5")).contains("missing.h5"));
  }

  void failedWriteKeepsThePreviousFile() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("keep.h5").toStdString();
    writeResultFile(path, sampleResult(10));
    ResultFile broken = sampleResult(10);
    broken.particles.radius.pop_back();  // inconsistent arrays
    QVERIFY_THROWS_EXCEPTION(InputError, writeResultFile(path, broken));
    QCOMPARE(readResultFile(path).particles.size(), std::size_t{10});
    QVERIFY_THROWS_EXCEPTION(
        Error, writeResultFile(dir.filePath("no/such/dir/x.h5").toStdString(), sampleResult(1)));
    // No temporary file left; the XDMF companion is the only other file.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), (QStringList{"keep.h5", "keep.xdmf"}));
  }

  void xdmfCompanionPointsAtDatasetsOfItsSize() {
    // Every DataItem names the HDF5 file beside it, a dataset in it, and that dataset's
    // size; the contact lines are the particle-particle contacts only.
    QTemporaryDir dir;
    const ResultFile with_frames = sampleResult(200);
    ResultFile final_only = with_frames;
    final_only.frames.clear();
    std::size_t pairs = 0;
    for (const ContactRow& c : with_frames.contacts) pairs += c.b >= 0 ? 1 : 0;
    // The final state alone: grids particles (geometry + 6 arrays) and contacts (cells,
    // geometry, fn, ft).
    const XdmfCount final_grids = checkXdmf(dir.filePath("final.h5"), final_only);
    QCOMPARE(final_grids.grids, 2);
    QCOMPARE(final_grids.items, 7 + 4);
    QCOMPARE(final_grids.polylines, QStringList{QString::number(pairs)});
    // With frames: the same grids as temporal collections, particles with both frames and
    // contacts with the one frame that has any.
    const XdmfCount frame_grids = checkXdmf(dir.filePath("frames.h5"), with_frames);
    QCOMPARE(frame_grids.grids, 1 + 2 + 1 + 1);
    QCOMPARE(frame_grids.items, 2 * 7 + 4);
    QCOMPARE(frame_grids.polylines, QStringList{QString::number(pairs)});
  }

  void impossibleFramesAreRefused() {
    // A frame contact naming no particle, and frames whose time goes back.
    QTemporaryDir dir;
    ResultFile bad_id = sampleResult(20);
    bad_id.frames[1].pair_nodes = {0, 20};
    bad_id.frames[1].pair_fn = {1.0};
    bad_id.frames[1].pair_ft = {0.0};
    writeResultFile(dir.filePath("id.h5").toStdString(), bad_id);
    QVERIFY2(readError(dir.filePath("id.h5")).contains("/frames/frame_000001: contact 0"),
             qPrintable(readError(dir.filePath("id.h5"))));
    ResultFile backwards = sampleResult(20);
    backwards.frames[1].time = -1.0;
    writeResultFile(dir.filePath("time.h5").toStdString(), backwards);
    QVERIFY(readError(dir.filePath("time.h5")).contains("goes back"));
    ResultFile short_frame = sampleResult(20);
    short_frame.frames[0].position.pop_back();
    QVERIFY_THROWS_EXCEPTION(InputError,
                             writeResultFile(dir.filePath("short.h5").toStdString(), short_frame));
  }

  void particlesCsvHasTheInterfaceHeaderAndRoundTripNumbers() {
    QTemporaryDir dir;
    const ResultFile r = sampleResult(5);
    const QString path = dir.filePath("particles.csv");
    writeParticlesCsv(path.toStdString(), r.particles);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 6);
    QCOMPARE(lines[0], QString("id,x,y,z,radius,vx,vy,vz,wx,wy,wz,interval,fabric"));
    const QStringList row = lines[2].split(',');
    QCOMPARE(row.size(), 13);
    QCOMPARE(row[0], QString("1"));
    QCOMPARE(row[1].toDouble(), r.particles.position[1].x());  // exact round trip
    QCOMPARE(row[4].toDouble(), r.particles.radius[1]);
    QCOMPARE(row[12], QString(fabricClassName(r.particles.fabric[1])));
  }
};

QTEST_APPLESS_MAIN(TestResultFile)
#include "test_result_file.moc"
