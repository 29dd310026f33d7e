#pragma once
/// \file
/// The four stages of the method as functions of their inputs, shared by the CLI (which
/// adds progress lines and files) and the GUI's worker (which adds live frames): particle
/// list and packing, the specimen's result file, compaction, and analysis.

#include <string>

#include "analysis/fabric_report.hpp"
#include "gsd/gsd_report.hpp"
#include "io/result_file.hpp"
#include "oedometer/compaction.hpp"
#include "packing/packing_report.hpp"
#include "packing/sequential_packing.hpp"
#include "scene/scene.hpp"

namespace soilfabric::pipeline {

/// Stages 1 and 2.
struct PackedSpecimen {
  std::string scene_json;  ///< The complete scene.
  GsdReport gsd;
  PackingResult packing;
  PackingReport report;
};

/// Builds the particle list of `scene` and packs it with the scene's arrangement, fill and
/// seed. `hooks` supplies the progress, placed-particles and cancel members of the
/// packing options (the others come from the scene). Throws InputError on bad input.
PackedSpecimen packScene(const Scene& scene, const PackingOptions& hooks = {});

/// The specimen as a result file (stage "packing").
ResultFile specimenFile(const PackedSpecimen& specimen);

/// Stage 3, with the figures of the run that are not stored in the file.
struct CompactedState {
  ResultFile state;  ///< Stage "compaction": the specimen's GSD and packing report carried on.
  std::int64_t steps = 0;
  double dt = 0.0;  ///< s
  bool dt_automatic = true;
  double stable_limit = 0.0;  ///< s
};

/// Compacts the specimen of `specimen` (a packing result file) in the oedometer of `scene`,
/// from the start or, with `resume`, from a checkpoint of the same run. Throws as
/// oedometer::compact does.
CompactedState compactSpecimen(const Scene& scene, const ResultFile& specimen,
                               const oedometer::CompactionControl& control = {},
                               const oedometer::CompactionCheckpoint* resume = nullptr);

/// Stage 4: classifies `state` with `criterion`, marks every particle's class in `state`
/// and stores the report there (/analysis).
analysis::FabricReport analyseState(ResultFile& state, const analysis::FabricCriterion& criterion);

}  // namespace soilfabric::pipeline
