#pragma once
/// \file
/// The original study (method.md, section 4; issue 5): every grading preset x arrangement
/// (layer-wise, discrete) x fill (original, complete) x seed, packed, compacted and
/// analysed, then summarised per case with the spread over seeds. Running the cases is
/// the caller's (the CLI's `study`); this file plans them and turns results into tables.

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/fabric_analysis.hpp"
#include "scene/scene.hpp"

namespace soilfabric::study {

/// One run of the study.
struct StudyCase {
  std::string preset;          ///< e.g. "ng-cu2.0"
  Scene scene;                 ///< The preset with the case's arrangement, fill, seed and scale.
  double cu = 0.0;             ///< Uniformity coefficient of the preset (-).
  std::string grading;         ///< "NG" or "WG".
  std::int64_t particles = 0;  ///< In its particle list: what the packing is asked for (-).
  /// "ng-cu2.0_layer-wise_complete" (the case, without the seed).
  std::string caseName() const;
  /// caseName() + "_seed-N".
  std::string runName() const;
};

struct StudyPlan {
  std::vector<std::string> presets;  ///< Names in kStudyPresets.
  std::vector<Arrangement> arrangements{Arrangement::LayerWise, Arrangement::Discrete};
  std::vector<PackingFill> fills{PackingFill::Original, PackingFill::Complete};
  int first_seed = 1;  ///< Seeds first_seed..last_seed per case.
  int last_seed = 3;
  double scale = 1.0;              ///< Container edges x scale (-): 1 is the presets' 20 mm box.
  std::optional<double> t_end;     ///< Replaces time.t_end of every case (s) when set.
  std::optional<Loading> loading;  ///< Replaces oedometer.loading of every case when set.
};

/// The runs of `plan`, presets in order, then arrangement, fill, seed. Throws InputError
/// naming an unknown preset, a scale outside (0, 10] or seeds outside 1 <= first <= last
/// <= 100.
std::vector<StudyCase> planStudy(const StudyPlan& plan);

/// What one run gave.
struct StudyRun {
  StudyCase study_case;
  std::int64_t particles = 0;    ///< Particles placed.
  std::int64_t asked = 0;        ///< In the particle list.
  double packed_porosity = 0.0;  ///< Of the packed specimen (-).
  std::string compaction_end;    ///< "settled", "time-limit", "cancelled"
  double final_time = 0.0;       ///< s
  double pf_fraction_number = 0.0, pf_fraction_mass = 0.0;  ///< 0..1
  double coordination_number = 0.0;
  analysis::OverlapZone overlap;
  std::vector<analysis::IntervalFabric> intervals;
  double seconds = 0.0;  ///< Wall-clock time of the run (s).
};

/// Mean and sample standard deviation over seeds.
struct Spread {
  double mean = 0.0, sd = 0.0;
  int n = 0;
};
Spread spreadOf(const std::vector<double>& values);

/// One case (preset, arrangement, fill) over its seeds.
struct CaseSummary {
  std::string case_name, preset, grading;
  double cu = 0.0;
  Arrangement arrangement = Arrangement::LayerWise;
  PackingFill fill = PackingFill::Complete;
  Spread placed_fraction, pf_number, pf_mass, coordination;  ///< fractions 0..1
  int settled = 0;                               ///< Runs that settled (others hit the time limit).
  Spread zone_from, zone_to, zone_mass_percent;  ///< Over runs with a zone (m, m, 0..100).
  int runs_with_zone = 0;
  /// Per interval (coarsest first): mean share of the PF mass and of the LP mass (0..1),
  /// the "contribution of each interval to PF and LP".
  std::vector<double> interval_d, pf_mass_share, lp_mass_share;
};

/// Groups `runs` by case, in the order of their first run.
std::vector<CaseSummary> summarise(const std::vector<StudyRun>& runs);

/// study_runs.csv: one row per run.
std::string runsCsv(const std::vector<StudyRun>& runs);
/// study_summary.csv: one row per case, means and standard deviations.
std::string summaryCsv(const std::vector<CaseSummary>& cases);
/// study_contributions.csv: per case and interval, the PF and LP mass shares.
std::string contributionsCsv(const std::vector<CaseSummary>& cases);
/// The summary as a Markdown table (percentages, mean +- sd over seeds).
std::string summaryMarkdown(const std::vector<CaseSummary>& cases);

}  // namespace soilfabric::study
