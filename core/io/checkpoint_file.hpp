#pragma once
/// \file
/// Compaction checkpoints (HDF5, docs/file-formats.md): the whole state of a running
/// compaction, so a run stopped (killed, out of time on a cluster) resumes and ends with
/// the same bytes as a run never stopped. Written atomically like result files.

#include <string>

#include "oedometer/compaction.hpp"

namespace soilfabric {

/// Format tag of checkpoint files.
inline constexpr const char* kCheckpointFormat = "soilfabric-checkpoint/1";

struct CheckpointFile {
  std::string scene_json;  ///< The complete scene of the run; a resume must use the same.
  oedometer::CompactionCheckpoint state;
};

/// Writes `checkpoint` to `path` atomically (the previous checkpoint stays until the new
/// one is complete). Throws Error on I/O failure.
void writeCheckpointFile(const std::string& path, const CheckpointFile& checkpoint);

/// Reads a checkpoint. Throws InputError if the file is missing, not HDF5, of another
/// format, cut short or internally inconsistent.
CheckpointFile readCheckpointFile(const std::string& path);

}  // namespace soilfabric
