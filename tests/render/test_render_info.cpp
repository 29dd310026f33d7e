// The render library registers VTK's OpenGL back end (without it nothing is drawn).
#include <QtTest>

#include "render_info.hpp"

class TestRenderInfo : public QObject {
  Q_OBJECT
 private slots:
  void openGlBackEndIsRegistered() {
    QCOMPARE(QString::fromStdString(soilfabric::render::rendererClassName()),
             QString("vtkOpenGLRenderer"));
    QVERIFY(QString::fromStdString(soilfabric::render::vtkVersion()).startsWith("9."));
  }
};

QTEST_APPLESS_MAIN(TestRenderInfo)
#include "test_render_info.moc"
