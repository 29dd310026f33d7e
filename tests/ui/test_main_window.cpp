// The main window driven as a user would, under Xvfb: scenes open and refuse bad input, a
// GSD edit changes Cu, a small scene runs through all stages with live frames, Pause holds
// and Stop ends a run, result files open, scenes and snapshots are saved.
#include <QtTest>

#include <vtkRenderer.h>
#include <QBarSet>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <cmath>

#include "common/error.hpp"
#include "fabric_scene.hpp"
#include "gsd_editor.hpp"
#include "io/result_file.hpp"
#include "main_window.hpp"
#include "pipeline/pipeline_stages.hpp"
#include "replay_panel.hpp"
#include "results_panel.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_writer.hpp"
#include "scene_panel.hpp"
#include "vtk_view.hpp"

using namespace soilfabric;
using soilfabric::ui::MainWindow;

namespace {

const QString kSmallScene = SOILFABRIC_SOURCE_DIR "/tests/data/small_scene.json";

// Cu as shown in the GSD summary.
double shownCu(const MainWindow& w) {
  const QString text = w.summaryLabel()->text();
  const QRegularExpressionMatch m = QRegularExpression("Cu ([0-9.eE+-]+)").match(text);
  return m.hasMatch() ? m.captured(1).toDouble() : -1.0;
}

// Waits for the next jobFinished; its (ok, message), or (false, "timeout").
std::pair<bool, QString> waitForJob(MainWindow& /*window*/, QSignalSpy& spy, int timeout_ms) {
  if (spy.isEmpty() && !spy.wait(timeout_ms)) return {false, "timeout"};
  const QList<QVariant> args = spy.takeFirst();
  return {args.at(0).toBool(), args.at(1).toString()};
}

// SOILFABRIC_SCREENSHOT_DIR=dir keeps pictures of the window's main states (docs/,
// packaging/make-screenshots.sh).
void keepScreenshot(QWidget& window, const char* name) {
  const QByteArray dir = qgetenv("SOILFABRIC_SCREENSHOT_DIR");
  if (!dir.isEmpty()) QVERIFY(window.grab().save(QString::fromUtf8(dir) + "/" + name));
}

// Distinct colours in a picture: a blank or failed view has one or two.
int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3)
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  return colours.size();
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QCoreApplication::setOrganizationName("SoilFabricTests"); }

  void showsTheDefaultScene() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.intervalTable()->rowCount(), 20);
    QVERIFY(w.summaryLabel()->text().contains("Cu"));
    QVERIFY(w.windowTitle().contains("default"));
  }

  void opensAPresetAndRefusesABadScene() {
    MainWindow w;
    QString error;
    QVERIFY(w.openScene(SOILFABRIC_SOURCE_DIR "/resources/scenes/wg-cu3.5.json", &error));
    QVERIFY(w.summaryLabel()->text().contains("WG"));
    QTemporaryDir dir;
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"specimen": {"porosity": 2}})");
    bad.close();
    QVERIFY(!w.openScene(bad.fileName(), &error));
    QVERIFY2(error.contains("specimen.porosity"), qPrintable(error));
    QVERIFY(w.summaryLabel()->text().contains("WG"));  // previous scene kept
  }

  void editingAGsdPointChangesCu() {
    MainWindow w;
    w.show();
    const double before = shownCu(w);
    QVERIFY(before > 1.0);
    QTableWidget* points = w.gsdEditor()->pointTable();
    points->item(0, 0)->setText("0.3");  // the finest diameter, 0.6 -> 0.3 mm: wider grading
    const double after = shownCu(w);
    QVERIFY2(after > before, qPrintable(w.summaryLabel()->text()));
    // Dragging a point on the chart edits the table the same way.
    w.gsdEditor()->movePoint(0, 0.6, 0.0);
    QCOMPARE(points->item(0, 0)->text(), QString("0.6"));
    QVERIFY(std::abs(shownCu(w) - before) < 1e-9);
    // A preset replaces the curve.
    w.gsdEditor()->presets()->activated(w.gsdEditor()->presets()->findText("wg-cu3.5"));
    QVERIFY(w.summaryLabel()->text().contains("WG"));
    w.gsdEditor()->presets()->activated(w.gsdEditor()->presets()->findText("default"));
    QVERIFY(std::abs(shownCu(w) - before) < 1e-9);
    // A curve that is not monotonic is shown as invalid and never used.
    points->item(1, 1)->setText("90");  // 30 % at 1 mm -> 90 %, above the 80 % at 2 mm
    QVERIFY(!w.gsdEditor()->gsd().has_value());
    QVERIFY2(w.summaryLabel()->text().startsWith("Invalid"), qPrintable(w.summaryLabel()->text()));
    QVERIFY_THROWS_EXCEPTION(InputError, w.editedScene());
    QVERIFY(!w.startJob(ui::PipelineJob::Pack));
    keepScreenshot(w, "gui_invalid_grading.png");
  }

  void gapInsideAnIntervalIsShownAsAWarning() {
    MainWindow w;
    w.show();
    QTableWidget* points = w.gsdEditor()->pointTable();
    auto* criteria = w.findChild<QLabel*>("gsdCriteria");
    QVERIFY(criteria != nullptr);
    QVERIFY(!criteria->text().contains("Warning"));
    // No grains between 1 and 2 mm, at 32 % passing: inside the interval of 30-35 %.
    points->item(1, 1)->setText("32");
    points->item(2, 1)->setText("32");
    QVERIFY(w.gsdEditor()->gsd().has_value());  // a gap is a valid curve
    QVERIFY2(criteria->text().contains("Warning") && criteria->text().contains("32 %"),
             qPrintable(criteria->text()));
    // At 30 %, an interval boundary, the gap belongs to neither neighbour: no warning.
    points->item(1, 1)->setText("30");
    points->item(2, 1)->setText("30");
    QVERIFY2(!criteria->text().contains("Warning"), qPrintable(criteria->text()));
  }

  void badParameterIsRefusedWithItsName() {
    MainWindow w;
    ui::ScenePanel* panel = w.scenePanel();
    panel->field("stop.unbalanced_force")->setText("0.02");
    QCOMPARE(w.editedScene().stop.unbalanced_force.value_or(-1), 0.02);
    panel->field("stop.unbalanced_force")->clear();  // blank: off
    QVERIFY(!w.editedScene().stop.unbalanced_force.has_value());
    panel->field("contact.restitution")->setText("1.5");
    try {
      w.editedScene();
      QFAIL("accepted restitution 1.5");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("contact.restitution"), e.what());
    }
    panel->field("contact.restitution")->clear();
    panel->field("fabric.relative_threshold")->setText("2");
    QCOMPARE(w.editedScene().fabric.relative_threshold.value_or(-1), 2.0);
    panel->field("fabric.relative_threshold")->clear();
    auto* stages = w.scenePanel()->findChild<QLineEdit*>("oedometer.stages");
    stages->setText("50, 100, 200");
    QCOMPARE(w.editedScene().oedometer->stressLevels(), (std::vector<double>{5e4, 1e5, 2e5}));
    stages->setText("50, lots");
    QVERIFY_THROWS_EXCEPTION(InputError, w.editedScene());
    stages->clear();
    w.scenePanel()->field("specimen.porosity")->setText("1.5");
    try {
      w.editedScene();
      QFAIL("accepted porosity 1.5");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("specimen.porosity"), e.what());
    }
  }

  void loadingIsChosenInStressModeOnly() {
    MainWindow w;
    ui::ScenePanel* panel = w.scenePanel();
    auto* loading = panel->findChild<QComboBox*>("oedometer.loading");
    QVERIFY(loading);
    QCOMPARE(w.editedScene().oedometer->loading, Loading::Dynamic);
    loading->setCurrentIndex(1);
    QCOMPARE(w.editedScene().oedometer->loading, Loading::QuasiStatic);
    // Velocity mode: the choice is disabled and the scene loads dynamically.
    auto* mode = panel->findChild<QComboBox*>("oedometer.mode");
    QVERIFY(mode);
    mode->setCurrentIndex(1);
    panel->field("oedometer.velocity")->setText("0.01");
    QVERIFY(!loading->isEnabled());
    QCOMPARE(w.editedScene().oedometer->loading, Loading::Dynamic);
    mode->setCurrentIndex(0);
    QVERIFY(loading->isEnabled());
    QCOMPARE(w.editedScene().oedometer->loading, Loading::QuasiStatic);
  }

  void containerShapeIsEditable() {
    // Box to cylinder and back: diameter and height in mm, the y edge hidden for a
    // cylinder; a cylinder scene opens as one; an impossible diameter is refused by name.
    MainWindow w;
    ui::ScenePanel* panel = w.scenePanel();
    auto* shape = panel->findChild<QComboBox*>("specimen.container");
    auto* x = panel->findChild<QLineEdit*>("container.x");
    auto* y = panel->findChild<QLineEdit*>("container.y");
    auto* z = panel->findChild<QLineEdit*>("container.z");
    QVERIFY(shape && x && y && z);
    shape->setCurrentIndex(1);
    x->setText("16");
    z->setText("15");
    const Container c = w.editedScene().specimen.container;
    QCOMPARE(c.shape(), Container::Shape::Cylinder);
    QCOMPARE(c.extent().x(), 0.016);
    QCOMPARE(c.extent().z(), 0.015);
    QVERIFY(y->isHidden());
    x->setText("-1");
    try {
      w.editedScene();
      QFAIL("accepted a diameter of -1 mm");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("cylinder"), e.what());
    }
    shape->setCurrentIndex(0);
    x->setText("12");
    y->setText("13");
    z->setText("14");
    QVERIFY(w.editedScene().specimen.container.extent().isApprox(Vec3(0.012, 0.013, 0.014)));
    QString error;
    QVERIFY2(w.openScene(SOILFABRIC_SOURCE_DIR "/resources/scenes/cylinder.json", &error),
             qPrintable(error));
    QCOMPARE(shape->currentIndex(), 1);
    QCOMPARE(w.editedScene().specimen.container.shape(), Container::Shape::Cylinder);
  }

  void runsASmallSceneThroughAllStages() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString error;
    QVERIFY(w.openScene(kSmallScene, &error));
    QSignalSpy finished(&w, &MainWindow::jobFinished);
    QVERIFY(w.startJob(ui::PipelineJob::RunAll));
    QVERIFY(w.running());
    const auto [ok, message] = waitForJob(w, finished, 120000);
    QVERIFY2(ok, qPrintable(message));
    QVERIFY(w.specimen() && w.state());
    QCOMPARE(w.state()->particles.size(), w.specimen()->particles.size());
    QCOMPARE(w.results()->pfNumberBars()->count(), 4);  // one bar per interval
    double bars = 0;  // PF and LP bars together count every particle once
    for (int i = 0; i < 4; ++i)
      bars += w.results()->pfNumberBars()->at(i) + w.results()->lpNumberBars()->at(i);
    QCOMPARE(bars, static_cast<double>(w.state()->particles.size()));
    QVERIFY(w.results()->summaryLabel()->text().contains("Primary fabric"));
    // The histogram is the report's: bar by bar, by number and by mass.
    QVERIFY(w.report() != nullptr);
    const auto& intervals = w.report()->fabric.intervals;
    for (int i = 0; i < 4; ++i) {
      const auto& r = intervals[static_cast<std::size_t>(i)];
      QCOMPARE(w.results()->pfNumberBars()->at(i), static_cast<double>(r.pf_count));
      QCOMPARE(w.results()->lpNumberBars()->at(i), static_cast<double>(r.count - r.pf_count));
      QCOMPARE(w.results()->pfMassBars()->at(i), r.pf_mass * 1e3);
    }
    QVERIFY(w.results()->compactionSamples() > 0);
    QCOMPARE(w.progressBar()->value(), w.progressBar()->maximum());
    QTest::qWait(100);  // let the view draw the final frame
    QVERIFY(w.view()->frame() != nullptr);
    QVERIFY(!w.view()->frame()->contacts.empty());
    QVERIFY(w.view()->framesDrawn() > 0);
    QVERIFY(distinctColours(w.view()->grabFramebuffer()) > 20);
    keepScreenshot(w, "gui_after_run.png");
    // Clicking on a particle names it in the status bar.
    {
      QSignalSpy picked(w.view(), &ui::VtkView::particlePicked);
      const Vec3 centre = w.view()->frame()->particles.position[0];
      vtkRenderer* renderer = w.view()->scene().renderer();
      renderer->SetWorldPoint(centre.x(), centre.y(), centre.z(), 1.0);
      renderer->WorldToDisplay();
      const double* d = renderer->GetDisplayPoint();
      const qreal ratio = w.view()->devicePixelRatioF();
      const QPoint at(static_cast<int>(d[0] / ratio),
                      w.view()->height() - 1 - static_cast<int>(d[1] / ratio));
      QTest::mouseClick(w.view(), Qt::LeftButton, Qt::NoModifier, at);
      QCOMPARE(picked.count(), 1);  // particle 0 or one in front of it
      QVERIFY2(w.statusBar()->currentMessage().startsWith("Particle"),
               qPrintable(w.statusBar()->currentMessage()));
    }
    // Teaching mode: the packing order and the compaction frames replay.
    ui::ReplayPanel* replay = w.replay();
    QVERIFY(replay->recordedFrames() > 0);
    replay->mode()->setCurrentIndex(0);
    QCOMPARE(replay->slider()->maximum(), static_cast<int>(w.specimen()->particles.size()));
    replay->slider()->setValue(10);
    QCOMPARE(w.view()->frame()->particles.size(), std::size_t(10));
    QCOMPARE(w.view()->frame()->particles.position[9], w.specimen()->particles.position[9]);
    replay->mode()->setCurrentIndex(1);
    replay->slider()->setValue(0);
    QCOMPARE(w.view()->frame()->stage, std::string("compaction"));
    // Clicking a histogram bar highlights its interval in the view.
    emit w.results()->pfNumberBars()->clicked(0);
    QCOMPARE(w.view()->options().highlight_interval.value_or(-1), 0);
  }

  void pauseHoldsAndStopEndsARun() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // The default scene as grown (not densified) packs in a second and its compaction
    // takes minutes: long enough to pause and stop.
    Scene loose = loadScene(SOILFABRIC_SOURCE_DIR "/resources/scenes/default.json");
    loose.specimen.densify = false;
    QTemporaryDir dir;
    QFile file(dir.filePath("loose.json"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QByteArray::fromStdString(dumpScene(loose)));
    file.close();
    QString error;
    QVERIFY2(w.openScene(file.fileName(), &error), qPrintable(error));
    QSignalSpy finished(&w, &MainWindow::jobFinished);
    QVERIFY(w.startJob(ui::PipelineJob::RunAll));
    QTRY_VERIFY_WITH_TIMEOUT(w.stageLabel()->text() == "compaction", 60000);
    QTest::qWait(1500);
    keepScreenshot(w, "gui_compaction_live.png");
    w.pause(true);
    // The worker holds at its next check, which on a busy machine takes a while: wait
    // until the bar has stopped (it must, or the pause does not hold), then see it stay.
    int held = -1;
    const auto stopped = [&] {
      held = w.progressBar()->value();
      QTest::qWait(300);
      return w.progressBar()->value() == held;
    };
    QTRY_VERIFY_WITH_TIMEOUT(stopped(), 10000);
    QTest::qWait(500);
    QCOMPARE(w.progressBar()->value(), held);  // no progress while paused
    w.pause(false);
    QTest::qWait(300);
    QElapsedTimer clock;
    clock.start();
    w.stop();
    const auto [ok, message] = waitForJob(w, finished, 10000);
    const qint64 latency = clock.elapsed();
    qInfo("stop to finished: %lld ms", static_cast<long long>(latency));
    QVERIFY2(ok, qPrintable(message));
    QVERIFY2(message.contains("Stopped"), qPrintable(message));
    QVERIFY(!w.running());
    QVERIFY(w.view()->frame() != nullptr);  // the state so far stays in view
    QVERIFY(latency < 2000);                // a stop that hangs is a failure
  }

  void opensResultFilesAndRefusesCorruptOnes() {
    QTemporaryDir dir;
    const Scene scene = loadScene(kSmallScene.toStdString());
    const std::string path = dir.filePath("specimen.h5").toStdString();
    writeResultFile(path, pipeline::specimenFile(pipeline::packScene(scene)));
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString error;
    QVERIFY2(w.openResult(QString::fromStdString(path), &error), qPrintable(error));
    QVERIFY(w.specimen() != nullptr);
    QCOMPARE(w.view()->frame()->particles.size(), w.specimen()->particles.size());
    QTRY_VERIFY(w.view()->framesDrawn() > 0);
    QCOMPARE(w.view()->scene().shown().particles, w.specimen()->particles.size());
    QFile corrupt(dir.filePath("corrupt.h5"));
    QVERIFY(corrupt.open(QIODevice::WriteOnly));
    corrupt.write("not an HDF5 file at all");
    corrupt.close();
    QVERIFY(!w.openResult(corrupt.fileName(), &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(w.view()->frame()->particles.size(), w.specimen()->particles.size());  // kept
  }

  void savesTheSceneAndASnapshot() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.scenePanel()->field("specimen.porosity")->setText("0.4");
    QTemporaryDir dir;
    QString error;
    QVERIFY2(w.saveScene(dir.filePath("s.json"), &error), qPrintable(error));
    const Scene saved = loadScene(dir.filePath("s.json").toStdString());
    QCOMPARE(saved.specimen.porosity, 0.4);
    QVERIFY(saved == w.editedScene());
    QVERIFY2(w.saveSnapshot(dir.filePath("view.png"), &error), qPrintable(error));
    QImage png(dir.filePath("view.png"));
    QCOMPARE(png.size(), w.view()->grabFramebuffer().size());
  }
};

// QTEST_MAIN, with VTK's surface format set before the application exists (as in main).
int main(int argc, char** argv) {
  soilfabric::ui::VtkView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  TestMainWindow test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_main_window.moc"
