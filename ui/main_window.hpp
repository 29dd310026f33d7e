#pragma once
/// \file
/// The SoilFabric main window: the live 3D view in the middle; the scene (grading curve
/// editor and parameters) on the left; results (PF/LP histograms, compaction plots) below;
/// run controls (Pack, Compact, Analyse, Run all, Pause/Resume, Stop) with progress and
/// ETA on top. The pipeline runs on a worker thread that hands Frames to the view through
/// a mailbox read on a timer, so the view never freezes.

#include <QElapsedTimer>
#include <QMainWindow>
#include <QString>
#include <QThread>

#include "common/eta_estimate.hpp"
#include "pipeline_worker.hpp"
#include "scene/scene.hpp"

class QAction;
class QComboBox;
class QCheckBox;
class QLabel;
class QMenu;
class QProgressBar;
class QTableWidget;
class QTimer;

namespace soilfabric::ui {

class GsdEditor;
class ReplayPanel;
class ResultsPanel;
class ScenePanel;
class VtkView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// Starts with the built-in default scene.
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads the scene file at `path`. On failure keeps the current scene, returns false
  /// and puts the reason (naming the field) in `error`.
  bool openScene(const QString& path, QString* error);
  /// Shows `scene` (named `name` in the title).
  void showScene(const Scene& scene, const QString& name);
  /// The scene as edited; throws InputError naming the field of a bad edit.
  Scene editedScene() const;
  /// Writes the edited scene to `path` (the CLI's format). False with the reason on failure.
  bool saveScene(const QString& path, QString* error);
  /// Opens a result file (.h5): a packed specimen or a compacted or analysed state.
  bool openResult(const QString& path, QString* error);
  /// Writes the 3D view as a PNG of its size. False with the reason on failure.
  bool saveSnapshot(const QString& path, QString* error);

  /// Starts `job` on the worker; false (with the reason in the status bar) if it cannot.
  bool startJob(PipelineJob job);
  void pause(bool paused);
  void stop();
  bool running() const { return running_; }

  // The parts tests drive and look at.
  GsdEditor* gsdEditor() const { return gsd_; }
  ScenePanel* scenePanel() const { return panel_; }
  VtkView* view() const { return view_; }
  ResultsPanel* results() const { return results_; }
  ReplayPanel* replay() const { return replay_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* stageLabel() const { return stage_label_; }
  QTableWidget* intervalTable() const;
  QLabel* summaryLabel() const;
  ResultPointer specimen() const { return specimen_; }
  ResultPointer state() const { return state_; }
  ReportPointer report() const { return report_; }

 signals:
  /// A job ended (`ok` false: it failed, with the reason).
  void jobFinished(bool ok, QString message);

 private:
  void buildActions();
  void buildViewBar();
  void setRunning(bool running);
  void takeFrame();
  void onProgress(const QString& stage, double fraction, const QString& text);
  void onFinished(bool ok, const QString& message);
  void viewOptionsChanged();
  void addRecent(const QString& path);
  void refreshRecent();
  void openSceneDialog();
  void saveSceneDialog();
  void openResultDialog();
  void snapshotDialog();
  void showAbout();
  void highlightInterval(int index, FabricClass fabric);
  void describeParticle(int id);

  GsdEditor* gsd_ = nullptr;
  ScenePanel* panel_ = nullptr;
  VtkView* view_ = nullptr;
  ResultsPanel* results_ = nullptr;
  ReplayPanel* replay_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stage_label_ = nullptr;
  QLabel* eta_label_ = nullptr;
  QComboBox *colouring_ = nullptr, *loose_ = nullptr;
  QCheckBox* chains_ = nullptr;
  QAction *pack_ = nullptr, *compact_ = nullptr, *analyse_ = nullptr, *run_all_ = nullptr,
          *pause_ = nullptr, *stop_ = nullptr;
  QMenu* recent_ = nullptr;
  QTimer* frame_timer_ = nullptr;
  QElapsedTimer frame_clock_;   // since the last live frame was shown
  double frame_cost_ms_ = 0.0;  // showing to composed, of the last live frame
  bool frame_pending_ = false;  // shown, not yet on screen

  FrameMailbox mailbox_;
  QThread thread_;
  PipelineWorker* worker_ = nullptr;
  bool running_ = false;
  QString current_stage_;
  QElapsedTimer stage_clock_;
  EtaEstimate stage_eta_;  // time left of the current stage
  Scene scene_;
  QString scene_name_;
  ResultPointer specimen_, state_;
  ReportPointer report_;
};

}  // namespace soilfabric::ui
