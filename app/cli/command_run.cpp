#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/scene_source.hpp"
#include "common/error.hpp"
#include "gsd/gsd_report.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_export.hpp"
#include "io/gsd_json.hpp"
#include "io/result_file.hpp"
#include "scene/scene_writer.hpp"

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

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error("cannot create output directory " + out_dir + ": " + ec.message());

  std::fprintf(stderr, "run: scene %s\n", loaded.name.c_str());
  std::fprintf(stderr, "run: stage 1/4 grading curve and particle list\n");
  ResultFile result;
  result.stage = "particle-list";
  result.scene_json = dumpScene(loaded.scene);
  result.gsd = makeGsdReport(loaded.scene.gsd, loaded.scene.specimen);

  const std::filesystem::path dir(out_dir);
  writeTextFile((dir / "scene.json").string(), result.scene_json);
  writeTextFile((dir / "gsd.json").string(), gsdReportToJson(*result.gsd).dump(2) + "\n");
  writeIntervalsCsv((dir / "intervals.csv").string(), result.gsd->list);
  writeResultFile((dir / "particle-list.h5").string(), result);
  std::fprintf(stderr,
               "run: %lld particles in %zu intervals, Cu %.4g (%s); wrote scene.json, gsd.json, "
               "intervals.csv, particle-list.h5 to %s\n",
               static_cast<long long>(result.gsd->list.total_count),
               result.gsd->list.intervals.size(), result.gsd->cu,
               gradingClassName(result.gsd->grading_class), out_dir.c_str());
  std::fprintf(stderr,
               "run: stages 2-4 (packing, compaction, fabric analysis) are not in this "
               "version yet; the run stops after stage 1\n");
  return 0;
}

}  // namespace soilfabric::cli
