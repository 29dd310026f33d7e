#include "pipeline/pipeline_stages.hpp"

#include "io/fabric_report_json.hpp"
#include "io/packing_json.hpp"
#include "scene/scene_writer.hpp"

namespace soilfabric::pipeline {

PackedSpecimen packScene(const Scene& scene, const PackingOptions& hooks) {
  PackedSpecimen out{dumpScene(scene), makeGsdReport(scene.gsd, scene.specimen), {}, {}};
  PackingOptions options = hooks;
  options.arrangement = scene.specimen.arrangement;
  options.fill = scene.specimen.fill;
  options.seed = scene.specimen.seed;
  options.densify = scene.specimen.densify;
  out.packing =
      packSpecimen(out.gsd.list, scene.specimen.container, scene.specimen.density, options);
  out.report =
      makePackingReport(out.packing, scene.specimen.container, scene.specimen.porosity, options);
  return out;
}

ResultFile specimenFile(const PackedSpecimen& specimen) {
  ResultFile file;
  file.stage = "packing";
  file.scene_json = specimen.scene_json;
  file.gsd = specimen.gsd;
  file.particles = specimen.packing.particles;
  file.packing_report_json = packingReportToJson(specimen.report).dump();
  return file;
}

CompactedState compactSpecimen(const Scene& scene, const ResultFile& specimen,
                               const oedometer::CompactionControl& control,
                               const oedometer::CompactionCheckpoint* resume) {
  oedometer::CompactionResult run =
      resume != nullptr ? oedometer::resumeCompaction(specimen.particles, scene, *resume, control)
                        : oedometer::compact(specimen.particles, scene, control);
  CompactedState out;
  ResultFile& state = out.state;
  state.stage = "compaction";
  state.scene_json = dumpScene(scene);
  state.gsd = specimen.gsd;
  state.packing_report_json = specimen.packing_report_json;
  state.particles = std::move(run.particles);
  state.contacts = std::move(run.contacts);
  state.walls = std::move(run.walls);
  state.time_series = std::move(run.series);
  state.frames = std::move(run.frames);
  state.compaction_end = oedometer::compactionEndName(run.end);
  state.compaction_end_reason = run.end_reason;
  out.steps = run.steps;
  out.dt = run.dt;
  out.dt_automatic = run.dt_automatic;
  out.stable_limit = run.stable_limit;
  return out;
}

analysis::FabricReport analyseState(ResultFile& state, const analysis::FabricCriterion& criterion) {
  analysis::FabricReport report = analysis::makeFabricReport(state, criterion);
  state.particles.fabric = report.fabric.classes;
  state.analysis_report_json = fabricReportToJson(report).dump();
  return report;
}

}  // namespace soilfabric::pipeline
