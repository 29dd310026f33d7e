// The study presets in resources/scenes hit their uniformity coefficients.
#include <QtTest>

#include <cmath>

#include "gsd/gsd_report.hpp"
#include "scene/scene_reader.hpp"

using namespace soilfabric;

class TestPresets : public QObject {
  Q_OBJECT
 private slots:
  void presetHitsItsCu_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("cu");
    QTest::addColumn<QString>("grading");
    QTest::newRow("NG Cu 2.0") << "ng-cu2.0.json" << 2.0 << "NG";
    QTest::newRow("NG Cu 2.5") << "ng-cu2.5.json" << 2.5 << "NG";
    QTest::newRow("WG Cu 3.0") << "wg-cu3.0.json" << 3.0 << "WG";
    QTest::newRow("WG Cu 3.5") << "wg-cu3.5.json" << 3.5 << "WG";
  }
  void presetHitsItsCu() {
    QFETCH(QString, file);
    QFETCH(double, cu);
    QFETCH(QString, grading);
    const Scene scene =
        loadScene(std::string(SOILFABRIC_SOURCE_DIR) + "/resources/scenes/" + file.toStdString());
    const GsdReport r = makeGsdReport(scene.gsd, scene.specimen);
    QVERIFY2(std::abs(r.cu - cu) <= 0.02 * cu, qPrintable(QString("Cu %1").arg(r.cu)));
    QCOMPARE(QString(gradingClassName(r.grading_class)), grading);
    QCOMPARE(scene.specimen.porosity, 0.35);
    QVERIFY(r.cc > 0.8 && r.cc < 1.1);  // smooth, well-shaped S curves (docs/gsd.md)
    QCOMPARE(r.list.intervals.size(), std::size_t{20});
    QVERIFY(r.list.total_count > 1000);
  }

  void defaultSceneLoads() {
    const Scene scene =
        loadScene(std::string(SOILFABRIC_SOURCE_DIR) + "/resources/scenes/default.json");
    QCOMPARE(scene.gsd.points.size(), std::size_t{4});
    const GsdReport r = makeGsdReport(scene.gsd, scene.specimen);
    // Issue 5's end-to-end benchmark is the default scene with at least 10,000 grains.
    QVERIFY2(r.list.total_count >= 10000, qPrintable(QString::number(r.list.total_count)));
  }

  void cylinderSceneIsTheDefaultInACylinder() {
    const std::string dir = std::string(SOILFABRIC_SOURCE_DIR) + "/resources/scenes/";
    const Scene cylinder = loadScene(dir + "cylinder.json"), box = loadScene(dir + "default.json");
    QCOMPARE(cylinder.specimen.container.shape(), Container::Shape::Cylinder);
    QVERIFY(cylinder.gsd == box.gsd);
    QVERIFY(cylinder.contact == box.contact);
    QCOMPARE(cylinder.specimen.porosity, box.specimen.porosity);
  }
};

QTEST_APPLESS_MAIN(TestPresets)
#include "test_presets.moc"
