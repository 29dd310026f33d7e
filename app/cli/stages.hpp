#pragma once
/// \file
/// The pipeline stages (core/pipeline) as the CLI runs them: progress on stderr, results
/// to files; shared by the single-stage subcommands and `run`.

#include <cstdio>
#include <optional>
#include <string>

#include "analysis/fabric_report.hpp"
#include "cli/scene_source.hpp"
#include "gsd/gsd_report.hpp"
#include "io/result_file.hpp"
#include "packing/packing_report.hpp"
#include "pipeline/pipeline_stages.hpp"

namespace soilfabric::cli {

using pipeline::analyseState;
using pipeline::PackedSpecimen;

/// Stage 1 and 2: particle list and sequential packing, with progress on stderr.
PackedSpecimen packScene(const LoadedScene& scene);

/// Writes the specimen file (HDF5) and, with `csv_dir`, particles.csv and intervals.csv.
void writeSpecimen(const PackedSpecimen& specimen, const std::string& path,
                   const std::optional<std::string>& csv_dir);

/// Stage 3: oedometric compaction of the specimen in `specimen` (a result file from
/// packing) with the oedometer, contact law and time settings of `scene`, with progress on
/// stderr. The returned file (stage "compaction") carries the specimen's GSD and packing
/// report on, plus the final state, contacts, walls and time series.
ResultFile compactSpecimen(const Scene& scene, const ResultFile& specimen);

/// Checkpointing of a compaction: with a path, the run resumes from the checkpoint there
/// if there is one (of the same scene), and writes one every `every_seconds` of
/// wall-clock time while it runs.
struct CheckpointOptions {
  std::optional<std::string> path;
  double every_seconds = 300.0;
};
ResultFile compactSpecimen(const Scene& scene, const ResultFile& specimen,
                           const CheckpointOptions& checkpoints);

/// The compaction figures (end reason, stresses, K0, porosity) as a few lines.
void printCompactionSummary(const ResultFile& state, std::FILE* to);

/// Writes `state` to `path` and, with `csv_dir`, particles.csv, contacts.csv and
/// time_series.csv there.
void writeState(const ResultFile& state, const std::string& path,
                const std::optional<std::string>& csv_dir);

/// The fabric figures (PF fractions, per interval, overlapping zone, criteria) as a table.
void printFabricSummary(const analysis::FabricReport& report, std::FILE* to);

/// Writes report.json, and with `csv_dir` particles.csv (with fabric classes),
/// contacts.csv and fabric_intervals.csv there.
void writeFabricOutputs(const analysis::FabricReport& report, const ResultFile& state,
                        const std::string& report_path, const std::optional<std::string>& csv_dir);

/// The packing figures as a short human-readable table.
void printPackingSummary(const PackingReport& report, std::FILE* to);

/// Creates `dir` (and parents). Throws Error if that fails.
void ensureDirectory(const std::string& dir);

}  // namespace soilfabric::cli
