// Off-screen rendering cost of a result file (docs/benchmarks.md, "rendering"): the first
// frame (context, shader compilation, array building), steady frames of the same scene from
// a moving camera, and live frames (new particle positions each time, as while a run is
// watched), at a given size through OSMesa, with the process's peak memory.
//
// usage: bench_render FILE.h5 [WIDTH HEIGHT [RUNS]]
//
// A file without contacts (a packed specimen) gets a stand-in contact network: every pair
// closer than 1e-6 of their radii sum (the packing's tangent spheres), with normal forces
// drawn from an exponential distribution of mean 1 N (the shape measured in granular
// packings, Radjai et al. 1996), and PF = particles with 4 or more such contacts. It has the
// size of a compacted specimen's network, which is what the drawing cost depends on.
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>

#include "cli/snapshots.hpp"
#include "fabric_scene.hpp"
#include "harness.hpp"
#include "io/result_file.hpp"
#include "io/result_frame.hpp"
#include "offscreen/offscreen_renderer.hpp"

using namespace soilfabric;

namespace {

// The stand-in contact network described above, through a uniform grid of cells one
// largest diameter wide.
void addTouchingContacts(Frame& frame) {
  const ParticleSet& p = frame.particles;
  const double cell = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> grid;
  auto key = [cell](const Vec3& x, int dx, int dy, int dz) {
    const auto c = [cell](double v, int d) {
      return static_cast<std::int64_t>(std::floor(v / cell)) + d;
    };
    return (c(x.x(), dx) * 100003 + c(x.y(), dy)) * 100003 + c(x.z(), dz);
  };
  for (std::size_t i = 0; i < p.size(); ++i)
    grid[key(p.position[i], 0, 0, 0)].push_back(static_cast<std::int32_t>(i));
  std::mt19937_64 random(7);
  std::exponential_distribution<double> force(1.0);
  std::vector<int> count(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(p.position[i], dx, dy, dz));
          if (it == grid.end()) continue;
          for (std::int32_t j : it->second) {
            if (j <= static_cast<std::int32_t>(i)) continue;
            const double gap = (p.position[i] - p.position[static_cast<std::size_t>(j)]).norm() -
                               p.radius[i] - p.radius[static_cast<std::size_t>(j)];
            if (gap > 1e-6 * (p.radius[i] + p.radius[static_cast<std::size_t>(j)])) continue;
            frame.contacts.push_back({static_cast<std::int32_t>(i), j, force(random), 0.0, 0.0});
            ++count[i];
            ++count[static_cast<std::size_t>(j)];
          }
        }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    frame.particles.fabric[i] =
        count[i] >= 4 ? FabricClass::PrimaryFabric : FabricClass::LooseParticle;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_render STATE.h5 [WIDTH HEIGHT [RUNS]]\n");
    return 2;
  }
  const int width = argc > 3 ? std::stoi(argv[2]) : 1600;
  const int height = argc > 3 ? std::stoi(argv[3]) : 1200;
  const int runs = argc > 4 ? std::stoi(argv[4]) : 5;

  auto start = std::chrono::steady_clock::now();
  auto loaded = std::make_shared<Frame>(frameFromResult(readResultFile(argv[1])));
  const double load_s = secondsSince(start);
  if (loaded->contacts.empty()) {
    addTouchingContacts(*loaded);
    std::printf("no contacts in the file: stand-in network of %zu touching pairs\n",
                loaded->contacts.size());
  }
  std::shared_ptr<const Frame> frame = loaded;
  const render::RenderOptions options = cli::defaultRenderOptions(*frame);
  const double memory_loaded = bench::peakMemoryMiB();

  start = std::chrono::steady_clock::now();
  render::OffscreenRenderer renderer(width, height);
  const double context_s = secondsSince(start);
  render::FabricScene scene;
  scene.addTo(renderer.window());
  scene.show(frame, options);
  const double build_s = secondsSince(start);
  renderer.render();
  const double first_s = secondsSince(start);
  const double memory_first = bench::peakMemoryMiB();

  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  const bench::Timing steady = bench::measure(
      [&] {
        camera->Azimuth(3.0);
        renderer.render();
      },
      1, runs);
  const double memory_steady = bench::peakMemoryMiB();

  // Live frames: every particle moved, so particle and chain arrays are rebuilt each time.
  std::vector<std::shared_ptr<const Frame>> moved;
  for (int i = 0; i < runs + 1; ++i) {
    auto next = std::make_shared<Frame>(*frame);
    for (Vec3& x : next->particles.position) x.z() -= 1e-7 * (i + 1);
    moved.push_back(next);
  }
  int next_frame = 0;
  const bench::Timing live = bench::measure(
      [&] {
        scene.show(moved[static_cast<std::size_t>(next_frame++)], options);
        renderer.render();
      },
      1, runs);

  const auto shown = scene.shown();
  std::printf("particles %zu, contacts %zu, drawn: %zu spheres, %zu chains (fn > %.3g N)\n",
              frame->particles.size(), frame->contacts.size(), shown.particles, shown.chains,
              shown.chain_threshold);
  std::printf("%d x %d px, %s colouring\n", width, height,
              render::colouringName(options.colouring));
  std::printf("load %.3f s; first frame %.3f s (OSMesa context %.3f s, scene arrays %.3f s)\n",
              load_s, first_s, context_s, build_s - context_s);
  std::printf("steady frame (camera moved): median %.0f ms (min %.0f, max %.0f)\n",
              1e3 * steady.median_s, 1e3 * steady.min_s, 1e3 * steady.max_s);
  std::printf("live frame (new positions): median %.0f ms (min %.0f, max %.0f)\n",
              1e3 * live.median_s, 1e3 * live.min_s, 1e3 * live.max_s);
  std::printf(
      "peak RSS: %.0f MiB loaded, %.0f MiB after the first frame, %.0f MiB after steady frames, "
      "%.0f MiB with the %d moved frame copies of the live test\n",
      memory_loaded, memory_first, memory_steady, bench::peakMemoryMiB(), runs + 1);
  return 0;
}
