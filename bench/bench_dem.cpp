// DEM throughput on a dense polydisperse oedometer-like scene: a complete packing of a
// study preset in its box with six walls, the top wall pressing down slowly.
// Usage: bench_dem PRESET.json PARTICLES STEPS [CONTACT [generic]]   (threads from OMP_NUM_THREADS)
// CONTACT: "scene" (default: the preset's law), "no-rolling" (beta 0), "frictionless"
// (mu 0, beta 0) or "elastic" (mu 0, beta 0, no damping); "generic" runs the force loop
// that computes every feature, to measure what the specialised loops save. Radii are
// grown by 0.5 % so that the packing's tangent pairs all touch: a dense network like a
// compacted specimen's, where the per-contact arithmetic is what costs.
// Prints one Markdown row: particles, threads, steps, contact law, loop, particle-steps per
// second, contacts at the end, peak RSS (MiB), simulation arrays per particle (bytes).

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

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
    std::fprintf(stderr, "usage: bench_dem PRESET.json PARTICLES STEPS [CONTACT [generic]]\n");
    return 2;
  }
  const std::string contact = argc > 4 ? argv[4] : "scene";
  const bool generic = argc > 5 && std::string(argv[5]) == "generic";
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
  for (dem::ContactParameters* p : {&settings.particle, &settings.wall}) {
    if (contact != "scene") p->beta = 0.0;
    if (contact == "frictionless" || contact == "elastic") p->mu = 0.0;
    if (contact == "elastic") p->gn = p->gt = 0.0, p->restitution.reset();
  }
  settings.specialise = !generic;
  ParticleSet dense = packed.particles;
  for (double& r : dense.radius) r *= 1.005;
  dem::Simulation sim(dense, walls, settings);
  sim.step(100);  // warm-up: first contacts and list
  const bench::Timing t = bench::measure([&] { sim.step(steps); }, 0, 1);
  const double rate =
      static_cast<double>(packed.particles.size()) * static_cast<double>(steps) / t.median_s;
  std::printf(
      "| %zu | %d | %ld | %s | %s | %.3g | %zu | %.0f | %.0f |\n", packed.particles.size(),
      omp_get_max_threads(), steps, contact.c_str(), generic ? "generic" : "specialised", rate,
      sim.contacts().size(), bench::peakMemoryMiB(),
      static_cast<double>(sim.memoryBytes()) / static_cast<double>(packed.particles.size()));
  return 0;
}
