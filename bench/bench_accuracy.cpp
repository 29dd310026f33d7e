// Run time against error (issue 8): the quantities users read (PF by number and mass,
// per-interval PF mass, vertical stress, K0, coordination number) from compactions that
// trade accuracy for time, against a converged reference (small step, tight stop), over
// several seeds so that the error can be told from the seed-to-seed scatter. Writes
// accuracy.csv (every run), accuracy.md (the table with the Pareto front) and
// accuracy.png (run time against PF error per knob) into OUT_DIR.
//
//   bench_accuracy SCENE.json OUT_DIR [SEEDS]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "image.hpp"
#include "offscreen/chart_image.hpp"
#include "pipeline/pipeline_stages.hpp"
#include "scene/scene_reader.hpp"
#include "study/study.hpp"

using namespace soilfabric;

namespace {

// What one compaction gave.
struct Outcome {
  bool ok = false;
  std::string failure;  // why not, when !ok
  double seconds = 0.0;
  std::int64_t steps = 0;
  std::string end;
  double pf_number = 0, pf_mass = 0;            // %
  std::vector<double> interval_pf;              // % of each interval's mass in the PF
  double stress = 0, k0 = 0, coordination = 0;  // Pa, -, -
};

Outcome compactAndAnalyse(const Scene& scene, const ResultFile& specimen) {
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  try {
    pipeline::CompactedState state = pipeline::compactSpecimen(scene, specimen);
    const analysis::FabricReport r =
        pipeline::analyseState(state.state, analysis::FabricCriterion::fromScene(scene.fabric));
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    o.ok = true;
    o.steps = state.steps;
    o.end = r.compaction_end;
    o.pf_number = 100 * r.fabric.pfFractionNumber();
    o.pf_mass = 100 * r.fabric.pfFractionMass();
    for (const analysis::IntervalFabric& i : r.fabric.intervals)
      o.interval_pf.push_back(i.mass > 0 ? 100 * i.pf_mass / i.mass : 0.0);
    o.stress = r.piston_stress;
    o.k0 = r.k0;
    o.coordination = r.fabric.coordination_number;
  } catch (const std::exception& e) {
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    o.failure = e.what();
  }
  return o;
}

// A setting that trades time for accuracy, the values tried and the default.
struct Knob {
  std::string name;  // scene key
  std::vector<double> values;
  double default_value;
  std::function<void(Scene&, double)> apply;
};

std::vector<Knob> knobs() {
  return {
      {"time.dt_safety", {0.1, 0.2, 0.4}, 0.1, [](Scene& s, double v) { s.time.dt_safety = v; }},
      {"stop.kinetic_energy",
       {3e-8, 1e-7, 1e-6},
       1e-7,
       [](Scene& s, double v) { s.stop.kinetic_energy = v; }},
      {"stop.unbalanced_force",
       {0.005, 0.01, 0.03, 0.1},
       0.01,
       [](Scene& s, double v) { s.stop.unbalanced_force = v; }},
      {"oedometer.servo_gain",
       {0.05, 0.2, 0.5},
       0.5,
       [](Scene& s, double v) { s.oedometer->servo_gain = v; }},
      {"oedometer.max_velocity",
       {0.05, 0.2, 1.0},
       0.2,
       [](Scene& s, double v) { s.oedometer->max_velocity = v; }},
  };
}

// The converged reference: half the default step, stops five to ten times tighter.
Scene referenceScene(Scene s) {
  s.time.dt_safety = 0.05;
  s.stop.kinetic_energy = 1e-8;
  s.stop.unbalanced_force = 2e-3;
  return s;
}

// Errors of `o` against `ref` (absolute; percentage points for the fractions).
struct Errors {
  double pf_number, pf_mass, interval_pf, stress, k0, coordination;
};
Errors errorsOf(const Outcome& o, const Outcome& ref) {
  Errors e{std::abs(o.pf_number - ref.pf_number),
           std::abs(o.pf_mass - ref.pf_mass),
           0.0,
           std::abs(o.stress - ref.stress) / ref.stress,
           std::abs(o.k0 - ref.k0),
           std::abs(o.coordination - ref.coordination)};
  for (std::size_t i = 0; i < o.interval_pf.size() && i < ref.interval_pf.size(); ++i)
    e.interval_pf = std::max(e.interval_pf, std::abs(o.interval_pf[i] - ref.interval_pf[i]));
  return e;
}

double mean(const std::vector<double>& v) { return study::spreadOf(v).mean; }
double spread(const std::vector<double>& v) { return study::spreadOf(v).sd; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_accuracy SCENE.json OUT_DIR [SEEDS]\n");
    return 2;
  }
  const Scene base = loadScene(argv[1]);
  if (!base.oedometer) {
    std::fprintf(stderr, "bench_accuracy: the scene needs an oedometer section\n");
    return 2;
  }
  const std::filesystem::path out = argv[2];
  std::filesystem::create_directories(out);
  const int seeds = argc > 3 ? std::atoi(argv[3]) : 3;

  // One specimen per seed, shared by every variant.
  std::vector<ResultFile> specimens;
  for (int seed = 1; seed <= seeds; ++seed) {
    Scene s = base;
    s.specimen.seed = static_cast<std::uint64_t>(seed);
    specimens.push_back(pipeline::specimenFile(pipeline::packScene(s)));
    std::fprintf(stderr, "seed %d: %zu grains packed\n", seed, specimens.back().particles.size());
  }
  std::vector<Outcome> reference;
  for (int k = 0; k < seeds; ++k) {
    Scene s = referenceScene(base);
    s.specimen.seed = static_cast<std::uint64_t>(k + 1);
    reference.push_back(compactAndAnalyse(s, specimens[static_cast<std::size_t>(k)]));
    const Outcome& r = reference.back();
    if (!r.ok) {
      std::fprintf(stderr, "reference run failed: %s\n", r.failure.c_str());
      return 1;
    }
    std::fprintf(stderr, "reference seed %d: %.1f s, %s, PF %.2f %% / %.2f %%\n", k + 1, r.seconds,
                 r.end.c_str(), r.pf_number, r.pf_mass);
  }

  std::ofstream csv(out / "accuracy.csv");
  csv << "knob,value,seed,ok,seconds,steps,end,pf_number,pf_mass,stress,k0,coordination,"
         "err_pf_number,err_pf_mass,err_interval_pf,err_stress_rel,err_k0,err_coordination\n";
  struct Point {
    std::string knob;
    double value;
    bool is_default, all_ok;
    double seconds;
    Errors error;  // mean over seeds
  };
  std::vector<Point> points;
  for (const Knob& knob : knobs()) {
    for (double value : knob.values) {
      std::vector<double> t, e[6];
      bool all_ok = true;
      for (int k = 0; k < seeds; ++k) {
        Scene s = base;
        s.specimen.seed = static_cast<std::uint64_t>(k + 1);
        knob.apply(s, value);
        const Outcome o = compactAndAnalyse(s, specimens[static_cast<std::size_t>(k)]);
        char line[512];
        if (!o.ok) {
          all_ok = false;
          std::snprintf(line, sizeof line, "%s,%g,%d,0,%.3f,0,\"%s\",,,,,,,,,,,\n",
                        knob.name.c_str(), value, k + 1, o.seconds, o.failure.c_str());
          csv << line;
          std::fprintf(stderr, "%s = %g seed %d: failed: %s\n", knob.name.c_str(), value, k + 1,
                       o.failure.c_str());
          continue;
        }
        const Errors err = errorsOf(o, reference[static_cast<std::size_t>(k)]);
        std::snprintf(line, sizeof line,
                      "%s,%g,%d,1,%.3f,%lld,%s,%.4f,%.4f,%.6g,%.5f,%.5f,%.4f,%.4f,%.4f,%.3e,%.5f,"
                      "%.5f\n",
                      knob.name.c_str(), value, k + 1, o.seconds, static_cast<long long>(o.steps),
                      o.end.c_str(), o.pf_number, o.pf_mass, o.stress, o.k0, o.coordination,
                      err.pf_number, err.pf_mass, err.interval_pf, err.stress, err.k0,
                      err.coordination);
        csv << line;
        std::fprintf(stderr, "%s = %g seed %d: %.1f s, %s, PF %.2f %% (error %.2f pp)\n",
                     knob.name.c_str(), value, k + 1, o.seconds, o.end.c_str(), o.pf_number,
                     err.pf_number);
        t.push_back(o.seconds);
        const double values[6] = {err.pf_number, err.pf_mass, err.interval_pf,
                                  err.stress,    err.k0,      err.coordination};
        for (int q = 0; q < 6; ++q) e[q].push_back(values[q]);
      }
      points.push_back({knob.name,
                        value,
                        value == knob.default_value,
                        all_ok,
                        mean(t),
                        {mean(e[0]), mean(e[1]), mean(e[2]), mean(e[3]), mean(e[4]), mean(e[5])}});
    }
  }

  // Pareto front in (time, PF-by-number error): no other point is both faster and closer.
  const auto dominated = [&](const Point& p) {
    for (const Point& q : points) {
      if (!q.all_ok || &q == &p) continue;
      if (q.seconds <= p.seconds && q.error.pf_number <= p.error.pf_number &&
          (q.seconds < p.seconds || q.error.pf_number < p.error.pf_number))
        return true;
    }
    return false;
  };
  std::vector<double> ref_n, ref_m, ref_t;
  for (const Outcome& r : reference) {
    ref_n.push_back(r.pf_number);
    ref_m.push_back(r.pf_mass);
    ref_t.push_back(r.seconds);
  }
  std::ofstream md(out / "accuracy.md");
  md << "Reference (dt_safety 0.05, kinetic energy 1e-8 J, unbalanced force 2e-3): PF "
     << mean(ref_n) << " % by number (seed scatter " << spread(ref_n) << " pp), " << mean(ref_m)
     << " % by mass (scatter " << spread(ref_m) << " pp), " << mean(ref_t) << " s per run; "
     << seeds << " seeds.\n\n";
  md << "| knob | value | run time (s) | PF number error (pp) | PF mass error (pp) | worst "
        "interval PF error (pp) | stress error (rel.) | K0 error | coordination error | "
        "on the front |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Point& p : points) {
    char line[512];
    if (!p.all_ok) {
      std::snprintf(line, sizeof line, "| %s | %g%s | failed (see accuracy.csv) | | | | | | | |\n",
                    p.knob.c_str(), p.value, p.is_default ? " (default)" : "");
    } else {
      std::snprintf(line, sizeof line,
                    "| %s | %g%s | %.2f | %.2f | %.2f | %.2f | %.1e | %.4f | %.3f | %s |\n",
                    p.knob.c_str(), p.value, p.is_default ? " (default)" : "", p.seconds,
                    p.error.pf_number, p.error.pf_mass, p.error.interval_pf, p.error.stress,
                    p.error.k0, p.error.coordination, dominated(p) ? "" : "yes");
    }
    md << line;
  }

  // The figure: one series per knob, run time against PF-by-number error.
  render::Chart chart;
  chart.title = "Run time against error of the PF fraction by number";
  chart.x_label = "run time per compaction + analysis (s)";
  chart.y_label = "error of PF by number (percentage points)";
  int colour = 0;
  for (const Knob& knob : knobs()) {
    render::ChartSeries series;
    series.name = knob.name;
    series.colour = render::seriesColour(colour++);
    for (const Point& p : points) {
      if (p.knob != knob.name || !p.all_ok) continue;
      series.x.push_back(p.seconds);
      series.y.push_back(p.error.pf_number);
    }
    chart.series.push_back(series);
  }
  render::ChartSeries scatter;
  scatter.name = "seed-to-seed scatter of the reference";
  scatter.colour = render::seriesColour(colour);
  scatter.points = false;
  double t_max = 0;
  for (const Point& p : points) t_max = std::max(t_max, p.seconds);
  scatter.x = {0.0, t_max};
  scatter.y = {spread(ref_n), spread(ref_n)};
  chart.series.push_back(scatter);
  try {
    render::writePng((out / "accuracy.png").string(), render::renderChart(chart, 900, 600));
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_accuracy: no figure: %s\n", e.what());
  }
  std::fprintf(stderr, "wrote %s/accuracy.{csv,md,png}\n", out.c_str());
  return 0;
}
