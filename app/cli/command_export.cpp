#include <cstdio>
#include <filesystem>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/scene_source.hpp"
#include "cli/stages.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "io/csv_export.hpp"
#include "io/lammps_deck.hpp"
#include "io/result_file.hpp"
#include "scene/scene_reader.hpp"

namespace soilfabric::cli {

int runExportCommand(const Args& args) {
  const Arguments a(args, {"export", {"--in", "--lammps", "--csv"}, {}, 1});
  const std::string in = a.required("--in");
  const auto lammps_dir = a.value("--lammps");
  const auto csv_dir = a.value("--csv");
  if (!lammps_dir && !csv_dir) {
    throw InputError::field("export", "no output", "needs --lammps DIR and/or --csv DIR");
  }
  const ResultFile file = readResultFile(in);
  if (csv_dir) {
    ensureDirectory(*csv_dir);
    const std::filesystem::path dir(*csv_dir);
    writeParticlesCsv((dir / "particles.csv").string(), file.particles);
    if (!file.contacts.empty()) writeContactsCsv((dir / "contacts.csv").string(), file.contacts);
    if (!file.time_series.time.empty())
      writeTimeSeriesCsv((dir / "time_series.csv").string(), file.time_series);
    std::printf("CSV tables of %s in %s\n", in.c_str(), csv_dir->c_str());
  }
  if (lammps_dir) {
    if (file.particles.empty()) {
      throw InputError::field("--in", in, "must be a packed specimen (it holds no particles)");
    }
    // Without a SCENE, the scene the specimen was packed with.
    const Scene scene = a.positionals().empty() ? parseScene(file.scene_json, in + " (scene_json)")
                                                : loadSceneArgument(a.positionals()).scene;
    const LammpsExport e = exportLammps(file, scene, *lammps_dir);
    std::printf("LAMMPS deck in %s: %zu grains, dt = %s s, at most %lld steps\n",
                lammps_dir->c_str(), e.particles, formatShort(e.dt).c_str(),
                static_cast<long long>(e.steps));
    std::printf("  run it:  cd %s && lmp -in %s   (or mpirun -np N lmp -in %s)\n",
                lammps_dir->c_str(), kLammpsDeckFile, kLammpsDeckFile);
    std::printf("  then:    soilfabric-cli import --lammps %s --out STATE.h5\n",
                lammps_dir->c_str());
    for (const std::string& d : e.differences) std::printf("  differs: %s\n", d.c_str());
  }
  return 0;
}

}  // namespace soilfabric::cli
