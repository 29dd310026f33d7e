#pragma once
/// \file
/// The simulation side of the GUI: runs the pipeline stages (core/pipeline) on a worker
/// thread, publishes live Frames to a mailbox, reports progress, and hands results back
/// through queued signals. Pause and Stop are atomic flags the stages check every few
/// hundred steps or placements, so they act within a fraction of a second.

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

#include "analysis/fabric_report.hpp"
#include "frame_mailbox.hpp"
#include "io/result_file.hpp"
#include "scene/scene.hpp"

namespace soilfabric::ui {

/// What one start() runs.
enum class PipelineJob { Pack, Compact, Analyse, RunAll };

/// Results handed from the worker to the GUI (immutable once sent).
using ResultPointer = std::shared_ptr<const ResultFile>;
using ReportPointer = std::shared_ptr<const analysis::FabricReport>;

class PipelineWorker : public QObject {
  Q_OBJECT
 public:
  explicit PipelineWorker(FrameMailbox* mailbox);

  /// Thread-safe: ends the running job at its next check (the state so far is kept).
  void requestStop();
  /// Thread-safe: holds the running job at its next check until resumed or stopped.
  void setPaused(bool paused);
  bool paused() const { return paused_.load(); }

 public slots:
  /// Runs `job` on `scene`: Pack needs nothing, Compact a specimen, Analyse a state;
  /// RunAll packs, compacts and analyses. Emits finished() at the end in every case.
  void start(soilfabric::ui::PipelineJob job, soilfabric::Scene scene,
             soilfabric::ui::ResultPointer specimen, soilfabric::ui::ResultPointer state);

 signals:
  /// `stage` is "packing", "compaction" or "analysis"; fraction 0..1 of that stage.
  void progress(QString stage, double fraction, QString text);
  /// During compaction, with each progress report: time (s), piston stress (Pa),
  /// kinetic energy (J), vertical strain (-).
  void compactionSample(double time, double piston_stress, double kinetic_energy,
                        double vertical_strain);
  void packed(soilfabric::ui::ResultPointer specimen, QString summary);
  void compacted(soilfabric::ui::ResultPointer state, QString summary);
  void analysed(soilfabric::ui::ResultPointer state, soilfabric::ui::ReportPointer report);
  /// `ok` false with the reason when the job failed; stopped jobs are ok with a message.
  void finished(bool ok, QString message);

 private:
  ResultPointer pack(const Scene& scene);
  ResultPointer compact(const Scene& scene, const ResultPointer& specimen);
  void analyse(const Scene& scene, const ResultPointer& state);
  void waitWhilePaused();

  FrameMailbox* mailbox_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> paused_{false};
};

}  // namespace soilfabric::ui

Q_DECLARE_METATYPE(soilfabric::ui::PipelineJob)
Q_DECLARE_METATYPE(soilfabric::Scene)
Q_DECLARE_METATYPE(soilfabric::ui::ResultPointer)
Q_DECLARE_METATYPE(soilfabric::ui::ReportPointer)
