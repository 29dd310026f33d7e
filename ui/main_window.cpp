#include "main_window.hpp"

#include <QApplication>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/error.hpp"
#include "common/version.hpp"
#include "gsd/gsd_report.hpp"
#include "render_info.hpp"
#include "scene/default_scene.hpp"
#include "scene/scene_reader.hpp"

namespace soilfabric::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  summary_ = new QLabel(central);
  summary_->setObjectName("gsdSummary");
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_ = new QTableWidget(central);
  table_->setObjectName("intervalTable");
  table_->setColumnCount(6);
  table_->setHorizontalHeaderLabels(
      {"d begin [mm]", "d end [mm]", "d [mm]", "mass [%]", "count", "mass realised [kg]"});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(summary_);
  layout->addWidget(table_);
  setCentralWidget(central);

  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open scene..."), QKeySequence::Open, this, &MainWindow::openSceneDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About SoilFabric"), this, &MainWindow::showAbout);

  showScene(parseScene(kDefaultSceneJson, "built-in default scene"), tr("built-in default scene"));
  resize(900, 640);
}

bool MainWindow::openScene(const QString& path, QString* error) {
  try {
    showScene(loadScene(path.toStdString()), path);
    return true;
  } catch (const Error& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
}

void MainWindow::showScene(const Scene& scene, const QString& name) {
  const GsdReport r = makeGsdReport(scene.gsd, scene.specimen);
  summary_->setText(tr("D10 %1 mm   D30 %2 mm   D60 %3 mm   Cu %4   Cc %5   class %6   "
                       "particles %7")
                        .arg(r.d10 * 1e3, 0, 'g', 4)
                        .arg(r.d30 * 1e3, 0, 'g', 4)
                        .arg(r.d60 * 1e3, 0, 'g', 4)
                        .arg(r.cu, 0, 'g', 4)
                        .arg(r.cc, 0, 'g', 4)
                        .arg(gradingClassName(r.grading_class))
                        .arg(r.list.total_count));
  table_->setRowCount(static_cast<int>(r.list.intervals.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const IntervalCount& c = r.list.intervals[static_cast<std::size_t>(row)];
    const QStringList cells = {QString::number(c.interval.d_begin * 1e3, 'g', 5),
                               QString::number(c.interval.d_end * 1e3, 'g', 5),
                               QString::number(c.interval.d * 1e3, 'g', 5),
                               QString::number(c.interval.mass_fraction * 100.0, 'g', 4),
                               QString::number(c.count),
                               QString::number(c.mass_realised, 'g', 6)};
    for (int col = 0; col < cells.size(); ++col)
      table_->setItem(row, col, new QTableWidgetItem(cells[col]));
  }
  setWindowTitle(tr("SoilFabric - %1").arg(name));
  statusBar()->showMessage(
      tr("%1 particles in %2 intervals").arg(r.list.total_count).arg(r.list.intervals.size()));
}

void MainWindow::openSceneDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open scene"), QString(), tr("Scene files (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openScene(path, &error)) QMessageBox::critical(this, tr("Cannot open scene"), error);
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About SoilFabric"),
                     tr("<b>SoilFabric %1</b><br>Primary fabric of granular soils.<br>"
                        "Qt %2, VTK %3")
                         .arg(kVersion)
                         .arg(qVersion())
                         .arg(QString::fromStdString(render::vtkVersion())));
}

}  // namespace soilfabric::ui
