#include <cstdio>
#include <filesystem>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/scene_source.hpp"
#include "cli/stages.hpp"
#include "common/error.hpp"
#include "io/result_file.hpp"
#include "scene/scene_reader.hpp"

namespace soilfabric::cli {

int runCompactCommand(const Args& args) {
  const Arguments a(
      args, {"compact", {"--in", "--out", "--csv", "--checkpoint", "--checkpoint-every"}, {}, 1});
  const std::string in = a.required("--in");
  const std::string out = a.required("--out");
  const ResultFile specimen = readResultFile(in);
  if (specimen.particles.size() == 0) {
    throw InputError::field("--in", in, "must be a packed specimen (it holds no particles)");
  }
  // Without a SCENE, the scene the specimen was packed with.
  const Scene scene = a.positionals().empty()
                          ? parseScene(specimen.scene_json, in + " (scene_json)")
                          : loadSceneArgument(a.positionals()).scene;
  CheckpointOptions checkpoints;
  checkpoints.path = a.value("--checkpoint");
  if (const auto every = a.number("--checkpoint-every", 0.0, false, "seconds >= 0")) {
    if (!checkpoints.path) {
      throw InputError::field("--checkpoint-every", a.value("--checkpoint-every").value(),
                              "needs --checkpoint FILE");
    }
    checkpoints.every_seconds = *every;
  }
  const ResultFile state = compactSpecimen(scene, specimen, checkpoints);
  writeState(state, out, a.value("--csv"));
  // A finished run needs no checkpoint; a stale one would only confuse the next run.
  if (checkpoints.path) std::filesystem::remove(*checkpoints.path);
  printCompactionSummary(state, stdout);
  return state.compaction_end == "settled" ? 0 : 1;
}

}  // namespace soilfabric::cli
