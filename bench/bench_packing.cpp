// Packing cost and quality for one configuration per process (so peak memory is its own).
// Usage: bench_packing PRESET.json PARTICLES layer-wise|discrete complete|original [RUNS]
// Prints one Markdown row: particles, time (median of RUNS), peak RSS, placed fraction,
// porosity, core/shell/wall porosity, specimen height over container height.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gsd/gsd_report.hpp"
#include "harness.hpp"
#include "packing/packing_report.hpp"
#include "scene/scene_reader.hpp"

using namespace soilfabric;

namespace {
int run(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: bench_packing PRESET.json PARTICLES ARRANGEMENT FILL [RUNS]\n");
    return 2;
  }
  Scene scene = bench::sceneWithParticles(argv[1], std::atof(argv[2]));
  PackingOptions options;
  options.arrangement =
      std::string(argv[3]) == "discrete" ? Arrangement::Discrete : Arrangement::LayerWise;
  options.fill = std::string(argv[4]) == "original" ? PackingFill::Original : PackingFill::Complete;
  // The placement alone, as grown: the densification of a too-tall column is a DEM run,
  // measured on its own (docs/benchmarks.md).
  options.densify = false;
  const int runs = argc > 5 ? std::atoi(argv[5]) : 1;

  const GsdReport gsd = makeGsdReport(scene.gsd, scene.specimen);

  PackingResult result;
  const bench::Timing t = bench::measure(
      [&] {
        result = packSpecimen(gsd.list, scene.specimen.container, scene.specimen.density, options);
      },
      runs > 1 ? 1 : 0, runs);
  const double rss = bench::peakMemoryMiB();
  const PackingReport r =
      makePackingReport(result, scene.specimen.container, scene.specimen.porosity, options);
  const PackingMeasures& m = r.measures;
  const auto region = [](const std::optional<double>& p) {
    char text[16] = "-";  // the wall layer covers the region
    if (p) std::snprintf(text, sizeof text, "%.3f", *p);
    return std::string(text);
  };
  std::printf("| %lld | %s | %s | %.3f | %.0f | %.1f | %.1f | %.4f | %s / %s / %s | %.3f |\n",
              static_cast<long long>(gsd.list.total_count), argv[3], argv[4], t.median_s, rss,
              100.0 * r.placedFractionNumber(), 100.0 * r.placedFractionMass(), m.porosity,
              region(m.core_porosity).c_str(), region(m.shell_porosity).c_str(),
              region(m.wall_layer_porosity).c_str(), r.specimen_height / r.container_height);
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return bench::guardedMain(run, "bench_packing", argc, argv); }
