// The main window opens scenes and shows their grading; bad scenes are refused with the
// reason and the previous scene kept.
#include <QtTest>

#include <QLabel>
#include <QTableWidget>
#include <QTemporaryDir>

#include "main_window.hpp"

using soilfabric::ui::MainWindow;

class TestMainWindow : public QObject {
  Q_OBJECT
 private slots:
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
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
