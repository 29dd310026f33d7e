#include "pipeline_worker.hpp"

#include <chrono>
#include <thread>

#include "common/error.hpp"
#include "dem/simulation_frame.hpp"
#include "io/result_frame.hpp"
#include "pipeline/pipeline_stages.hpp"

namespace soilfabric::ui {

namespace {

// Live frames no more often than this: the view cannot show more, copying costs.
constexpr auto kFrameInterval = std::chrono::milliseconds(40);

}  // namespace

PipelineWorker::PipelineWorker(FrameMailbox* mailbox) : mailbox_(mailbox) {}

void PipelineWorker::requestStop() {
  stop_ = true;
  paused_ = false;
}

void PipelineWorker::setPaused(bool paused) { paused_ = paused; }

void PipelineWorker::waitWhilePaused() {
  while (paused_.load() && !stop_.load())
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

void PipelineWorker::start(PipelineJob job, Scene scene, ResultPointer specimen,
                           ResultPointer state) {
  stop_ = false;
  try {
    if (job == PipelineJob::Pack || job == PipelineJob::RunAll) specimen = pack(scene);
    if (stop_) {
      emit finished(true, tr("Stopped during packing."));
      return;
    }
    if (job == PipelineJob::Compact || job == PipelineJob::RunAll) {
      if (!specimen) throw InputError("nothing to compact: pack a specimen first");
      state = compact(scene, specimen);
    }
    if (stop_) {
      emit finished(true, tr("Stopped during compaction; the state so far is shown."));
      return;
    }
    if (job == PipelineJob::Analyse || job == PipelineJob::RunAll) {
      if (!state) throw InputError("nothing to analyse: compact the specimen first");
      analyse(scene, state);
    }
    emit finished(true, tr("Done."));
  } catch (const std::exception& e) {
    emit finished(false, QString::fromStdString(e.what()));
  }
}

ResultPointer PipelineWorker::pack(const Scene& scene) {
  emit progress("packing", 0.0, tr("building the particle list"));
  const GsdReport gsd = makeGsdReport(scene.gsd, scene.specimen);
  std::vector<double> diameters;
  for (const IntervalCount& c : gsd.list.intervals) diameters.push_back(c.interval.d);
  PackingOptions hooks;
  hooks.cancel = &stop_;
  auto last_frame = std::chrono::steady_clock::now() - kFrameInterval;
  hooks.progress = [this](double fraction, std::int64_t placed) {
    waitWhilePaused();
    emit progress("packing", fraction, tr("%1 particles placed").arg(placed));
  };
  hooks.densifying = [this](double fraction) {
    waitWhilePaused();
    emit progress("packing", fraction, tr("densifying the column"));
  };
  hooks.placed = [&](const ParticleSet& placed) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_frame < kFrameInterval) return;
    last_frame = now;
    auto frame = std::make_shared<Frame>();
    frame->stage = "packing";
    frame->particles = placed;
    frame->interval_diameters = diameters;
    mailbox_->publish(std::move(frame));
  };
  const pipeline::PackedSpecimen packing = pipeline::packScene(scene, hooks);
  auto file = std::make_shared<const ResultFile>(pipeline::specimenFile(packing));
  auto frame = std::make_shared<Frame>();
  frame->stage = "packing";
  frame->particles = file->particles;
  frame->interval_diameters = diameters;
  mailbox_->publish(std::move(frame));
  const PackingReport& r = packing.report;
  emit packed(file, tr("%1 of %2 particles placed, porosity %3, height %4 mm")
                        .arg(r.placed)
                        .arg(r.asked)
                        .arg(r.measures.porosity, 0, 'f', 3)
                        .arg(r.specimen_height * 1e3, 0, 'g', 4));
  return file;
}

ResultPointer PipelineWorker::compact(const Scene& scene, const ResultPointer& specimen) {
  const std::vector<double> diameters = intervalDiameters(*specimen);
  oedometer::CompactionControl control;
  control.cancel = &stop_;
  control.progress = [this](const oedometer::CompactionProgress& p) {
    waitWhilePaused();
    emit compactionSample(p.time, p.piston_stress, p.kinetic_energy, p.vertical_strain);
    emit progress("compaction", p.fraction,
                  tr("t %1 ms of at most %7 ms, stage %2/%3, piston %4 kPa of %5 kPa, kinetic "
                     "energy %6 J")
                      .arg(p.time * 1e3, 0, 'g', 3)
                      .arg(p.stage + 1)
                      .arg(p.stages)
                      .arg(p.piston_stress * 1e-3, 0, 'g', 3)
                      .arg(p.target_stress * 1e-3, 0, 'g', 3)
                      .arg(p.kinetic_energy, 0, 'g', 2)
                      .arg(p.time_limit * 1e3, 0, 'g', 3));
  };
  auto last_frame = std::chrono::steady_clock::now() - kFrameInterval;
  control.live = [&](const dem::Simulation& sim) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_frame < kFrameInterval) return;
    last_frame = now;
    auto frame = std::make_shared<Frame>(dem::simulationFrame(sim, "compaction"));
    frame->interval_diameters = diameters;
    mailbox_->publish(std::move(frame));
  };
  emit progress("compaction", 0.0, tr("setting up the oedometer"));
  pipeline::CompactedState run = pipeline::compactSpecimen(scene, *specimen, control);
  auto state = std::make_shared<const ResultFile>(std::move(run.state));
  mailbox_->publish(std::make_shared<const Frame>(frameFromResult(*state)));
  emit compacted(state, QString::fromStdString(state->compaction_end_reason));
  return state;
}

void PipelineWorker::analyse(const Scene& scene, const ResultPointer& state) {
  emit progress("analysis", 0.0, tr("classifying"));
  auto classified = std::make_shared<ResultFile>(*state);
  auto report = std::make_shared<const analysis::FabricReport>(
      pipeline::analyseState(*classified, analysis::FabricCriterion::fromScene(scene.fabric)));
  auto frame = std::make_shared<Frame>(frameFromResult(*classified));
  frame->stage = "analysis";
  mailbox_->publish(std::move(frame));  // after the compaction's last frame: the newest wins
  emit progress("analysis", 1.0, tr("done"));
  emit analysed(ResultPointer(classified), report);
}

}  // namespace soilfabric::ui
