// DEM throughput on a dense polydisperse oedometer-like scene: a complete packing of a
// study preset in its box with six walls, the top wall pressing down slowly.
// Usage: bench_dem PRESET.json PARTICLES STEPS   (threads from OMP_NUM_THREADS)
// Prints one Markdown row: particles, threads, steps, particle-steps per second,
// contacts at the end, peak RSS.

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "dem/container_walls.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step.hpp"
#include "gsd/gsd_report.hpp"
#include "harness.hpp"
#include "packing/packing_report.hpp"
#include "scene/scene_reader.hpp"

using namespace soilfabric;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_dem PRESET.json PARTICLES STEPS\n");
    return 2;
  }
  Scene scene = bench::sceneWithParticles(argv[1], std::atof(argv[2]));
  const long steps = std::atol(argv[3]);
  const GsdReport gsd = makeGsdReport(scene.gsd, scene.specimen);
  PackingOptions options;
  options.arrangement = Arrangement::Discrete;
  const PackingResult packed = packSpecimen(gsd.list, scene.specimen.container, 2650.0, options);
  const Container box = specimenContainer(packed, scene.specimen.container);

  std::vector<dem::Wall> walls = dem::containerWalls(box);
  walls.back().velocity = Vec3(0, 0, -0.01);  // the top wall as a slow piston
  dem::SimulationSettings settings;
  settings.particle = dem::particleContact(scene.contact);
  settings.wall = dem::wallContact(scene.contact);
  settings.dt = dem::chooseTimeStep(packed.particles, scene.time, dem::stiffest(scene.contact)).dt;
  dem::Simulation sim(packed.particles, walls, settings);
  sim.step(100);  // warm-up: first contacts and list
  const bench::Timing t = bench::measure([&] { sim.step(steps); }, 0, 1);
  const double rate =
      static_cast<double>(packed.particles.size()) * static_cast<double>(steps) / t.median_s;
  std::printf("| %zu | %d | %ld | %.3g | %zu | %.0f |\n", packed.particles.size(),
              omp_get_max_threads(), steps, rate, sim.contacts().size(), bench::peakMemoryMiB());
  return 0;
}
