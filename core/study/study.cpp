#include "study/study.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "common/error.hpp"
#include "gsd/gsd_report.hpp"
#include "scene/scene_reader.hpp"
#include "scene/study_presets.hpp"

namespace soilfabric::study {

namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string percent(const Spread& s) {
  return format("%.1f", 100 * s.mean) + " ± " + format("%.1f", 100 * s.sd);
}

}  // namespace

std::string StudyCase::caseName() const {
  return preset + "_" + arrangementName(scene.specimen.arrangement) + "_" +
         fillName(scene.specimen.fill);
}

std::string StudyCase::runName() const {
  return caseName() + "_seed-" + std::to_string(scene.specimen.seed);
}

std::vector<StudyCase> planStudy(const StudyPlan& plan) {
  if (!(plan.scale > 0.0 && plan.scale <= 10.0))
    throw InputError::field("--scale", format("%g", plan.scale), "must be in (0, 10]");
  if (!(1 <= plan.first_seed && plan.first_seed <= plan.last_seed && plan.last_seed <= 100))
    throw InputError::field("--seeds",
                            std::to_string(plan.first_seed) + "-" + std::to_string(plan.last_seed),
                            "must be seeds 1..100, the first not above the last");
  std::vector<StudyCase> cases;
  for (const std::string& name : plan.presets) {
    const StudyPreset* preset = nullptr;
    for (const StudyPreset& p : kStudyPresets)
      if (p.name == name) preset = &p;
    if (!preset) {
      std::string allowed = "one of";
      for (const StudyPreset& p : kStudyPresets) (allowed += ' ') += p.name;
      throw InputError::field("--presets", name, allowed);
    }
    Scene base = parseScene(preset->json, name);
    base.specimen.container =
        base.specimen.container.shape() == Container::Shape::Box
            ? Container::box(base.specimen.container.extent() * plan.scale)
            : Container::cylinder(base.specimen.container.extent().x() * plan.scale,
                                  base.specimen.container.extent().z() * plan.scale);
    if (plan.t_end) base.time.t_end = *plan.t_end;
    if (plan.loading) {
      if (!base.oedometer) base.oedometer = OedometerSection{};
      base.oedometer->loading = *plan.loading;
    }
    const GsdReport gsd = makeGsdReport(base.gsd, base.specimen);
    for (Arrangement arrangement : plan.arrangements) {
      for (PackingFill fill : plan.fills) {
        for (int seed = plan.first_seed; seed <= plan.last_seed; ++seed) {
          StudyCase c;
          c.preset = name;
          c.scene = base;
          c.scene.specimen.arrangement = arrangement;
          c.scene.specimen.fill = fill;
          c.scene.specimen.seed = static_cast<std::uint64_t>(seed);
          c.cu = gsd.cu;
          c.grading = gradingClassName(gsd.grading_class);
          c.particles = gsd.list.total_count;
          cases.push_back(std::move(c));
        }
      }
    }
  }
  return cases;
}

Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  if (s.n > 1) {
    double sum = 0;
    for (double v : values) sum += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(sum / (s.n - 1));
  }
  return s;
}

std::vector<CaseSummary> summarise(const std::vector<StudyRun>& runs) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const StudyRun*>> groups;
  for (const StudyRun& r : runs) {
    const std::string name = r.study_case.caseName();
    if (!groups.count(name)) order.push_back(name);
    groups[name].push_back(&r);
  }
  std::vector<CaseSummary> out;
  for (const std::string& name : order) {
    const std::vector<const StudyRun*>& g = groups[name];
    CaseSummary c;
    const StudyCase& first = g.front()->study_case;
    c.case_name = name;
    c.preset = first.preset;
    c.grading = first.grading;
    c.cu = first.cu;
    c.arrangement = first.scene.specimen.arrangement;
    c.fill = first.scene.specimen.fill;
    std::vector<double> placed, pfn, pfm, z, from, to, mass;
    for (const StudyRun* r : g) {
      placed.push_back(r->asked > 0 ? double(r->particles) / double(r->asked) : 0.0);
      pfn.push_back(r->pf_fraction_number);
      pfm.push_back(r->pf_fraction_mass);
      z.push_back(r->coordination_number);
      c.settled += r->compaction_end == "settled" ? 1 : 0;
      if (r->overlap.exists) {
        from.push_back(r->overlap.d_from);
        to.push_back(r->overlap.d_to);
        mass.push_back(r->overlap.mass_percent);
      }
    }
    c.placed_fraction = spreadOf(placed);
    c.pf_number = spreadOf(pfn);
    c.pf_mass = spreadOf(pfm);
    c.coordination = spreadOf(z);
    c.zone_from = spreadOf(from);
    c.zone_to = spreadOf(to);
    c.zone_mass_percent = spreadOf(mass);
    c.runs_with_zone = static_cast<int>(from.size());
    // Contribution of each interval: its share of the PF mass and of the LP mass, averaged.
    const std::size_t n = g.front()->intervals.size();
    c.interval_d.assign(n, 0.0);
    c.pf_mass_share.assign(n, 0.0);
    c.lp_mass_share.assign(n, 0.0);
    for (const StudyRun* r : g) {
      double pf_total = 0, lp_total = 0;
      for (const auto& i : r->intervals) {
        pf_total += i.pf_mass;
        lp_total += i.mass - i.pf_mass;
      }
      for (std::size_t k = 0; k < n && k < r->intervals.size(); ++k) {
        const auto& i = r->intervals[k];
        c.interval_d[k] = i.interval.d;
        if (pf_total > 0) c.pf_mass_share[k] += i.pf_mass / pf_total / double(g.size());
        if (lp_total > 0) c.lp_mass_share[k] += (i.mass - i.pf_mass) / lp_total / double(g.size());
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::string runsCsv(const std::vector<StudyRun>& runs) {
  std::string csv =
      "run,preset,grading,cu,arrangement,fill,seed,asked,placed,packed_porosity,compaction_end,"
      "final_time,pf_fraction_number,pf_fraction_mass,coordination_number,overlap_d_from,"
      "overlap_d_to,overlap_mass_percent,seconds\n";
  for (const StudyRun& r : runs) {
    const StudyCase& c = r.study_case;
    csv += c.runName() + "," + c.preset + "," + c.grading + "," + format("%.4g", c.cu) + "," +
           arrangementName(c.scene.specimen.arrangement) + "," + fillName(c.scene.specimen.fill) +
           "," + std::to_string(c.scene.specimen.seed) + "," + std::to_string(r.asked) + "," +
           std::to_string(r.particles) + "," + format("%.6g", r.packed_porosity) + "," +
           r.compaction_end + "," + format("%.6g", r.final_time) + "," +
           format("%.6g", r.pf_fraction_number) + "," + format("%.6g", r.pf_fraction_mass) + "," +
           format("%.6g", r.coordination_number) + "," +
           (r.overlap.exists ? format("%.6g", r.overlap.d_from) : "") + "," +
           (r.overlap.exists ? format("%.6g", r.overlap.d_to) : "") + "," +
           (r.overlap.exists ? format("%.6g", r.overlap.mass_percent) : "") + "," +
           format("%.4g", r.seconds) + "\n";
  }
  return csv;
}

std::string summaryCsv(const std::vector<CaseSummary>& cases) {
  std::string csv =
      "case,preset,grading,cu,arrangement,fill,runs,settled,placed_fraction_mean,"
      "pf_fraction_number_mean,pf_fraction_number_sd,pf_fraction_mass_mean,pf_fraction_mass_sd,"
      "coordination_mean,coordination_sd,runs_with_zone,zone_d_from_mean,zone_d_to_mean,"
      "zone_mass_percent_mean,zone_mass_percent_sd\n";
  for (const CaseSummary& c : cases) {
    csv += c.case_name + "," + c.preset + "," + c.grading + "," + format("%.4g", c.cu) + "," +
           arrangementName(c.arrangement) + "," + fillName(c.fill) + "," +
           std::to_string(c.pf_number.n) + "," + std::to_string(c.settled) + "," +
           format("%.6g", c.placed_fraction.mean) + "," + format("%.6g", c.pf_number.mean) + "," +
           format("%.6g", c.pf_number.sd) + "," + format("%.6g", c.pf_mass.mean) + "," +
           format("%.6g", c.pf_mass.sd) + "," + format("%.6g", c.coordination.mean) + "," +
           format("%.6g", c.coordination.sd) + "," + std::to_string(c.runs_with_zone) + "," +
           format("%.6g", c.zone_from.mean) + "," + format("%.6g", c.zone_to.mean) + "," +
           format("%.6g", c.zone_mass_percent.mean) + "," + format("%.6g", c.zone_mass_percent.sd) +
           "\n";
  }
  return csv;
}

std::string contributionsCsv(const std::vector<CaseSummary>& cases) {
  std::string csv = "case,interval,d,pf_mass_share,lp_mass_share\n";
  for (const CaseSummary& c : cases) {
    for (std::size_t k = 0; k < c.interval_d.size(); ++k) {
      csv += c.case_name + "," + std::to_string(k) + "," + format("%.6g", c.interval_d[k]) + "," +
             format("%.6g", c.pf_mass_share[k]) + "," + format("%.6g", c.lp_mass_share[k]) + "\n";
    }
  }
  return csv;
}

std::string summaryMarkdown(const std::vector<CaseSummary>& cases) {
  std::string md =
      "| preset | Cu | arrangement | fill | runs (settled) | placed % | PF % by number | PF % "
      "by mass | coordination | overlapping zone (mm) | zone % of mass |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseSummary& c : cases) {
    const std::string zone = c.runs_with_zone > 0
                                 ? format("%.3g", 1e3 * c.zone_from.mean) + "-" +
                                       format("%.3g", 1e3 * c.zone_to.mean) +
                                       (c.runs_with_zone < c.pf_number.n
                                            ? " (" + std::to_string(c.runs_with_zone) + " runs)"
                                            : "")
                                 : "none";
    md += "| " + c.preset + " | " + format("%.2f", c.cu) + " | " + arrangementName(c.arrangement) +
          " | " + fillName(c.fill) + " | " + std::to_string(c.pf_number.n) + " (" +
          std::to_string(c.settled) + ") | " + format("%.1f", 100 * c.placed_fraction.mean) +
          " | " + percent(c.pf_number) + " | " + percent(c.pf_mass) + " | " +
          format("%.2f", c.coordination.mean) + " ± " + format("%.2f", c.coordination.sd) + " | " +
          zone + " | " +
          (c.runs_with_zone > 0 ? format("%.1f", c.zone_mass_percent.mean) : std::string("-")) +
          " |\n";
  }
  return md;
}

}  // namespace soilfabric::study
