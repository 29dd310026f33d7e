// The XDMF companions opened through a real XDMF reader: the Xdmf 3 library (Debian's
// libxdmf-dev, the library ParaView's Xdmf3 reader is built on; Debian's VTK 9.1 has no
// XDMF module). What the reader finds must be what the HDF5 file holds: the particles with
// all their arrays and the contacts as lines with their forces, as temporal collections of
// the recorded frames (ending on the final state), or as two grids of the final state
// when the run kept no frames.
#include <QtTest>

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <XdmfAttribute.hpp>
#include <XdmfDomain.hpp>
#include <XdmfGeometry.hpp>
#include <XdmfGridCollection.hpp>
#include <XdmfGridCollectionType.hpp>
#include <XdmfReader.hpp>
#include <XdmfTime.hpp>
#include <XdmfTopology.hpp>
#include <XdmfUnstructuredGrid.hpp>

#include "io/result_file.hpp"

using namespace soilfabric;

namespace {

bool runCli(const QStringList& args, const QString& dir) {
  QProcess p;
  p.setWorkingDirectory(dir);
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(SOILFABRIC_CLI_PATH, args);
  const bool ok =
      p.waitForFinished(300000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  if (!ok) qWarning().noquote() << args.join(' ') << "failed:\n" << p.readAll().right(3000);
  return ok;
}

shared_ptr<XdmfDomain> readXdmf(const QString& path) {
  return shared_dynamic_cast<XdmfDomain>(XdmfReader::New()->read(path.toStdString()));
}

// Every value of an XDMF array, read through its HDF5 controller, as doubles.
std::vector<double> valuesOf(const shared_ptr<XdmfArray>& array) {
  array->read();
  std::vector<double> out(array->getSize());
  for (unsigned int i = 0; i < array->getSize(); ++i) out[i] = array->getValue<double>(i);
  return out;
}

std::vector<double> attributeValues(const shared_ptr<XdmfUnstructuredGrid>& grid,
                                    const std::string& name) {
  const shared_ptr<XdmfAttribute> a = grid->getAttribute(name);
  return a ? valuesOf(a) : std::vector<double>{};
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const Vec3& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

// Checks the particle grid `grid` against the positions, motions and /particles constants.
void compareParticles(const shared_ptr<XdmfUnstructuredGrid>& grid, const ParticleSet& ps,
                      const std::vector<Vec3>& position, const std::vector<Vec3>& velocity,
                      const std::vector<Vec3>& angular_velocity) {
  QCOMPARE(grid->getGeometry()->getNumberPoints(), static_cast<unsigned int>(ps.size()));
  QCOMPARE(valuesOf(grid->getGeometry()), flat(position));
  QCOMPARE(attributeValues(grid, "velocity (m/s)"), flat(velocity));
  QCOMPARE(attributeValues(grid, "angular_velocity (rad/s)"), flat(angular_velocity));
  QCOMPARE(attributeValues(grid, "radius (m)"), ps.radius);
  QCOMPARE(attributeValues(grid, "density (kg/m3)"), ps.density);
  std::vector<double> interval(ps.interval.begin(), ps.interval.end()), fabric;
  for (FabricClass c : ps.fabric) fabric.push_back(static_cast<int>(c));
  QCOMPARE(attributeValues(grid, "interval"), interval);
  QCOMPARE(attributeValues(grid, "fabric (1 PF, 0 LP, -1 none)"), fabric);
}

// Checks the line grid `grid` against contact pairs and forces.
void compareContacts(const shared_ptr<XdmfUnstructuredGrid>& grid,
                     const std::vector<std::int32_t>& pair_nodes, const std::vector<double>& fn,
                     const std::vector<double>& ft, const std::vector<Vec3>& position) {
  QCOMPARE(grid->getTopology()->getNumberElements(), static_cast<unsigned int>(fn.size()));
  QCOMPARE(valuesOf(grid->getTopology()),
           std::vector<double>(pair_nodes.begin(), pair_nodes.end()));
  QCOMPARE(attributeValues(grid, "fn (N)"), fn);
  QCOMPARE(attributeValues(grid, "ft (N)"), ft);
  QCOMPARE(valuesOf(grid->getGeometry()), flat(position));
}

}  // namespace

class TestXdmfReader : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir tmp_;
  ResultFile state_;
  shared_ptr<XdmfDomain> domain_;

  QString writeScene(const QString& name, double frame_every) {
    // The small scene (41 grains, settled within 0.11 ms), a sample every 20 us.
    QFile in(QString(SOILFABRIC_SOURCE_DIR) + "/resources/scenes/small.json");
    if (!in.open(QIODevice::ReadOnly)) return {};
    QJsonObject scene = QJsonDocument::fromJson(in.readAll()).object();
    QJsonObject time = scene["time"].toObject();
    time["output_every"] = 2e-5;
    time["frame_every"] = frame_every;
    scene["time"] = time;
    QFile out(tmp_.filePath(name));
    if (!out.open(QIODevice::WriteOnly)) return {};
    out.write(QJsonDocument(scene).toJson());
    return name;
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    QVERIFY(runCli({"run", writeScene("frames.json", 2e-5), "--out", "out"}, tmp_.path()));
    state_ = readResultFile(tmp_.filePath("out/state.h5").toStdString());
    QVERIFY(state_.frames.size() >= 3);
    domain_ = readXdmf(tmp_.filePath("out/state.xdmf"));
    QVERIFY(domain_ != nullptr);
  }

  void particlesAreATemporalCollectionOfTheFrames() {
    const shared_ptr<XdmfGridCollection> steps = domain_->getGridCollection("particles");
    QVERIFY(steps != nullptr);
    QCOMPARE(steps->getType(), XdmfGridCollectionType::Temporal());
    QCOMPARE(domain_->getNumberUnstructuredGrids(), 0u);  // no static copy beside it
    QCOMPARE(steps->getNumberUnstructuredGrids(), static_cast<unsigned int>(state_.frames.size()));
    for (unsigned int k = 0; k < steps->getNumberUnstructuredGrids(); ++k) {
      const shared_ptr<XdmfUnstructuredGrid> grid = steps->getUnstructuredGrid(k);
      const RecordedFrame& f = state_.frames[k];
      QVERIFY(grid->getTime() != nullptr);
      QCOMPARE(grid->getTime()->getValue(), f.time);
      compareParticles(grid, state_.particles, f.position, f.velocity, f.angular_velocity);
      if (QTest::currentTestFailed()) return;
    }
    // From the first state to the final one, in time order.
    QCOMPARE(state_.frames.front().time, 0.0);
    QVERIFY(state_.frames.front().position != state_.frames.back().position);
    QCOMPARE(state_.frames.back().time, state_.time_series.time.back());
    const ParticleSet& ps = state_.particles;
    compareParticles(steps->getUnstructuredGrid(steps->getNumberUnstructuredGrids() - 1), ps,
                     ps.position, ps.velocity, ps.angular_velocity);
    QVERIFY(std::count(ps.fabric.begin(), ps.fabric.end(), FabricClass::PrimaryFabric) > 0);
  }

  void contactsFollowTheForceNetworkOverTime() {
    const shared_ptr<XdmfGridCollection> steps = domain_->getGridCollection("contacts");
    QVERIFY(steps != nullptr);
    QCOMPARE(steps->getType(), XdmfGridCollectionType::Temporal());
    unsigned int g = 0;
    for (const RecordedFrame& f : state_.frames) {
      if (f.pair_fn.empty()) continue;  // frames without contacts have no lines
      QVERIFY(g < steps->getNumberUnstructuredGrids());
      const shared_ptr<XdmfUnstructuredGrid> grid = steps->getUnstructuredGrid(g++);
      QCOMPARE(grid->getTime()->getValue(), f.time);
      compareContacts(grid, f.pair_nodes, f.pair_fn, f.pair_ft, f.position);
      if (QTest::currentTestFailed()) return;
    }
    QVERIFY(g > 1);
    QCOMPARE(steps->getNumberUnstructuredGrids(), g);
    // The last step is the final contact network.
    std::vector<std::int32_t> nodes;
    std::vector<double> fn, ft;
    for (const ContactRow& c : state_.contacts) {
      if (c.b < 0) continue;
      nodes.insert(nodes.end(), {c.a, c.b});
      fn.push_back(c.fn);
      ft.push_back(c.ft);
    }
    compareContacts(steps->getUnstructuredGrid(g - 1), nodes, fn, ft, state_.particles.position);
  }

  void withoutFramesTheFinalStateIsTwoGrids() {
    QVERIFY(runCli(
        {"compact", writeScene("final.json", 0.0), "--in", "out/specimen.h5", "--out", "final.h5"},
        tmp_.path()));
    const ResultFile state = readResultFile(tmp_.filePath("final.h5").toStdString());
    QVERIFY(state.frames.empty());
    const shared_ptr<XdmfDomain> domain = readXdmf(tmp_.filePath("final.xdmf"));
    QCOMPARE(domain->getNumberGridCollections(), 0u);
    const ParticleSet& ps = state.particles;
    compareParticles(domain->getUnstructuredGrid("particles"), ps, ps.position, ps.velocity,
                     ps.angular_velocity);
    const RecordedFrame last = recordFrame(0.0, ps, state.contacts);
    QVERIFY(!last.pair_fn.empty());
    compareContacts(domain->getUnstructuredGrid("contacts"), last.pair_nodes, last.pair_fn,
                    last.pair_ft, ps.position);
  }

  void packedSpecimenHasParticlesOnly() {
    const shared_ptr<XdmfDomain> specimen = readXdmf(tmp_.filePath("out/specimen.xdmf"));
    const ResultFile packed = readResultFile(tmp_.filePath("out/specimen.h5").toStdString());
    QCOMPARE(specimen->getNumberUnstructuredGrids(), 1u);
    QCOMPARE(specimen->getNumberGridCollections(), 0u);
    const ParticleSet& ps = packed.particles;
    compareParticles(specimen->getUnstructuredGrid("particles"), ps, ps.position, ps.velocity,
                     ps.angular_velocity);
  }
};

QTEST_APPLESS_MAIN(TestXdmfReader)
#include "test_xdmf_reader.moc"
