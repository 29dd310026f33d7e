// DEM throughput on a dense polydisperse oedometer-like scene: a complete packing of a
// study preset in its box with six walls, the top wall pressing down slowly.
// Usage: bench_dem PRESET.json PARTICLES STEPS [CONTACT [generic]] [--lammps DIR] [--skin F]
//        [--scalar-pairs]   (threads from OMP_NUM_THREADS)
// CONTACT: "scene" (default: the preset's law), "no-rolling" (beta 0), "frictionless"
// (mu 0, beta 0) or "elastic" (mu 0, beta 0, no damping); "generic" runs the force loop
// that computes every feature, to measure what the specialised loops save; --scalar-pairs
// keeps the pair law scalar where the processor has AVX-512 (pair_kernel.hpp). Radii are
// grown by 0.5 % so that the packing's tangent pairs all touch: a dense network like a
// compacted specimen's, where the per-contact arithmetic is what costs.
// Prints one Markdown row: particles, threads, steps, contact law, loop, particle-steps per
// second, contacts at the end, peak RSS (MiB), simulation arrays per particle (bytes).
// Also prints, on stderr, a digest of the final positions and velocities, so that two builds
// timed against each other can be seen to compute the same bits.
// --skin F sets the Verlet skin as a fraction of the smallest radius (default 0.2).
// --lammps DIR also writes DIR/bench.data and DIR/in.bench: the same particles, walls,
// contact law (pair and fix wall/gran hooke/history), time step, skin and piston, for
// LAMMPS to run the same steps (bench/run_lammps_compare.sh runs both side by side).

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "common/number_format.hpp"
#include "dem/container_walls.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step.hpp"
#include "gsd/gsd_report.hpp"
#include "harness.hpp"
#include "io/atomic_file.hpp"
#include "io/lammps_deck.hpp"
#include "io/result_file.hpp"
#include "packing/packing_report.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_writer.hpp"

using namespace soilfabric;

namespace {

std::string num(double v) { return formatRoundTrip(v); }

// The benchmark for LAMMPS: the same particles, six walls (the top one moving down at
// 1 cm/s), law, step and skin; 100 warm-up steps, then `steps` timed by LAMMPS's loop.
void writeLammpsBench(const std::string& dir, const ParticleSet& p, const Container& box,
                      const dem::SimulationSettings& s, long steps) {
  if (s.particle.beta > 0.0 || s.particle.restitution) {
    std::fprintf(stderr,
                 "bench_dem: --lammps needs CONTACT no-rolling, frictionless or elastic "
                 "(gran/hooke/history has no rolling resistance) and gn, not restitution\n");
    std::exit(2);
  }
  const Vec3 lo = -0.5 * box.extent(), hi = 0.5 * box.extent();
  double r_min = 1e300, r_max = 0.0;
  int types = 1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    r_min = std::min(r_min, p.radius[i]);
    r_max = std::max(r_max, p.radius[i]);
    types = std::max(types, p.interval[i] + 1);
  }
  const Vec3 margin = Vec3::Constant(2.0 * r_max);
  writeTextFileAtomically(dir + "/bench.data",
                          lammpsDataFile(p, lo - margin, hi + margin, types, std::nullopt));
  const auto law = [](const dem::ContactParameters& c) { return lammpsHookeLaw(c, c.gn); };
  std::string d = "# bench_dem's scene for LAMMPS (SI): run with lmp -in in.bench\n" +
                  lammpsRunHead("bench.data", s.skin_fraction * r_min, s.particle, s.dt);
  d += "fix walls_x all wall/gran " + law(s.wall) + " xplane " + num(lo.x()) + " " + num(hi.x()) +
       "\n";
  d += "fix walls_y all wall/gran " + law(s.wall) + " yplane " + num(lo.y()) + " " + num(hi.y()) +
       "\n";
  d += "fix base all wall/gran " + law(s.wall) + " zplane " + num(lo.z()) + " NULL\n";
  d += "variable piston_shift equal -0.01*time\n";
  d += "region piston plane 0 0 " + num(hi.z()) +
       " 0 0 -1 side in move NULL NULL v_piston_shift units box\n";
  d += "fix piston all wall/gran/region " + law(s.wall) + " region piston\n";
  d += "fix integrate all nve/sphere\nthermo 1000000\nrun 100\nrun " + std::to_string(steps) + "\n";
  writeTextFileAtomically(dir + "/in.bench", d);
}

}  // namespace

// The packed (and densified) specimen and its box. Packing 10k grains takes about a
// minute, so with SOILFABRIC_BENCH_CACHE=DIR the specimen is kept there and reused.
std::pair<ParticleSet, Container> denseSpecimen(const Scene& scene, const std::string& preset,
                                                const std::string& count) {
  const char* cache = std::getenv("SOILFABRIC_BENCH_CACHE");
  const std::string path = cache != nullptr ? std::string(cache) + "/bench_dem-" +
                                                  std::filesystem::path(preset).stem().string() +
                                                  "-" + count + ".h5"
                                            : std::string();
  if (!path.empty() && std::filesystem::exists(path)) {
    const ResultFile file = readResultFile(path);
    return {file.particles, parseScene(file.scene_json, path).specimen.container};
  }
  const GsdReport gsd = makeGsdReport(scene.gsd, scene.specimen);
  PackingOptions options;
  options.arrangement = Arrangement::Discrete;
  const PackingResult packed = packSpecimen(gsd.list, scene.specimen.container, 2650.0, options);
  const Container box = specimenContainer(packed, scene.specimen.container);
  if (!path.empty()) {
    Scene kept = scene;
    kept.specimen.container = box;
    ResultFile file;
    file.stage = "packing";
    file.scene_json = dumpScene(kept);
    file.particles = packed.particles;
    writeResultFile(path, file);
  }
  return {packed.particles, box};
}

namespace {
int run(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: bench_dem PRESET.json PARTICLES STEPS [CONTACT [generic]] "
                 "[--lammps DIR] [--skin F] [--scalar-pairs]\n");
    return 2;
  }
  std::string lammps_dir;
  std::optional<double> skin;
  bool scalar_pairs = false;
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) != "--scalar-pairs") continue;
    scalar_pairs = true;
    for (int b = a; b + 1 < argc; ++b) argv[b] = argv[b + 1];
    --argc;
    break;
  }
  for (int a = 1; a + 1 < argc;) {
    const std::string flag = argv[a];
    if (flag != "--lammps" && flag != "--skin") {
      ++a;
      continue;
    }
    if (flag == "--lammps") lammps_dir = argv[a + 1];
    if (flag == "--skin") skin = std::atof(argv[a + 1]);
    for (int b = a; b + 2 < argc; ++b) argv[b] = argv[b + 2];
    argc -= 2;
  }
  const std::string contact = argc > 4 ? argv[4] : "scene";
  const bool generic = argc > 5 && std::string(argv[5]) == "generic";
  Scene scene = bench::sceneWithParticles(argv[1], std::atof(argv[2]));
  const long steps = std::atol(argv[3]);
  const auto [packed, box] = denseSpecimen(scene, argv[1], argv[2]);

  std::vector<dem::Wall> walls = dem::containerWalls(box);
  walls.back().velocity = Vec3(0, 0, -0.01);  // the top wall as a slow piston
  dem::SimulationSettings settings;
  settings.particle = dem::particleContact(scene.contact);
  settings.wall = dem::wallContact(scene.contact);
  settings.dt = dem::chooseTimeStep(packed, scene.time, dem::stiffest(scene.contact)).dt;
  for (dem::ContactParameters* p : {&settings.particle, &settings.wall}) {
    if (contact != "scene") p->beta = 0.0;
    if (contact == "frictionless" || contact == "elastic") p->mu = 0.0;
    if (contact == "elastic") p->gn = p->gt = 0.0, p->restitution.reset();
  }
  settings.specialise = !generic;
  settings.vector_pairs = !scalar_pairs;
  if (skin) settings.skin_fraction = *skin;
  ParticleSet dense = packed;
  for (double& r : dense.radius) r *= 1.005;
  if (!lammps_dir.empty()) writeLammpsBench(lammps_dir, dense, box, settings, steps);
  dem::Simulation sim(dense, walls, settings);
  sim.step(100);  // warm-up: first contacts and list
  const bench::Timing t = bench::measure([&] { sim.step(steps); }, 0, 1);
  const double rate = static_cast<double>(packed.size()) * static_cast<double>(steps) / t.median_s;
  std::printf("| %zu | %d | %ld | %s | %s | %.3g | %zu | %.0f | %.0f |\n", packed.size(),
              omp_get_max_threads(), steps, contact.c_str(), generic ? "generic" : "specialised",
              rate, sim.contacts().size(), bench::peakMemoryMiB(),
              static_cast<double>(sim.memoryBytes()) / static_cast<double>(packed.size()));
  const ParticleSet end = sim.state();
  std::uint64_t digest = 1469598103934665603ULL;  // FNV-1a over the bytes
  for (const std::vector<Vec3>* field : {&end.position, &end.velocity, &end.angular_velocity}) {
    for (const Vec3& v : *field) {
      for (int a = 0; a < 3; ++a) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v[a], sizeof bits);
        digest = (digest ^ bits) * 1099511628211ULL;
      }
    }
  }
  std::fprintf(stderr, "state digest %016llx\n", static_cast<unsigned long long>(digest));
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return bench::guardedMain(run, "bench_dem", argc, argv); }
