#include "main_window.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QSaveFile>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "common/error.hpp"
#include "common/version.hpp"
#include "gsd_editor.hpp"
#include "io/atomic_file.hpp"
#include "io/result_file.hpp"
#include "io/result_frame.hpp"
#include "render_info.hpp"
#include "replay_panel.hpp"
#include "results_panel.hpp"
#include "scene/default_scene.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_writer.hpp"
#include "scene_panel.hpp"
#include "vtk_view.hpp"

namespace soilfabric::ui {

namespace {

constexpr int kMaxRecent = 8;
constexpr int kFramePollMs = 30;  // the view takes the newest frame this often

bool classified(const ResultFile& file) {
  for (FabricClass c : file.particles.fabric)
    if (c != FabricClass::Unknown) return true;
  return false;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  qRegisterMetaType<ResultPointer>();
  qRegisterMetaType<ReportPointer>();

  view_ = new VtkView(this);
  view_->setObjectName("view");
  setCentralWidget(view_);

  gsd_ = new GsdEditor(this);
  panel_ = new ScenePanel(this);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  auto* scene_tabs = new QTabWidget(this);
  scene_tabs->addTab(gsd_, tr("Grading"));
  scene_tabs->addTab(scroll, tr("Parameters"));
  auto* scene_dock = new QDockWidget(tr("Scene"), this);
  scene_dock->setObjectName("sceneDock");
  scene_dock->setWidget(scene_tabs);
  addDockWidget(Qt::LeftDockWidgetArea, scene_dock);

  results_ = new ResultsPanel(this);
  results_->setMinimumHeight(280);
  auto* results_dock = new QDockWidget(tr("Results"), this);
  results_dock->setObjectName("resultsDock");
  results_dock->setWidget(results_);
  addDockWidget(Qt::BottomDockWidgetArea, results_dock);

  replay_ = new ReplayPanel(this);
  auto* replay_dock = new QDockWidget(tr("Replay"), this);
  replay_dock->setObjectName("replayDock");
  replay_dock->setWidget(replay_);
  addDockWidget(Qt::BottomDockWidgetArea, replay_dock);
  connect(replay_, &ReplayPanel::frameChosen, this, [this](std::shared_ptr<const Frame> frame) {
    if (!running_) view_->showFrame(std::move(frame), view_->options());
  });

  buildActions();
  buildViewBar();
  viewOptionsChanged();  // the view starts with what the view bar shows

  worker_ = new PipelineWorker(&mailbox_);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &PipelineWorker::progress, this, &MainWindow::onProgress);
  connect(worker_, &PipelineWorker::compactionSample, results_, &ResultsPanel::addCompactionSample);
  connect(worker_, &PipelineWorker::packed, this, [this](ResultPointer specimen, QString summary) {
    specimen_ = specimen;
    replay_->setSpecimen(specimen);
    state_.reset();
    report_.reset();
    results_->showReport(nullptr);
    gsd_->showRealised(specimen.get());
    statusBar()->showMessage(tr("Packed: %1").arg(summary));
  });
  connect(worker_, &PipelineWorker::compacted, this, [this](ResultPointer state, QString summary) {
    state_ = state;
    report_.reset();
    // The final state always ends the replay, even of a run too short for live frames.
    auto last = std::make_shared<Frame>(frameFromResult(*state));
    last->stage = "compaction";
    replay_->record(last);
    statusBar()->showMessage(tr("Compaction: %1").arg(summary));
  });
  connect(worker_, &PipelineWorker::analysed, this,
          [this](ResultPointer state, ReportPointer report) {
            state_ = state;
            report_ = report;
            results_->showReport(report.get());
            const auto& zone = report->fabric.overlap;
            gsd_->showOverlapZone(zone.exists ? zone.d_from * 1e3 : 0,
                                  zone.exists ? zone.d_to * 1e3 : 0);
            colouring_->setCurrentIndex(static_cast<int>(render::ParticleColouring::Fabric));
          });
  connect(worker_, &PipelineWorker::finished, this, &MainWindow::onFinished);
  connect(results_, &ResultsPanel::intervalSelected, this, &MainWindow::highlightInterval);
  connect(view_, &VtkView::particlePicked, this, &MainWindow::describeParticle);
  connect(panel_, &ScenePanel::edited, this, [this] {
    try {
      gsd_->setSpecimen(panel_->scene().specimen);
      statusBar()->clearMessage();
    } catch (const Error& e) {
      statusBar()->showMessage(QString::fromStdString(e.what()));
    }
  });
  thread_.start();

  connect(view_, &QOpenGLWidget::frameSwapped, this, [this] {
    if (!frame_pending_) return;
    frame_cost_ms_ = static_cast<double>(frame_clock_.elapsed());
    frame_pending_ = false;
  });
  frame_timer_ = new QTimer(this);
  connect(frame_timer_, &QTimer::timeout, this, &MainWindow::takeFrame);
  frame_timer_->start(kFramePollMs);

  showScene(parseScene(kDefaultSceneJson, "built-in default scene"), tr("built-in default scene"));
  setRunning(false);
  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray())) resize(1400, 900);
  restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  worker_->requestStop();
  thread_.quit();
  thread_.wait();
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open scene..."), QKeySequence::Open, this, &MainWindow::openSceneDialog);
  file->addAction(tr("&Save scene as..."), QKeySequence::SaveAs, this,
                  &MainWindow::saveSceneDialog);
  file->addAction(tr("Open &result (.h5)..."), QKeySequence(tr("Ctrl+R")), this,
                  &MainWindow::openResultDialog);
  recent_ = file->addMenu(tr("Recent files"));
  file->addAction(tr("Save &snapshot (PNG)..."), QKeySequence(tr("Ctrl+P")), this,
                  &MainWindow::snapshotDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);
  refreshRecent();

  QToolBar* run = addToolBar(tr("Run"));
  run->setObjectName("runBar");
  QMenu* run_menu = menuBar()->addMenu(tr("&Run"));
  auto add = [&](const QString& text, const QKeySequence& key, auto slot) {
    QAction* a = run_menu->addAction(text, key, this, slot);
    run->addAction(a);
    return a;
  };
  pack_ = add(tr("Pack"), QKeySequence(tr("F5")), [this] { startJob(PipelineJob::Pack); });
  compact_ = add(tr("Compact"), QKeySequence(tr("F6")), [this] { startJob(PipelineJob::Compact); });
  analyse_ = add(tr("Analyse"), QKeySequence(tr("F7")), [this] { startJob(PipelineJob::Analyse); });
  run_all_ = add(tr("Run all"), QKeySequence(tr("F9")), [this] { startJob(PipelineJob::RunAll); });
  pause_ = add(tr("Pause"), QKeySequence(tr("Space")), [this] { pause(pause_->isChecked()); });
  pause_->setCheckable(true);
  stop_ = add(tr("Stop"), QKeySequence(tr("Esc")), [this] { stop(); });
  stage_label_ = new QLabel(tr("idle"), this);
  stage_label_->setObjectName("stageLabel");
  stage_label_->setMinimumWidth(110);
  progress_ = new QProgressBar(this);
  progress_->setObjectName("progress");
  progress_->setRange(0, 1000);
  progress_->setMinimumWidth(220);
  eta_label_ = new QLabel(this);
  eta_label_->setMinimumWidth(360);
  run->addSeparator();
  run->addWidget(stage_label_);
  run->addWidget(progress_);
  run->addWidget(eta_label_);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About SoilFabric"), this, &MainWindow::showAbout);
}

void MainWindow::buildViewBar() {
  QToolBar* bar = addToolBar(tr("View"));
  bar->setObjectName("viewBar");
  colouring_ = new QComboBox(this);
  colouring_->setObjectName("colouring");
  colouring_->addItems(
      {tr("by size interval"), tr("PF / LP"), tr("by coordination"), tr("by particle load")});
  colouring_->setToolTip(tr("How particles are coloured"));
  loose_ = new QComboBox(this);
  loose_->addItems({tr("LP shown"), tr("LP faded"), tr("LP hidden")});
  loose_->setToolTip(tr("How loose particles are drawn once analysed"));
  chains_ = new QCheckBox(tr("force chains"), this);
  chains_->setChecked(true);
  chains_->setToolTip(tr("Contacts above the mean normal force, thickness and colour by force"));
  bar->addWidget(colouring_);
  bar->addWidget(loose_);
  bar->addWidget(chains_);
  bar->addSeparator();
  for (auto [name, preset] : {std::pair{tr("Iso"), render::CameraPreset::Iso},
                              std::pair{tr("Front"), render::CameraPreset::Front},
                              std::pair{tr("Side"), render::CameraPreset::Side},
                              std::pair{tr("Top"), render::CameraPreset::Top}}) {
    const render::CameraPreset p = preset;
    bar->addAction(name, this, [this, p] { view_->setCameraPreset(p); });
  }
  bar->addAction(tr("Reset"), this,
                 [this] { view_->setCameraPreset(view_->options().camera.preset); });
  bar->addAction(tr("Snapshot"), this, &MainWindow::snapshotDialog);
  connect(colouring_, &QComboBox::currentIndexChanged, this, &MainWindow::viewOptionsChanged);
  connect(loose_, &QComboBox::currentIndexChanged, this, &MainWindow::viewOptionsChanged);
  connect(chains_, &QCheckBox::toggled, this, &MainWindow::viewOptionsChanged);
}

void MainWindow::viewOptionsChanged() {
  render::RenderOptions o = view_->options();
  o.colouring = static_cast<render::ParticleColouring>(colouring_->currentIndex());
  o.loose = static_cast<render::LooseDisplay>(loose_->currentIndex());
  o.chains = chains_->isChecked();
  o.highlight_interval.reset();
  view_->setOptions(o);
}

void MainWindow::highlightInterval(int index, FabricClass fabric) {
  render::RenderOptions o = view_->options();
  o.highlight_interval = index;
  o.highlight_class = fabric;
  view_->setOptions(o);
  statusBar()->showMessage(
      tr("Highlighted: interval %1, %2 particles").arg(index).arg(fabricClassName(fabric)));
}

void MainWindow::describeParticle(int id) {
  const std::shared_ptr<const Frame> frame = view_->frame();
  if (!frame || id < 0 || static_cast<std::size_t>(id) >= frame->particles.size()) return;
  const ParticleSet& p = frame->particles;
  const auto i = static_cast<std::size_t>(id);
  int contacts = 0;
  for (const ContactRow& c : frame->contacts)
    if (c.fn > 0 && (c.a == id || c.b == id)) ++contacts;
  const char* fabric = fabricClassName(p.fabric[i]);
  statusBar()->showMessage(tr("Particle %1: d %2 mm, interval %3, %4, %5 contacts with fn > 0")
                               .arg(id)
                               .arg(2e3 * p.radius[i], 0, 'g', 4)
                               .arg(p.interval[i])
                               .arg(*fabric ? QString(fabric) : tr("not analysed"))
                               .arg(contacts));
}

QTableWidget* MainWindow::intervalTable() const { return gsd_->intervalTable(); }
QLabel* MainWindow::summaryLabel() const { return gsd_->summaryLabel(); }

bool MainWindow::openScene(const QString& path, QString* error) {
  try {
    showScene(loadScene(path.toStdString()), path);
    addRecent(path);
    return true;
  } catch (const Error& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
}

void MainWindow::showScene(const Scene& scene, const QString& name) {
  scene_ = scene;
  scene_name_ = name;
  gsd_->setGsd(scene.gsd, scene.specimen);
  panel_->setScene(scene);
  setWindowTitle(tr("SoilFabric - %1").arg(name));
}

Scene MainWindow::editedScene() const {
  Scene scene = panel_->scene();
  const std::optional<GsdSection> gsd = gsd_->gsd();
  if (!gsd) throw InputError(("gsd.points_mm_percent: " + gsd_->problem()).toStdString());
  scene.gsd = *gsd;
  return parseScene(dumpScene(scene), "the edited scene");
}

bool MainWindow::saveScene(const QString& path, QString* error) {
  try {
    writeTextFileAtomically(path.toStdString(), dumpScene(editedScene()) + "\n");
    addRecent(path);
    return true;
  } catch (const Error& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool MainWindow::openResult(const QString& path, QString* error) {
  if (running_) {
    if (error) *error = tr("a job is running: stop it first");
    return false;
  }
  try {
    auto file = std::make_shared<const ResultFile>(readResultFile(path.toStdString()));
    if (!file->scene_json.empty())
      showScene(parseScene(file->scene_json, path.toStdString()), QFileInfo(path).fileName());
    report_.reset();
    results_->showReport(nullptr);
    if (file->stage == "packing") {
      specimen_ = file;
      replay_->setSpecimen(file);
      state_.reset();
      gsd_->showRealised(file.get());
    } else {
      state_ = file;
    }
    if (classified(*file))
      colouring_->setCurrentIndex(static_cast<int>(render::ParticleColouring::Fabric));
    view_->showFrame(std::make_shared<const Frame>(frameFromResult(*file)), view_->options());
    view_->setCameraPreset(view_->options().camera.preset);
    addRecent(path);
    statusBar()->showMessage(tr("Opened %1 (%2, %3 particles)")
                                 .arg(path, QString::fromStdString(file->stage))
                                 .arg(file->particles.size()));
    // An analysed state: recompute the report (a fraction of a second) for the histograms.
    if (classified(*file)) startJob(PipelineJob::Analyse);
    return true;
  } catch (const Error& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool MainWindow::saveSnapshot(const QString& path, QString* error) {
  const QImage image = view_->grabFramebuffer();
  QSaveFile file(path);  // written beside and renamed: never a half picture
  if (image.isNull() || !file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") ||
      !file.commit()) {
    if (error) *error = tr("cannot write %1").arg(path);
    return false;
  }
  return true;
}

bool MainWindow::startJob(PipelineJob job) {
  if (running_) return false;
  Scene scene;
  try {
    scene = editedScene();
  } catch (const Error& e) {
    statusBar()->showMessage(tr("Cannot run: %1").arg(QString::fromStdString(e.what())));
    emit jobFinished(false, QString::fromStdString(e.what()));
    return false;
  }
  if ((job == PipelineJob::Compact && !specimen_) || (job == PipelineJob::Analyse && !state_)) {
    const QString why = job == PipelineJob::Compact ? tr("pack a specimen first")
                                                    : tr("compact the specimen first");
    statusBar()->showMessage(tr("Cannot run: %1").arg(why));
    emit jobFinished(false, why);
    return false;
  }
  if (job == PipelineJob::Pack || job == PipelineJob::RunAll) {
    colouring_->setCurrentIndex(static_cast<int>(render::ParticleColouring::Interval));
    view_->setCameraPreset(view_->options().camera.preset);
  }
  if (job == PipelineJob::Compact || job == PipelineJob::RunAll) {
    results_->startCompaction();
    replay_->clearRecording();
  }
  setRunning(true);
  current_stage_.clear();
  ResultPointer specimen = specimen_, state = state_;
  QMetaObject::invokeMethod(
      worker_,
      [worker = worker_, job, scene, specimen, state] {
        worker->start(job, scene, specimen, state);
      },
      Qt::QueuedConnection);
  return true;
}

void MainWindow::pause(bool paused) {
  if (!running_) return;
  worker_->setPaused(paused);
  pause_->setChecked(paused);
  pause_->setText(paused ? tr("Resume") : tr("Pause"));
  stage_label_->setText(paused ? tr("%1 (paused)").arg(current_stage_) : current_stage_);
}

void MainWindow::stop() {
  if (running_) worker_->requestStop();
}

void MainWindow::setRunning(bool running) {
  running_ = running;
  for (QAction* a : {pack_, compact_, analyse_, run_all_}) a->setEnabled(!running);
  replay_->setEnabled(!running);  // live frames own the view while a job runs
  pause_->setEnabled(running);
  stop_->setEnabled(running);
  if (!running) {
    pause_->setChecked(false);
    pause_->setText(tr("Pause"));
  }
}

void MainWindow::takeFrame() {
  // Live frames may take at most half of the GUI thread: after a frame that cost C ms from
  // showing to composed on screen, the next waits at least C ms more. The view then never
  // holds the event loop for long, whatever the specimen size or renderer speed.
  if (frame_pending_ && frame_clock_.elapsed() < 1000) return;
  if (!frame_pending_ && frame_clock_.isValid() && frame_clock_.elapsed() < 2 * frame_cost_ms_)
    return;
  std::shared_ptr<const Frame> frame = mailbox_.take();
  if (!frame) return;
  if (frame->stage == "compaction") replay_->record(frame);  // what was seen, for replay
  frame_clock_.restart();
  frame_pending_ = true;
  view_->showFrame(frame, view_->options());
}

void MainWindow::onProgress(const QString& stage, double fraction, const QString& text) {
  if (stage != current_stage_) {
    current_stage_ = stage;
    stage_clock_.start();
    stage_eta_ = EtaEstimate();
  }
  stage_label_->setText(stage);
  progress_->setValue(static_cast<int>(1000 * fraction));
  QString eta;
  if (fraction < 1.0) {
    const std::optional<double> left = stage_eta_.update(fraction, stage_clock_.elapsed() / 1000.0);
    eta = left ? tr(", about %1 s left").arg(*left, 0, 'f', 0) : tr(", time left unknown");
  }
  eta_label_->setText(text + eta);
}

void MainWindow::onFinished(bool ok, const QString& message) {
  setRunning(false);
  stage_label_->setText(ok ? tr("idle") : tr("failed"));
  if (ok) {
    progress_->setValue(progress_->maximum());
    statusBar()->showMessage(message);
  } else {
    progress_->setValue(0);
    statusBar()->showMessage(tr("Failed: %1").arg(message));
    // Window-modal but not blocking: the window stays live and the edits are kept.
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Run failed"), message, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
  emit jobFinished(ok, message);
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  files.removeAll(path);
  files.prepend(QFileInfo(path).absoluteFilePath());
  while (files.size() > kMaxRecent) files.removeLast();
  settings.setValue("recentFiles", files);
  refreshRecent();
}

void MainWindow::refreshRecent() {
  recent_->clear();
  const QStringList files = QSettings().value("recentFiles").toStringList();
  for (const QString& f : files) {
    recent_->addAction(QFileInfo(f).fileName(), this, [this, f] {
      QString error;
      const bool ok = f.endsWith(".h5") ? openResult(f, &error) : openScene(f, &error);
      if (!ok) QMessageBox::critical(this, tr("Cannot open"), error);
    });
  }
  recent_->setEnabled(!files.isEmpty());
}

void MainWindow::openSceneDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open scene"), QString(), tr("Scene files (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openScene(path, &error)) QMessageBox::critical(this, tr("Cannot open scene"), error);
}

void MainWindow::saveSceneDialog() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save scene"), QString(), tr("Scene files (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveScene(path, &error)) QMessageBox::critical(this, tr("Cannot save scene"), error);
}

void MainWindow::openResultDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open result"), QString(),
                                                    tr("SoilFabric results (*.h5)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openResult(path, &error)) QMessageBox::critical(this, tr("Cannot open result"), error);
}

void MainWindow::snapshotDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save snapshot"), "snapshot.png",
                                                    tr("PNG pictures (*.png)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveSnapshot(path, &error)) QMessageBox::critical(this, tr("Cannot save snapshot"), error);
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
