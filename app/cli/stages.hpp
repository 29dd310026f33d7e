#pragma once
/// \file
/// The pipeline stages as the CLI runs them (progress on stderr, results to files),
/// shared by the single-stage subcommands and `run`.

#include <cstdio>
#include <optional>
#include <string>

#include "cli/scene_source.hpp"
#include "gsd/gsd_report.hpp"
#include "packing/packing_report.hpp"

namespace soilfabric::cli {

struct PackedSpecimen {
  std::string scene_json;  ///< The complete scene.
  GsdReport gsd;
  PackingResult packing;
  PackingReport report;
};

/// Stage 1 and 2: particle list and sequential packing, with progress on stderr.
PackedSpecimen packScene(const LoadedScene& scene);

/// Writes the specimen file (HDF5) and, with `csv_dir`, particles.csv and intervals.csv.
void writeSpecimen(const PackedSpecimen& specimen, const std::string& path,
                   const std::optional<std::string>& csv_dir);

/// The packing figures as a short human-readable table.
void printPackingSummary(const PackingReport& report, std::FILE* to);

/// Creates `dir` (and parents). Throws Error if that fails.
void ensureDirectory(const std::string& dir);

}  // namespace soilfabric::cli
