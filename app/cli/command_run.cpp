#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/scene_source.hpp"
#include "cli/snapshots.hpp"
#include "cli/stages.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_export.hpp"
#include "io/gsd_json.hpp"
#include "io/packing_json.hpp"
#include "io/result_file.hpp"
#include "io/result_frame.hpp"

namespace soilfabric::cli {

int runRunCommand(const Args& args) {
  const Arguments a(args, {"run", {"--out", "--snapshots"}, {}, 1});
  const bool snapshots = a.onOff("--snapshots", true);
  const std::string out_dir = a.value("--out").value_or("results");
  const LoadedScene loaded = loadSceneArgument(a.positionals());
  ensureDirectory(out_dir);
  const std::filesystem::path dir(out_dir);
  const auto path = [&dir](const char* name) { return (dir / name).string(); };

  std::fprintf(stderr, "run: scene %s\n", loaded.name.c_str());
  std::fprintf(stderr, "run: stages 1-2 of 4: particle list and sequential packing\n");
  const PackedSpecimen packed = packScene(loaded);
  writeTextFileAtomically(path("scene.json"), packed.scene_json);
  writeTextFileAtomically(path("gsd.json"), gsdReportToJson(packed.gsd).dump(2) + "\n");
  writeTextFileAtomically(path("packing.json"), packingReportToJson(packed.report).dump(2) + "\n");
  writeSpecimen(packed, path("specimen.h5"), std::nullopt);
  writeIntervalsCsv(path("intervals.csv"), packed.gsd.list);
  const ResultFile specimen = readResultFile(path("specimen.h5"));

  std::fprintf(stderr, "run: stage 3 of 4: oedometric compaction\n");
  ResultFile state = compactSpecimen(loaded.scene, specimen);
  writeTimeSeriesCsv(path("time_series.csv"), state.time_series);

  std::fprintf(stderr, "run: stage 4 of 4: primary fabric analysis\n");
  const analysis::FabricReport report =
      analyseState(state, analysis::FabricCriterion::fromScene(loaded.scene.fabric));
  writeState(state, path("state.h5"), std::nullopt);
  writeFabricOutputs(report, state, path("report.json"), out_dir);
  printCompactionSummary(state, stdout);
  printFabricSummary(report, stdout);
  std::string pictures;
  if (snapshots) {
    for (const std::string& name :
         writeRunSnapshots(frameFromResult(specimen), frameFromResult(state), out_dir, 1600, 1200))
      pictures += ", " + name;
  }
  std::fprintf(stderr,
               "run: wrote scene.json, gsd.json, packing.json, specimen.h5, state.h5, "
               "report.json, particles.csv, contacts.csv, intervals.csv, fabric_intervals.csv, "
               "time_series.csv%s to %s\n",
               pictures.c_str(), out_dir.c_str());
  if (state.compaction_end != "settled") {
    std::fprintf(stderr,
                 "run: the compaction did not settle (%s): the analysis describes an unsettled "
                 "state\n",
                 state.compaction_end_reason.c_str());
    return 1;
  }
  return 0;
}

}  // namespace soilfabric::cli
