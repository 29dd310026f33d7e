#pragma once
// A small benchmark harness: warm-up runs, then the median and spread of timed runs, and
// the process's peak resident memory. Figures go to docs/benchmarks.md with the command.

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

#include "gsd/gsd_report.hpp"
#include "scene/scene_reader.hpp"

namespace soilfabric::bench {

/// A bench's main: `body(argc, argv)`, with a bad argument or input (a missing scene, a
/// corrupt file) reported on stderr with exit status 2, as the CLI does, instead of
/// ending in std::terminate.
inline int guardedMain(int (*body)(int, char**), const char* name, int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 2;
  }
}

/// The scene at `path` with its container scaled (same shape) so that its particle list
/// has about `particles` particles.
inline Scene sceneWithParticles(const std::string& path, double particles) {
  Scene scene = loadScene(path);
  const double count =
      static_cast<double>(makeGsdReport(scene.gsd, scene.specimen).list.total_count);
  const double scale = std::cbrt(particles / count);
  const Vec3 extent = scene.specimen.container.extent() * scale;
  scene.specimen.container = scene.specimen.container.shape() == Container::Shape::Box
                                 ? Container::box(extent)
                                 : Container::cylinder(extent.x(), extent.z());
  return scene;
}

struct Timing {
  double median_s = 0.0;
  double min_s = 0.0;
  double max_s = 0.0;
};

/// Runs `work` `warmup` times untimed, then `runs` times timed.
inline Timing measure(const std::function<void()>& work, int warmup = 1, int runs = 5) {
  for (int i = 0; i < warmup; ++i) work();
  std::vector<double> seconds;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return {seconds[seconds.size() / 2], seconds.front(), seconds.back()};
}

/// Peak resident set size of this process so far (MiB).
inline double peakMemoryMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace soilfabric::bench
