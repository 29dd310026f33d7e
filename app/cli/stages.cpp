#include "cli/stages.hpp"

#include <chrono>
#include <filesystem>

#include "cli/progress.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_file.hpp"
#include "io/csv_export.hpp"
#include "io/fabric_report_json.hpp"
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
  Progress progress("pack");
  PackingOptions hooks;
  hooks.progress = [&progress](double fraction, std::int64_t placed) {
    progress.update(fraction, std::to_string(placed) + " placed");
  };
  hooks.densifying = [&progress](double fraction) {
    progress.update(fraction, "densifying the column");
  };
  PackedSpecimen out = pipeline::packScene(loaded.scene, hooks);
  progress.finish(std::to_string(out.report.placed) + " of " + std::to_string(out.report.asked) +
                  " particles placed");
  for (const std::string& reason : out.report.unplaced_reasons) {
    std::fprintf(stderr, "pack: %s\n", reason.c_str());
  }
  for (const std::string& warning : out.gsd.warnings) {
    std::fprintf(stderr, "gsd: warning: %s\n", warning.c_str());
  }
  for (const std::string& warning : out.report.warnings) {
    std::fprintf(stderr, "pack: warning: %s\n", warning.c_str());
  }
  return out;
}

void writeSpecimen(const PackedSpecimen& specimen, const std::string& path,
                   const std::optional<std::string>& csv_dir) {
  const ResultFile file = pipeline::specimenFile(specimen);
  writeResultFile(path, file);
  if (csv_dir) {
    ensureDirectory(*csv_dir);
    const std::filesystem::path dir(*csv_dir);
    writeParticlesCsv((dir / "particles.csv").string(), file.particles);
    writeIntervalsCsv((dir / "intervals.csv").string(), specimen.gsd.list);
  }
}

ResultFile compactSpecimen(const Scene& scene, const ResultFile& specimen) {
  return compactSpecimen(scene, specimen, CheckpointOptions{});
}

ResultFile compactSpecimen(const Scene& scene, const ResultFile& specimen,
                           const CheckpointOptions& checkpoints) {
  std::optional<CheckpointFile> resume;
  const std::string scene_json = dumpScene(scene);
  if (checkpoints.path && std::filesystem::exists(*checkpoints.path)) {
    resume = readCheckpointFile(*checkpoints.path);
    if (resume->scene_json != scene_json) {
      throw InputError::field("--checkpoint", *checkpoints.path,
                              "was taken with another scene; remove it to start afresh");
    }
    std::fprintf(stderr, "compact: resuming from %s at t = %s s (step %lld)\n",
                 checkpoints.path->c_str(), formatShort(resume->state.simulation.time).c_str(),
                 static_cast<long long>(resume->state.simulation.steps));
  }
  Progress progress("compact");
  oedometer::CompactionControl control;
  const std::optional<double> ratio_limit = scene.stop.unbalanced_force;
  control.progress = [&progress, ratio_limit](const oedometer::CompactionProgress& p) {
    const std::string balance = ratio_limit ? ", unbalanced force ratio " +
                                                  formatShort(p.unbalanced_force) + " (below " +
                                                  formatShort(*ratio_limit) + " to settle)"
                                            : std::string();
    progress.update(p.fraction, "t = " + formatShort(p.time) + " s of at most " +
                                    formatShort(p.time_limit) + " s, stage " +
                                    std::to_string(p.stage + 1) + "/" + std::to_string(p.stages) +
                                    ", piston " + formatShort(p.piston_stress) + " Pa of " +
                                    formatShort(p.target_stress) + " Pa, kinetic energy " +
                                    formatShort(p.kinetic_energy) + " J" + balance);
  };
  auto last_checkpoint = std::chrono::steady_clock::now();
  if (checkpoints.path) {
    control.checkpoint_due = [&] {
      return std::chrono::steady_clock::now() - last_checkpoint >=
             std::chrono::duration<double>(checkpoints.every_seconds);
    };
    control.checkpoint = [&](const oedometer::CompactionCheckpoint& c) {
      writeCheckpointFile(*checkpoints.path, {scene_json, c});
      last_checkpoint = std::chrono::steady_clock::now();
    };
  }
  std::fprintf(stderr, "compact: %zu particles\n", specimen.particles.size());
  pipeline::CompactedState run =
      pipeline::compactSpecimen(scene, specimen, control, resume ? &resume->state : nullptr);
  progress.finish(std::to_string(run.steps) + " steps of " + formatShort(run.dt) + " s (" +
                  (run.dt_automatic ? "auto" : "given") + ", stable limit " +
                  formatShort(run.stable_limit) + " s)");
  std::fprintf(stderr, "compact: %s\n", run.state.compaction_end_reason.c_str());
  return std::move(run.state);
}

void printCompactionSummary(const ResultFile& state, std::FILE* to) {
  const TimeSeries& s = state.time_series;
  if (s.time.empty() || s.piston_stress.empty()) return;
  std::fprintf(to, "Compaction: %s\n", state.compaction_end_reason.c_str());
  std::fprintf(to,
               "Final: t %.4g s, piston %.4g Pa, base %.4g Pa, lateral %.4g Pa, K0 %.3f, vertical "
               "strain %.4g, porosity %.4f, coordination number %.3f\n",
               s.time.back(), s.piston_stress.back(), s.base_stress.back(), s.lateral_stress.back(),
               s.k0.back(), s.vertical_strain.back(), s.porosity.back(),
               s.coordination_number.back());
}

void writeState(const ResultFile& state, const std::string& path,
                const std::optional<std::string>& csv_dir) {
  writeResultFile(path, state);
  if (csv_dir) {
    ensureDirectory(*csv_dir);
    const std::filesystem::path dir(*csv_dir);
    writeParticlesCsv((dir / "particles.csv").string(), state.particles);
    writeContactsCsv((dir / "contacts.csv").string(), state.contacts);
    writeTimeSeriesCsv((dir / "time_series.csv").string(), state.time_series);
  }
}

void printFabricSummary(const analysis::FabricReport& report, std::FILE* to) {
  const analysis::FabricResult& f = report.fabric;
  std::fprintf(to,
               "Primary fabric: %lld of %lld particles (%.2f %% by number, %.2f %% by mass); "
               ">= %d contacts above %.3g N\n",
               static_cast<long long>(f.pf_count), static_cast<long long>(f.particles),
               100.0 * f.pfFractionNumber(), 100.0 * f.pfFractionMass(), f.criterion.min_contacts,
               f.forces.threshold);
  std::fprintf(to, "Coordination number %.3f (%.3f without rattlers); mean normal force %.3g N\n",
               f.coordination_number, f.coordination_number_without_rattlers, f.forces.mean);
  std::fprintf(to, "%5s %10s %8s %8s %10s %10s\n", "index", "d[mm]", "count", "PF", "PF%num",
               "PF%mass");
  for (const analysis::IntervalFabric& r : f.intervals) {
    std::fprintf(
        to, "%5d %10.4g %8lld %8lld %10.2f %10.2f\n", r.interval.index, r.interval.d * 1e3,
        static_cast<long long>(r.count), static_cast<long long>(r.pf_count),
        r.count > 0 ? 100.0 * static_cast<double>(r.pf_count) / static_cast<double>(r.count) : 0.0,
        r.mass > 0.0 ? 100.0 * r.pf_mass / r.mass : 0.0);
  }
  if (f.overlap.exists) {
    std::fprintf(to, "Overlapping zone: %.4g-%.4g mm, %.2f %% of the soil mass\n",
                 f.overlap.d_from * 1e3, f.overlap.d_to * 1e3, f.overlap.mass_percent);
  } else {
    std::fprintf(to, "Overlapping zone: none (every LP particle finer than the PF)\n");
  }
  std::fprintf(to, "Sensitivity (PF %% by number / by mass):");
  for (const analysis::SensitivityRow& s : report.sensitivity) {
    std::fprintf(to, " [x%g, %d] %.1f/%.1f", s.threshold_factor, s.min_contacts,
                 100.0 * s.pf_fraction_number, 100.0 * s.pf_fraction_mass);
  }
  std::fprintf(to, "\nEmpirical criteria on the grading curve:\n");
  for (const analysis::StabilityVerdict& v : report.criteria) {
    std::fprintf(to, "  %-22s %-12s %s = %.4g (%s)\n", v.name.c_str(), v.verdict.c_str(),
                 v.quantity.c_str(), v.value, v.rule.c_str());
  }
}

void writeFabricOutputs(const analysis::FabricReport& report, const ResultFile& state,
                        const std::string& report_path, const std::optional<std::string>& csv_dir) {
  writeTextFileAtomically(report_path, fabricReportToJson(report).dump(2) + "\n");
  if (csv_dir) {
    ensureDirectory(*csv_dir);
    const std::filesystem::path dir(*csv_dir);
    writeParticlesCsv((dir / "particles.csv").string(), state.particles);
    writeContactsCsv((dir / "contacts.csv").string(), state.contacts);
    writeFabricIntervalsCsv((dir / "fabric_intervals.csv").string(), report.fabric.intervals);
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
  if (r.densification.applied) {
    std::fprintf(to, "Densified: %.4g mm grown -> %.4g mm in %lld relaxation steps",
                 r.densification.height_before * 1e3, r.densification.height_after * 1e3,
                 static_cast<long long>(r.densification.steps));
    if (r.densification.jammed) {
      std::fprintf(to,
                   " (jammed above the container height in equilibrium under the piston, "
                   "unbalanced force ratio %.3g)",
                   r.densification.unbalanced_force);
    }
    std::fprintf(to, "; released to %.2g of the pressed elastic energy",
                 r.densification.released_energy);
    std::fprintf(to, "\n");
  }
  // A region the wall layer covers has no porosity of its own.
  const auto region = [](const std::optional<double>& p) {
    char text[48] = "none (within the wall layer)";
    if (p) std::snprintf(text, sizeof text, "%.4f", *p);
    return std::string(text);
  };
  std::fprintf(to, "Porosity: %.4f overall (target %.4g); core %s, shell %s, wall layer %s\n",
               m.porosity, r.target_porosity, region(m.core_porosity).c_str(),
               region(m.shell_porosity).c_str(), region(m.wall_layer_porosity).c_str());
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
