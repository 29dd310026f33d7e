#include "cli/stages.hpp"

#include <filesystem>

#include "cli/progress.hpp"
#include "common/error.hpp"
#include "io/csv_export.hpp"
#include "io/packing_json.hpp"
#include "io/result_file.hpp"
#include "scene/scene_writer.hpp"

namespace soilfabric::cli {

void ensureDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create directory " + dir + ": " + ec.message());
}

PackedSpecimen packScene(const LoadedScene& loaded) {
  const Scene& scene = loaded.scene;
  PackedSpecimen out{dumpScene(scene), makeGsdReport(scene.gsd, scene.specimen), {}, {}};
  PackingOptions options;
  options.arrangement = scene.specimen.arrangement;
  options.fill = scene.specimen.fill;
  options.seed = scene.specimen.seed;
  Progress progress("pack");
  options.progress = [&progress](double fraction, std::int64_t placed) {
    progress.update(fraction, std::to_string(placed) + " placed");
  };
  out.packing =
      packSpecimen(out.gsd.list, scene.specimen.container, scene.specimen.density, options);
  out.report =
      makePackingReport(out.packing, scene.specimen.container, scene.specimen.porosity, options);
  progress.finish(std::to_string(out.report.placed) + " of " + std::to_string(out.report.asked) +
                  " particles placed");
  for (const std::string& reason : out.report.unplaced_reasons) {
    std::fprintf(stderr, "pack: %s\n", reason.c_str());
  }
  for (const std::string& warning : out.report.warnings) {
    std::fprintf(stderr, "pack: warning: %s\n", warning.c_str());
  }
  return out;
}

void writeSpecimen(const PackedSpecimen& specimen, const std::string& path,
                   const std::optional<std::string>& csv_dir) {
  ResultFile file;
  file.stage = "packing";
  file.scene_json = specimen.scene_json;
  file.gsd = specimen.gsd;
  file.particles = specimen.packing.particles;
  file.packing_report_json = packingReportToJson(specimen.report).dump();
  writeResultFile(path, file);
  if (csv_dir) {
    ensureDirectory(*csv_dir);
    const std::filesystem::path dir(*csv_dir);
    writeParticlesCsv((dir / "particles.csv").string(), file.particles);
    writeIntervalsCsv((dir / "intervals.csv").string(), specimen.gsd.list);
  }
}

void printPackingSummary(const PackingReport& r, std::FILE* to) {
  const PackingMeasures& m = r.measures;
  std::fprintf(to, "Packing: %s, fill %s, seed %llu\n", arrangementName(r.arrangement),
               fillName(r.fill), static_cast<unsigned long long>(r.seed));
  std::fprintf(to, "Placed: %lld of %lld particles (%.2f %% by number, %.2f %% by mass)\n",
               static_cast<long long>(r.placed), static_cast<long long>(r.asked),
               100.0 * r.placedFractionNumber(), 100.0 * r.placedFractionMass());
  std::fprintf(to, "Specimen height: %.4g mm (container %.4g mm)\n", r.specimen_height * 1e3,
               r.container_height * 1e3);
  std::fprintf(to, "Porosity: %.4f overall (target %.4g); core %.4f, shell %.4f, wall layer %.4f\n",
               m.porosity, r.target_porosity, m.core_porosity, m.shell_porosity,
               m.wall_layer_porosity);
  std::fprintf(to, "Profile (centre -> wall):");
  for (const PorosityShell& s : m.profile) std::fprintf(to, " %.3f", s.porosity);
  std::fprintf(to, "\nWorst overlap: %.3g m (%.3g of the smaller radius)\n", m.worst_overlap,
               m.worst_overlap_relative);
  std::fprintf(to,
               "Arrangement: mean |ln(di/dj)| over %lld touching pairs %.4f; "
               "corr(size, distance from centre) %.4f; mean contacts %.3f\n",
               static_cast<long long>(m.touching_pairs), m.mean_abs_log_size_ratio,
               m.size_distance_correlation, m.mean_coordination);
  std::fprintf(to, "%5s %10s %10s %10s %8s\n", "index", "d[mm]", "asked", "placed", "placed%");
  for (const IntervalPlacement& p : r.intervals) {
    std::fprintf(
        to, "%5d %10.4g %10lld %10lld %8.2f\n", p.index, p.d * 1e3, static_cast<long long>(p.asked),
        static_cast<long long>(p.placed),
        p.asked > 0 ? 100.0 * static_cast<double>(p.placed) / static_cast<double>(p.asked) : 100.0);
  }
}

}  // namespace soilfabric::cli
