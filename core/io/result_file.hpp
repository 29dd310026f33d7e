#pragma once
/// \file
/// SoilFabric result files (HDF5): one file per stage output, self-describing. Layout in
/// docs/file-formats.md. Writes are atomic (temporary file renamed on success); reads
/// reject a wrong, corrupt or truncated file with an InputError naming what is wrong.

#include <optional>
#include <string>

#include "gsd/gsd_report.hpp"
#include "model/contact_set.hpp"
#include "model/particle_set.hpp"
#include "model/recorded_frame.hpp"
#include "model/wall_state.hpp"

namespace soilfabric {

/// Format tag of result files this version writes and reads.
inline constexpr const char* kResultFormat = "soilfabric-result/1";

/// The content of one result file.
struct ResultFile {
  std::string stage;             ///< Which stage wrote it: "particle-list", "packing", ...
  std::string scene_json;        ///< The complete scene (all defaults) the result came from.
  std::string program_version;   ///< SoilFabric version that wrote it (set on write).
  std::optional<GsdReport> gsd;  ///< Grading curve, sizes and interval table.
  ParticleSet particles;         ///< Particle state; empty before packing.
  /// The packing report (io/packing_json.hpp) when the file holds a packed specimen;
  /// empty otherwise. Stored as /packing, its main figures also as plain attributes.
  std::string packing_report_json;
  std::vector<ContactRow> contacts;  ///< Contacts of the final state (after a simulation).
  TimeSeries time_series;            ///< Energy and stress history (after a simulation).
  std::vector<WallState> walls;      ///< Walls of the final state (after a simulation).
  /// Frames over time (after a simulation), stored as /frames; each has one position and
  /// velocity per particle.
  std::vector<RecordedFrame> frames;
  /// How the compaction ended ("settled", "time-limit", "cancelled") and why, in a
  /// sentence; empty for other stages.
  std::string compaction_end, compaction_end_reason;
  /// The fabric analysis report (analysis/fabric_report_json.hpp), stored as /analysis;
  /// empty before analysis.
  std::string analysis_report_json;
};

/// Writes `result` to `path` atomically. Throws Error on I/O failure (any previous file at
/// `path` stays intact) and InputError if the particle arrays are inconsistent.
void writeResultFile(const std::string& path, const ResultFile& result);

/// Reads a result file. Throws InputError if the file is missing, not HDF5, of another
/// format, cut short or internally inconsistent.
ResultFile readResultFile(const std::string& path);

}  // namespace soilfabric
