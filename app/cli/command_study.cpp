#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/scene_source.hpp"
#include "cli/stages.hpp"
#include "cli/study_figures.hpp"
#include "common/error.hpp"
#include "common/eta_estimate.hpp"
#include "common/number_format.hpp"
#include "io/atomic_file.hpp"
#include "io/fabric_report_json.hpp"
#include "io/result_file.hpp"
#include "pipeline/pipeline_stages.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_writer.hpp"
#include "scene/study_presets.hpp"
#include "study/study.hpp"

namespace soilfabric::cli {

namespace {

using nlohmann::json;

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

// A comma-separated list of names (as the scene file spells them) as their values.
template <typename Enum>
std::vector<Enum> parseNames(const std::string& text, const std::string& option,
                             std::initializer_list<Enum> values, const char* (*name)(Enum)) {
  std::vector<Enum> out;
  for (const std::string& item : splitList(text)) {
    bool found = false;
    std::string allowed = "must each be one of";
    for (Enum e : values) {
      allowed += std::string(" ") + name(e);
      if (item == name(e)) {
        out.push_back(e);
        found = true;
      }
    }
    if (!found) throw InputError::field(option, item, allowed);
  }
  return out;
}

// A run's figures as stored in runs/NAME/run.json, so an interrupted study resumes.
json runToJson(const study::StudyRun& r) {
  json intervals = json::array();
  for (const analysis::IntervalFabric& i : r.intervals) {
    intervals.push_back({{"index", i.interval.index},
                         {"d", i.interval.d},
                         {"count", i.count},
                         {"pf_count", i.pf_count},
                         {"mass", i.mass},
                         {"pf_mass", i.pf_mass}});
  }
  return {{"run", r.study_case.runName()},
          {"particles", r.particles},
          {"asked", r.asked},
          {"packed_porosity", r.packed_porosity},
          {"compaction_end", r.compaction_end},
          {"final_time", r.final_time},
          {"pf_fraction_number", r.pf_fraction_number},
          {"pf_fraction_mass", r.pf_fraction_mass},
          {"coordination_number", r.coordination_number},
          {"overlap",
           {{"exists", r.overlap.exists},
            {"d_from", r.overlap.d_from},
            {"d_to", r.overlap.d_to},
            {"mass_percent", r.overlap.mass_percent}}},
          {"intervals", intervals},
          {"seconds", r.seconds}};
}

// The stored run, or false if there is none (or it is unreadable: it runs again).
bool runFromJson(const std::string& path, study::StudyRun& r) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    const json j = json::parse(in);
    if (j.at("run").get<std::string>() != r.study_case.runName()) return false;
    r.particles = j.at("particles");
    r.asked = j.at("asked");
    r.packed_porosity = j.at("packed_porosity");
    r.compaction_end = j.at("compaction_end");
    r.final_time = j.at("final_time");
    r.pf_fraction_number = j.at("pf_fraction_number");
    r.pf_fraction_mass = j.at("pf_fraction_mass");
    r.coordination_number = j.at("coordination_number");
    r.overlap.exists = j.at("overlap").at("exists");
    r.overlap.d_from = j.at("overlap").at("d_from");
    r.overlap.d_to = j.at("overlap").at("d_to");
    r.overlap.mass_percent = j.at("overlap").at("mass_percent");
    for (const json& i : j.at("intervals")) {
      analysis::IntervalFabric f;
      f.interval.index = i.at("index");
      f.interval.d = i.at("d");
      f.count = i.at("count");
      f.pf_count = i.at("pf_count");
      f.mass = i.at("mass");
      f.pf_mass = i.at("pf_mass");
      r.intervals.push_back(f);
    }
    r.seconds = j.at("seconds");
    return true;
  } catch (const json::exception&) {
    return false;
  }
}

// Whether the scene stored at `path` is `scene`, both through the file format (diameters
// are stored in mm, so both sides are compared after the same rounding).
bool sameScene(const std::string& path, const Scene& scene) {
  try {
    return loadScene(path) == parseScene(dumpScene(scene));
  } catch (const Error&) {
    return false;
  }
}

// Packs, compacts and analyses one case, with each stage's progress on stderr. The packed
// specimen (specimen.h5) stays in the run's directory, and the compaction writes a
// checkpoint there every few minutes (checkpoint.h5, removed when it ends): an interrupted
// run resumes where it stopped rather than from the start. Its `seconds` then count from
// the resumption.
study::StudyRun runCase(const study::StudyCase& c, const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  study::StudyRun run;
  run.study_case = c;
  const std::string specimen_path = (dir / "specimen.h5").string();
  if (std::filesystem::exists(specimen_path)) {
    std::fprintf(stderr, "study: %s: the packed specimen of an earlier start, %s\n",
                 c.runName().c_str(), specimen_path.c_str());
  } else {
    writeSpecimen(packScene(LoadedScene{c.scene, c.runName()}), specimen_path, std::nullopt);
  }
  const ResultFile specimen = readResultFile(specimen_path);
  try {
    const json packing = json::parse(specimen.packing_report_json);
    run.asked = packing.at("asked");
    run.particles = packing.at("placed");
    run.packed_porosity = packing.at("porosity");
  } catch (const json::exception& e) {
    throw InputError::field(specimen_path, "its packing report",
                            std::string("must be the report the packing wrote (") + e.what() +
                                "): remove the file to pack the run again");
  }
  CheckpointOptions checkpoints;
  checkpoints.path = (dir / "checkpoint.h5").string();
  ResultFile state = compactSpecimen(c.scene, specimen, checkpoints);
  run.compaction_end = state.compaction_end;
  run.final_time = state.time_series.time.empty() ? 0.0 : state.time_series.time.back();
  const analysis::FabricReport report =
      analyseState(state, analysis::FabricCriterion::fromScene(c.scene.fabric));
  run.pf_fraction_number = report.fabric.pfFractionNumber();
  run.pf_fraction_mass = report.fabric.pfFractionMass();
  run.coordination_number = report.fabric.coordination_number;
  run.overlap = report.fabric.overlap;
  run.intervals = report.fabric.intervals;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeResultFile((dir / "state.h5").string(), state);
  writeTextFileAtomically((dir / "report.json").string(),
                          fabricReportToJson(report).dump(2) + "\n");
  writeTextFileAtomically((dir / "run.json").string(),
                          runToJson(run).dump(2) + "\n");  // last: marks it done
  std::filesystem::remove(*checkpoints.path);              // a finished run needs none
  return run;
}

// "--seeds N" (seeds 1..N) or "--seeds A-B" (seeds A..B, to share a study's seeds among
// machines: their run directories merge into one study).
std::pair<int, int> parseSeeds(const std::string& text) {
  const auto fail = [&]() {
    return InputError::field("--seeds", text,
                             "must be N (seeds 1..N) or A-B (seeds A..B), integers 1..100, A <= B");
  };
  const auto integer = [&](const std::string& part) {
    if (part.empty() || part.size() > 3 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      throw fail();
    return std::stoi(part);
  };
  const std::size_t dash = text.find('-');
  const int first = dash == std::string::npos ? 1 : integer(text.substr(0, dash));
  const int last = integer(dash == std::string::npos ? text : text.substr(dash + 1));
  if (!(1 <= first && first <= last && last <= 100)) throw fail();
  return {first, last};
}

// The tables (and with `figures` the figures) of the runs so far; returns the summary.
// Written after every run too, so a study interrupted in a long run has its tables.
std::vector<study::CaseSummary> writeTables(const std::vector<study::StudyRun>& runs,
                                            const study::StudyPlan& plan,
                                            const std::filesystem::path& root, bool figures) {
  std::vector<study::StudyRun> finished;
  for (const study::StudyRun& r : runs)
    if (r.compaction_end != "failed") finished.push_back(r);
  const std::vector<study::CaseSummary> summary = study::summarise(finished);
  writeTextFileAtomically((root / "study_runs.csv").string(), study::runsCsv(runs));
  writeTextFileAtomically((root / "study_summary.csv").string(), study::summaryCsv(summary));
  writeTextFileAtomically((root / "study_contributions.csv").string(),
                          study::contributionsCsv(summary));
  const std::string seeds =
      plan.first_seed == plan.last_seed
          ? "seed " + std::to_string(plan.first_seed)
          : "seeds " + std::to_string(plan.first_seed) + "-" + std::to_string(plan.last_seed);
  std::string md = "# Study results\n\nScale " + formatShort(plan.scale) +
                   " of the presets' 20 mm box, " + seeds +
                   " per case; mean ± standard deviation over seeds.\n\n" +
                   study::summaryMarkdown(summary);
  if (figures) {
    md += "\n";
    for (const std::string& name : writeStudyFigures(summary, root.string()))
      md += "![" + name + "](" + name + ")\n";
  }
  writeTextFileAtomically((root / "study.md").string(), md);
  return summary;
}

}  // namespace

int runStudyCommand(const Args& args) {
  const Arguments a(args, {"study",
                           {"--out", "--seeds", "--scale", "--presets", "--arrangements", "--fills",
                            "--t-end", "--loading", "--figures"},
                           {"--tables-only"},
                           0});
  study::StudyPlan plan;
  for (const StudyPreset& p : kStudyPresets) plan.presets.emplace_back(p.name);
  if (auto v = a.value("--presets")) plan.presets = splitList(*v);
  if (auto v = a.value("--arrangements"))
    plan.arrangements = parseNames(
        *v, "--arrangements", {Arrangement::LayerWise, Arrangement::Discrete}, arrangementName);
  if (auto v = a.value("--fills"))
    plan.fills =
        parseNames(*v, "--fills", {PackingFill::Original, PackingFill::Complete}, fillName);
  if (auto v = a.value("--seeds")) {
    const auto seeds = parseSeeds(*v);
    plan.first_seed = seeds.first;
    plan.last_seed = seeds.second;
  }
  plan.scale = a.number("--scale", 0, true, "must be in (0, 10]").value_or(1.0);
  plan.t_end = a.number("--t-end", 0, true, "must be a duration > 0 (s)");
  if (auto v = a.value("--loading")) {
    const std::vector<Loading> loading =
        parseNames(*v, "--loading", {Loading::Dynamic, Loading::QuasiStatic}, loadingName);
    if (loading.size() != 1)
      throw InputError::field("--loading", *v, "must be one of dynamic quasi-static");
    plan.loading = loading.front();
  }
  const bool figures = a.onOff("--figures", true);
  const bool tables_only = a.flag("--tables-only");
  const std::string out = a.value("--out").value_or("study");
  const std::vector<study::StudyCase> cases = study::planStudy(plan);
  ensureDirectory(out);
  const std::filesystem::path root(out);

  std::fprintf(stderr,
               "study: %zu runs (%zu presets x %zu arrangements x %zu fills x seeds %d-%d), scale "
               "%g, %s %s\n",
               cases.size(), plan.presets.size(), plan.arrangements.size(), plan.fills.size(),
               plan.first_seed, plan.last_seed, plan.scale,
               tables_only ? "tables only, from the finished runs in" : "into", out.c_str());
  // A finished run is reused only if it was made with this case's scene: a study resumed
  // with another --scale, --t-end or --loading, or by a build with other presets, would
  // otherwise mix its runs into the tables. Checked before anything runs.
  // The same holds for the packed specimen and checkpoint an interrupted run left.
  for (const study::StudyCase& c : cases) {
    const std::filesystem::path dir = root / "runs" / c.runName();
    for (const char* kept : {"run.json", "specimen.h5", "checkpoint.h5"}) {
      if (tables_only && std::string(kept) != "run.json") continue;  // nothing will run
      if (!std::filesystem::exists(dir / kept)) continue;
      if (!sameScene((dir / "scene.json").string(), c.scene)) {
        throw InputError::field("--out", out,
                                "holds run " + c.runName() +
                                    " made with another scene (other --scale, --t-end or "
                                    "--loading, or other presets): use another --out, or remove " +
                                    (dir / kept).string() + " to run it again");
      }
    }
  }
  std::vector<study::StudyRun> runs;
  std::vector<std::string> failures, not_run;
  const auto start = std::chrono::steady_clock::now();
  // The time left, from the time per particle of the runs done here (a WG Cu 3.5 run has
  // 3.5 times the grains of an NG Cu 2.0 one and took 7 times as long; by runs alone the
  // estimate had been 613 s with 40 minutes to go), over the unfinished runs.
  double particles_done_here = 0.0;
  const auto secondsLeft = [&](std::size_t after, double elapsed) {
    double left = 0.0;
    for (std::size_t j = after + 1; j < cases.size(); ++j)
      if (!std::filesystem::exists(root / "runs" / cases[j].runName() / "run.json"))
        left += static_cast<double>(cases[j].particles);
    return elapsed / particles_done_here * left;
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const study::StudyCase& c = cases[k];
    const std::filesystem::path dir = root / "runs" / c.runName();
    study::StudyRun run;
    run.study_case = c;
    const bool resumed = runFromJson((dir / "run.json").string(), run);
    if (!resumed && tables_only) {
      not_run.push_back(c.runName());
      continue;
    }
    if (!resumed) {
      ensureDirectory(dir.string());
      writeTextFileAtomically((dir / "scene.json").string(), dumpScene(c.scene) + "\n");
      std::fprintf(stderr, "study: %zu/%zu %s\n", k + 1, cases.size(), c.runName().c_str());
      try {
        run = runCase(c, dir);
      } catch (const Error& e) {
        // One impossible case (a box too small for its grains, say) must not end a long
        // study: it is reported, left out of the summary, and the exit code says so.
        run.compaction_end = "failed";
        failures.push_back(c.runName() + ": " + e.what());
        std::fprintf(stderr, "study: %zu/%zu %s failed: %s\n", k + 1, cases.size(),
                     c.runName().c_str(), e.what());
        runs.push_back(run);
        continue;
      }
      particles_done_here += static_cast<double>(c.particles);
    }
    runs.push_back(run);
    if (!resumed && k + 1 < cases.size()) writeTables(runs, plan, root, false);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = particles_done_here > 0.0 ? secondsLeft(k, elapsed) : 0.0;
    std::fprintf(stderr,
                 "study: %zu/%zu %s%s: %lld particles, %s, PF %.1f %% by number, %.1f %% by mass "
                 "(%.0f s)%s\n",
                 k + 1, cases.size(), c.runName().c_str(), resumed ? " (done before)" : "",
                 static_cast<long long>(run.particles), run.compaction_end.c_str(),
                 100 * run.pf_fraction_number, 100 * run.pf_fraction_mass, run.seconds,
                 left > 0.0 ? (", about " + formatDuration(left) + " left").c_str() : "");
  }

  if (tables_only && runs.empty())
    throw InputError::field("--out", out, "holds no finished run of these cases (--tables-only)");
  const std::vector<study::CaseSummary> summary = writeTables(runs, plan, root, figures);
  std::fputs(study::summaryMarkdown(summary).c_str(), stdout);
  std::fprintf(
      stderr,
      "study: wrote study_runs.csv, study_summary.csv, study_contributions.csv, study.md%s to %s\n",
      figures ? " and the figures" : "", out.c_str());
  if (!not_run.empty()) {
    std::fprintf(stderr, "study: %zu of %zu runs not finished in %s, left out of the tables:\n",
                 not_run.size(), cases.size(), out.c_str());
    for (const std::string& name : not_run) std::fprintf(stderr, "  %s\n", name.c_str());
  }
  if (!failures.empty()) {
    std::fprintf(stderr, "study: %zu of %zu runs failed:\n", failures.size(), cases.size());
    for (const std::string& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
    return 1;
  }
  return 0;
}

}  // namespace soilfabric::cli
