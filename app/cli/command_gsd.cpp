#include <cstdio>
#include <iostream>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/scene_source.hpp"
#include "gsd/gsd_report.hpp"
#include "io/gsd_json.hpp"

namespace soilfabric::cli {

namespace {

void printTable(const LoadedScene& loaded, const GsdReport& r) {
  const SpecimenSection& s = loaded.scene.specimen;
  std::printf("Scene: %s\n", loaded.name.c_str());
  std::printf("Grading: D10 %.4g mm, D30 %.4g mm, D60 %.4g mm, Cu %.4g, Cc %.4g, class %s\n",
              r.d10 * 1e3, r.d30 * 1e3, r.d60 * 1e3, r.cu, r.cc, gradingClassName(r.grading_class));
  std::printf("Specimen: %s, porosity %.4g, grain density %.6g kg/m^3, solid mass %.6g kg\n",
              s.container.describe().c_str(), s.porosity, s.density, r.list.solid_mass);
  std::printf("%5s %12s %12s %10s %10s %10s %15s %15s\n", "index", "d_begin[mm]", "d_end[mm]",
              "d[mm]", "mass[%]", "count", "mass_asked[kg]", "realised[kg]");
  for (const IntervalCount& c : r.list.intervals) {
    std::printf("%5d %12.5g %12.5g %10.5g %10.4g %10lld %15.6g %15.6g\n", c.interval.index,
                c.interval.d_begin * 1e3, c.interval.d_end * 1e3, c.interval.d * 1e3,
                c.interval.mass_fraction * 100.0, static_cast<long long>(c.count), c.mass_asked,
                c.mass_realised);
  }
  const double finest = r.list.intervals.back().particle_mass;
  std::printf(
      "Total: %lld particles; realised %.6g kg of %.6g kg (left over %.3g kg, "
      "%.3g of one finest particle)\n",
      static_cast<long long>(r.list.total_count), r.list.realised_mass, r.list.solid_mass,
      r.list.unrealised_mass, r.list.unrealised_mass / finest);
}

}  // namespace

int runGsdCommand(const Args& args) {
  const Arguments a(args, {"gsd", {}, {"--json"}, 1});
  const LoadedScene loaded = loadSceneArgument(a.positionals());
  const GsdReport report = makeGsdReport(loaded.scene.gsd, loaded.scene.specimen);
  if (a.flag("--json")) {
    std::cout << gsdReportToJson(report).dump(2) << "\n";
  } else {
    printTable(loaded, report);
  }
  for (const std::string& warning : report.warnings)
    std::fprintf(stderr, "gsd: warning: %s\n", warning.c_str());
  return 0;
}

}  // namespace soilfabric::cli
