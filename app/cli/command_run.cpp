#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/scene_source.hpp"
#include "cli/stages.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/gsd_json.hpp"
#include "io/packing_json.hpp"

namespace soilfabric::cli {

namespace {

void writeTextFile(const std::string& path, const std::string& text) {
  AtomicFileWrite atomic(path);
  {
    std::ofstream out(atomic.tempPath(), std::ios::binary);
    out << text;
    if (!out.flush()) throw Error("writing " + path + " failed");
  }
  atomic.commit();
}

}  // namespace

int runRunCommand(const Args& args) {
  const Arguments a(args, {"run", {"--out"}, {}, 1});
  const std::string out_dir = a.value("--out").value_or("results");
  const LoadedScene loaded = loadSceneArgument(a.positionals());
  ensureDirectory(out_dir);
  const std::filesystem::path dir(out_dir);

  std::fprintf(stderr, "run: scene %s\n", loaded.name.c_str());
  std::fprintf(stderr, "run: stages 1-2 of 4: particle list and sequential packing\n");
  const PackedSpecimen packed = packScene(loaded);
  writeTextFile((dir / "scene.json").string(), packed.scene_json);
  writeTextFile((dir / "gsd.json").string(), gsdReportToJson(packed.gsd).dump(2) + "\n");
  writeTextFile((dir / "packing.json").string(), packingReportToJson(packed.report).dump(2) + "\n");
  writeSpecimen(packed, (dir / "specimen.h5").string(), out_dir);
  std::fprintf(stderr,
               "run: wrote scene.json, gsd.json, packing.json, specimen.h5, particles.csv, "
               "intervals.csv to %s\n",
               out_dir.c_str());
  std::fprintf(stderr,
               "run: stages 3-4 (DEM compaction, fabric analysis) are not in this version yet; "
               "the run stops after packing\n");
  return 0;
}

}  // namespace soilfabric::cli
