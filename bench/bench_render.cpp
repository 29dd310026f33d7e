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
#include "stand_in_contacts.hpp"

using namespace soilfabric;

namespace {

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
    bench::addTouchingContacts(*loaded);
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
