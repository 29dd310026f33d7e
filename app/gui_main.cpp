// soilfabric: the Qt 6 desktop application. `soilfabric SCENE.json` opens a scene.

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>

#include <cstdio>
#include <string_view>

#include "common/version.hpp"
#include "main_window.hpp"
#include "vtk_view.hpp"

int main(int argc, char** argv) {
  // --version and --help answer without a display (a QApplication would need one).
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--version" || a == "-v") {
      std::printf("soilfabric %s\n", soilfabric::kVersion);
      return 0;
    }
    if (a == "--help" || a == "-h") {
      std::printf(
          "usage: soilfabric [SCENE.json]\n"
          "  The SoilFabric desktop application; opens SCENE.json (a scene file, as for\n"
          "  soilfabric-cli) or the built-in default scene. Needs a display; for servers\n"
          "  use soilfabric-cli. docs/gui.md describes the window.\n"
          "  -h, --help     this text\n"
          "  -v, --version  the version\n");
      return 0;
    }
  }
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
