// Off-screen rendering cost of a result file (docs/benchmarks.md, "rendering"): the first
// frame (context, shader compilation, array building), steady frames of the same scene from
// a moving camera, and live frames (new particle positions each time, as while a run is
// watched), at a given size through OSMesa, with the process's peak memory.
//
// usage: bench_render FILE.h5 [WIDTH HEIGHT [RUNS [--levels [PNG]]]]
//
// --levels: instead, a table of frame time against level of detail (which chains, which
// particles, a slab), with what each level leaves out: the share of the particles and of
// the total contact normal force that is not drawn; PNG gets the chart of the two.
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
#include <tuple>
#include <unordered_map>

#include "cli/snapshots.hpp"
#include "fabric_scene.hpp"
#include "harness.hpp"
#include "image.hpp"
#include "io/result_file.hpp"
#include "io/result_frame.hpp"
#include "offscreen/chart_image.hpp"
#include "offscreen/offscreen_renderer.hpp"
#include "scene_content.hpp"
#include "stand_in_contacts.hpp"

using namespace soilfabric;

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Frames of an unchanged scene from a camera turning 3 degrees each time.
bench::Timing steadyFrames(render::FabricScene& scene, render::OffscreenRenderer& renderer,
                           int runs) {
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  return bench::measure(
      [&] {
        camera->Azimuth(3.0);
        renderer.render();
      },
      1, runs);
}

// One level of detail: the options changed from the defaults.
struct Level {
  const char* name;
  void (*apply)(render::RenderOptions&, const Frame&);
};

const Level kLevels[] = {
    {"every chain (fn > 0), LP faded",
     [](render::RenderOptions& o, const Frame&) { o.chain_threshold.value = 0.0; }},
    {"chains > 0.5 x mean, LP faded",
     [](render::RenderOptions& o, const Frame&) { o.chain_threshold.value = 0.5; }},
    {"chains > mean, LP faded (default)", [](render::RenderOptions&, const Frame&) {}},
    {"chains > 2 x mean, LP faded",
     [](render::RenderOptions& o, const Frame&) { o.chain_threshold.value = 2.0; }},
    {"chains > mean, LP hidden",
     [](render::RenderOptions& o, const Frame&) { o.loose = render::LooseDisplay::Hide; }},
    {"chains > mean, spheres shrunk away (scale 1e-6)",
     [](render::RenderOptions& o, const Frame&) { o.particle_scale = 1e-6; }},
    {"chains > mean, front slab of 1/4 (the run's chains.png)",
     [](render::RenderOptions& o, const Frame& f) {
       o.camera.preset = render::CameraPreset::Front;
       o.clip.mode = render::ClipSettings::Mode::Slab;
       o.clip.axis = 1;
       o.clip.position = render::frameBounds(f).centre()[1];
       o.clip.width = cli::defaultSlabWidth(f, 1);
     }},
};

// Frame time and what is left out, for every level.
void levelsTable(const std::shared_ptr<const Frame>& frame, int width, int height, int runs,
                 const std::string& png) {
  render::ChartSeries front;
  front.name = "chain threshold 0, 0.5, 1, 2 x the mean force (every grain drawn)";
  front.colour = render::seriesColour(0);
  double total_fn = 0.0;
  for (const ContactRow& c : frame->contacts) total_fn += c.b >= 0 ? std::max(c.fn, 0.0) : 0.0;
  std::printf(
      "| level | spheres drawn | chains drawn | particles not drawn | normal force not "
      "drawn | steady frame (ms) | live frame (ms) |\n|---|---|---|---|---|---|---|\n");
  for (const Level& level : kLevels) {
    render::OffscreenRenderer renderer(width, height);  // a fresh picture per level
    render::RenderOptions options = cli::defaultRenderOptions(*frame);
    level.apply(options, *frame);
    render::FabricScene scene;
    scene.addTo(renderer.window());
    scene.show(frame, options);
    renderer.render();
    const bench::Timing steady = steadyFrames(scene, renderer, runs);
    const bench::Timing live = bench::measure(
        [&] {
          scene.show(std::make_shared<Frame>(*frame), options);
          renderer.render();
        },
        1, runs);
    const auto shown = scene.shown();
    double drawn_fn = 0.0;
    for (const ContactRow& c : frame->contacts) {
      if (c.b >= 0 && c.fn > shown.chain_threshold) drawn_fn += c.fn;
    }
    if (options.clip.mode != render::ClipSettings::Mode::None) drawn_fn = -1.0;  // not counted
    const double hidden_particles =
        options.particle_scale && *options.particle_scale < 1e-3
            ? 1.0
            : 1.0 - static_cast<double>(shown.particles) / frame->particles.size();
    std::printf(
        "| %s | %zu | %zu | %.0f %% | %s | %.0f | %.0f |\n", level.name, shown.particles,
        shown.chains, 100.0 * hidden_particles,
        drawn_fn < 0
            ? "(slab)"
            : (std::to_string(std::lround(100.0 * (1.0 - drawn_fn / total_fn))) + " %").c_str(),
        1e3 * steady.median_s, 1e3 * live.median_s);
    if (drawn_fn >= 0 && hidden_particles == 0.0) {  // the chain-threshold levels
      front.x.push_back(1e3 * steady.median_s);
      front.y.push_back(100.0 * (1.0 - drawn_fn / total_fn));
    }
  }
  if (png.empty()) return;
  render::Chart chart;
  chart.title =
      "Frame time against level of detail (" + std::to_string(frame->particles.size()) + " grains)";
  chart.x_label = "steady frame time (ms)";
  chart.y_label = "share of the normal force not drawn (%)";
  std::vector<std::pair<double, double>> points;  // drawn in order of frame time
  for (std::size_t k = 0; k < front.x.size(); ++k) points.emplace_back(front.x[k], front.y[k]);
  std::sort(points.begin(), points.end());
  for (std::size_t k = 0; k < points.size(); ++k) std::tie(front.x[k], front.y[k]) = points[k];
  chart.series.push_back(front);
  render::writePng(png, render::renderChart(chart, 900, 600));
  std::printf("wrote %s\n", png.c_str());
}

int run(int argc, char** argv) {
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
  if (argc > 5 && std::string(argv[5]) == "--levels") {
    levelsTable(frame, width, height, runs, argc > 6 ? argv[6] : "");
    return 0;
  }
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

  const bench::Timing steady = steadyFrames(scene, renderer, runs);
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
}  // namespace

int main(int argc, char** argv) { return bench::guardedMain(run, "bench_render", argc, argv); }
