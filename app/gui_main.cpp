// soilfabric: the Qt 6 desktop application. `soilfabric SCENE.json` opens a scene.

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>

#include "common/version.hpp"
#include "main_window.hpp"
#include "vtk_view.hpp"

int main(int argc, char** argv) {
  soilfabric::ui::VtkView::setDefaultSurfaceFormat();  // before the application exists
  QApplication app(argc, argv);
  QApplication::setApplicationName("SoilFabric");
  QApplication::setOrganizationName("SoilFabric");
  QApplication::setApplicationVersion(soilfabric::kVersion);

  QCommandLineParser parser;
  parser.setApplicationDescription("SoilFabric: primary fabric of granular soils");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("scene", "Scene file (JSON) to open.", "[SCENE]");
  parser.process(app);

  soilfabric::ui::MainWindow window;
  if (!parser.positionalArguments().isEmpty()) {
    QString error;
    if (!window.openScene(parser.positionalArguments().first(), &error)) {
      QMessageBox::critical(&window, "Cannot open scene", error);
    }
  }
  window.show();
  return QApplication::exec();
}
