// Importing and analysing a large LAMMPS state (issue 9): a synthetic export directory
// of N grains on a simple cubic lattice in a box, each touching its +x, +y and +z
// neighbours (about 3N contacts), written in the exact format the exported deck makes
// LAMMPS write (17 significant digits, the six walls' contact columns), then
// `importLammps` and the fabric analysis, timed separately, with the peak RSS.
// Usage: bench_lammps_import N DIR   (DIR must exist and have room: about 850 bytes per grain)

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/fabric_report.hpp"
#include "common/number_format.hpp"
#include "harness.hpp"
#include "io/lammps_deck.hpp"
#include "io/lammps_import.hpp"
#include "io/result_file.hpp"
#include "scene/scene_writer.hpp"

using namespace soilfabric;

namespace {

constexpr double kRadius = 5e-4;                   // m
constexpr double kSpacing = 2.0 * kRadius - 1e-7;  // touching: 0.1 um overlap

void writeSynthetic(const std::string& dir, std::size_t side) {
  const std::size_t n = side * side * side;
  const double edge = static_cast<double>(side) * kSpacing + 2.0 * kRadius;
  Scene scene;
  scene.specimen.container = Container::box(Vec3::Constant(edge));
  ResultFile specimen;
  specimen.stage = "packing";
  specimen.scene_json = dumpScene(scene);
  specimen.gsd = makeGsdReport(scene.gsd, scene.specimen);
  specimen.particles.resize(n);
  const double lo = -0.5 * static_cast<double>(side - 1) * kSpacing;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t x = k % side, y = (k / side) % side, z = k / (side * side);
    specimen.particles.position[k] =
        Vec3(lo + kSpacing * static_cast<double>(x), lo + kSpacing * static_cast<double>(y),
             lo + kSpacing * static_cast<double>(z));
    specimen.particles.radius[k] = kRadius;
    specimen.particles.density[k] = 2650.0;
    specimen.particles.interval[k] = static_cast<std::int32_t>(k % 20);
  }
  const std::filesystem::path base(dir);
  writeResultFile((base / kLammpsSpecimenFile).string(), specimen);
  const double half = 0.5 * edge;
  const nlohmann::json manifest = {{"format", kLammpsManifestFormat},
                                   {"particles", n},
                                   {"marker_id", n + 1},
                                   {"dt", 1e-8},
                                   {"steps", 1000},
                                   {"cell_lo", {-half, -half, -half}},
                                   {"cell_hi", {half, half, half}},
                                   {"differences", nlohmann::json::array()},
                                   {"scene", nlohmann::json::parse(specimen.scene_json)}};
  std::FILE* m = std::fopen((base / kLammpsManifestFile).c_str(), "w");
  std::fputs(manifest.dump(2).c_str(), m);
  std::fclose(m);

  const auto header = [](std::FILE* f, const char* item, std::size_t rows, const char* cols) {
    std::fprintf(f,
                 "ITEM: TIMESTEP\n1000\nITEM: NUMBER OF %s\n%zu\nITEM: BOX BOUNDS ff ff ff\n"
                 "-1 1\n-1 1\n-1 1\nITEM: %s %s\n",
                 item, rows, std::string(item) == "ATOMS" ? "ATOMS" : "ENTRIES", cols);
  };
  std::FILE* a = std::fopen((base / kLammpsFinalAtomsFile).c_str(), "w");
  std::string cols = "id type radius mass x y z vx vy vz omegax omegay omegaz fx fy fz";
  for (int w = 0; w < 6; ++w)
    for (int c = 1; c <= 4; ++c) cols += " f_w" + std::to_string(w) + "[" + std::to_string(c) + "]";
  header(a, "ATOMS", n + 1, cols.c_str());
  const double mass = specimen.particles.mass(0);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = specimen.particles.position[k];
    const double jitter = 1e-9 * static_cast<double>(k % 97);  // 17 digits, as LAMMPS writes
    std::fprintf(a,
                 "%zu %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g "
                 "%.17g %.17g %.17g 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n",
                 k + 1, static_cast<int>(k % 20) + 1, kRadius, mass, x.x(), x.y(), x.z(), jitter,
                 -jitter, 2 * jitter, jitter, jitter, -jitter, 1e-3 + jitter, jitter, -jitter);
  }
  std::fprintf(a, "%zu 21 %.17g 1 0 0 %.17g", n + 1, kRadius, half);  // the piston marker
  for (int k = 0; k < 33; ++k) std::fputs(" 0", a);
  std::fputs("\n", a);
  std::fclose(a);
  std::FILE* c = std::fopen((base / kLammpsFinalContactsFile).c_str(), "w");
  const std::size_t pairs = 3 * side * side * (side - 1);
  header(c, "ENTRIES", pairs,
         "index c_pair_atoms[1] c_pair_atoms[2] c_pair_forces[1] "
         "c_pair_forces[2] c_pair_forces[3] c_pair_forces[4] "
         "c_pair_forces[5] c_pair_forces[6]");
  std::size_t row = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t x = k % side, y = (k / side) % side, z = k / (side * side);
    const std::size_t steps[3] = {1, side, side * side};
    const bool inside[3] = {x + 1 < side, y + 1 < side, z + 1 < side};
    for (int d = 0; d < 3; ++d) {
      if (!inside[d]) continue;
      const double fn = 2.0 + 1e-3 * static_cast<double>((k + static_cast<std::size_t>(d)) % 1000);
      std::fprintf(c, "%zu %zu %zu %.17g %.17g %.17g %.17g %.17g %.17g\n", ++row, k + 1,
                   k + steps[d] + 1, kSpacing, fn, 1e-3 * fn, -1e-3 * fn, 0.0, 1.4e-3 * fn);
    }
  }
  std::fclose(c);
  std::FILE* e = std::fopen((base / kLammpsEndFile).c_str(), "w");
  std::fprintf(e, "settled 1\nstage 0\nstep 1000\ntime 1e-05\npiston_z %.17g\npiston_vz 0\n", half);
  std::fclose(e);
}

int run(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_lammps_import N DIR\n");
    return 2;
  }
  const auto side = static_cast<std::size_t>(std::llround(std::cbrt(std::atof(argv[1]))));
  const std::string dir = argv[2];
  const auto t0 = std::chrono::steady_clock::now();
  writeSynthetic(dir, side);
  const auto t1 = std::chrono::steady_clock::now();
  ResultFile state = importLammps(dir);
  const auto t2 = std::chrono::steady_clock::now();
  const double import_rss = bench::peakMemoryMiB();
  const analysis::FabricReport report = analysis::makeFabricReport(state, {});
  const auto t3 = std::chrono::steady_clock::now();
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  std::uintmax_t bytes = 0;
  for (const char* f : {kLammpsFinalAtomsFile, kLammpsFinalContactsFile, kLammpsSpecimenFile})
    bytes += std::filesystem::file_size(std::filesystem::path(dir) / f);
  std::printf("| %zu | %zu | %.2f | %.1f | %.1f | %.0f | %.1f | %.0f | %.1f |\n",
              state.particles.size(), state.contacts.size(), static_cast<double>(bytes) / 1e9,
              seconds(t0, t1), seconds(t1, t2), import_rss, seconds(t2, t3), bench::peakMemoryMiB(),
              100.0 * report.fabric.pfFractionNumber());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return bench::guardedMain(run, "bench_lammps_import", argc, argv);
}
