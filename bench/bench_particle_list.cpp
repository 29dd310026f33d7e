// Stage 1 cost: grading curve -> intervals -> integer counts -> per-particle radii, for
// specimens from 77k to 10M particles of the widest study preset (WG, Cu 3.5).
// Usage: bench_particle_list [SOURCE_DIR]

#include <cmath>
#include <cstdio>
#include <string>

#include "gsd/gsd_report.hpp"
#include "harness.hpp"
#include "scene/scene_reader.hpp"

using namespace soilfabric;

namespace {
int run(int argc, char** argv) {
  const std::string source = argc > 1 ? argv[1] : SOILFABRIC_SOURCE_DIR;
  Scene scene = loadScene(source + "/resources/scenes/wg-cu3.5.json");
  const double base_edge = scene.specimen.container.extent().x();
  const GsdReport base = makeGsdReport(scene.gsd, scene.specimen);
  std::printf(
      "| particles | stage 1 median (ms) | min-max (ms) | radii array (ms) | peak RSS (MiB) |\n");
  std::printf("|---|---|---|---|---|\n");
  for (double target : {77e3, 1e6, 10e6}) {
    const double edge = base_edge * std::cbrt(target / static_cast<double>(base.list.total_count));
    scene.specimen.container = Container::box(Vec3(edge, edge, edge));
    GsdReport report = makeGsdReport(scene.gsd, scene.specimen);
    const bench::Timing t =
        bench::measure([&] { report = makeGsdReport(scene.gsd, scene.specimen); });
    std::size_t n = 0;
    const bench::Timing radii = bench::measure([&] { n = report.list.radii().size(); }, 1, 3);
    std::printf("| %lld | %.3f | %.3f-%.3f | %.1f | %.0f |\n", static_cast<long long>(n),
                t.median_s * 1e3, t.min_s * 1e3, t.max_s * 1e3, radii.median_s * 1e3,
                bench::peakMemoryMiB());
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return bench::guardedMain(run, "bench_particle_list", argc, argv);
}
