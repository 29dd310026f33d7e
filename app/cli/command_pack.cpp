#include <cstdio>
#include <iostream>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/scene_source.hpp"
#include "cli/stages.hpp"
#include "io/packing_json.hpp"

namespace soilfabric::cli {

int runPackCommand(const Args& args) {
  const Arguments a(args, {"pack", {"--out", "--csv"}, {"--json"}, 1});
  const std::string out = a.required("--out");
  const LoadedScene loaded = loadSceneArgument(a.positionals());
  const PackedSpecimen packed = packScene(loaded);
  writeSpecimen(packed, out, a.value("--csv"));
  if (a.flag("--json")) {
    std::cout << packingReportToJson(packed.report).dump(2) << "\n";
  } else {
    printPackingSummary(packed.report, stdout);
  }
  return 0;
}

}  // namespace soilfabric::cli
