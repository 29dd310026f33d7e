#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/stages.hpp"
#include "common/error.hpp"
#include "io/result_file.hpp"
#include "scene/scene_reader.hpp"

namespace soilfabric::cli {

int runAnalyseCommand(const Args& args) {
  const Arguments a(args, {"analyse",
                           {"--in", "--report", "--csv", "--out", "--min-contacts",
                            "--force-threshold", "--relative-threshold"},
                           {},
                           0});
  const std::string in = a.required("--in");
  const std::string report_path = a.value("--report").value_or("report.json");
  ResultFile state = readResultFile(in);
  // The criterion of the scene the state came from, with the options on top.
  analysis::FabricCriterion criterion = analysis::FabricCriterion::fromScene(
      parseScene(state.scene_json, in + " (scene_json)").fabric);
  if (auto v = a.number("--min-contacts", 1, false, "must be an integer 1..100")) {
    if (*v != std::floor(*v) || *v > 100)
      throw InputError::field("--min-contacts", *a.value("--min-contacts"),
                              "must be an integer 1..100");
    criterion.min_contacts = static_cast<int>(*v);
  }
  if (auto v = a.number("--force-threshold", 0, false, "must be a force >= 0 N")) {
    criterion.force_threshold = *v;
    criterion.relative_threshold.reset();
  }
  if (auto v = a.number("--relative-threshold", 0, true,
                        "must be a multiple > 0 of the mean normal force")) {
    criterion.relative_threshold = *v;
  }
  const analysis::FabricReport report = analyseState(state, criterion);
  writeFabricOutputs(report, state, report_path, a.value("--csv"));
  if (auto out = a.value("--out")) writeResultFile(*out, state);
  printFabricSummary(report, stdout);
  return 0;
}

}  // namespace soilfabric::cli
