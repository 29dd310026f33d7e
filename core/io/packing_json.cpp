#include "io/packing_json.hpp"

#include "common/json_optional.hpp"

namespace soilfabric {

nlohmann::json packingReportToJson(const PackingReport& r) {
  nlohmann::json intervals = nlohmann::json::array();
  for (const IntervalPlacement& p : r.intervals) {
    intervals.push_back({{"index", p.index},
                         {"d", p.d},
                         {"asked", p.asked},
                         {"placed", p.placed},
                         {"mass_asked", p.mass_asked},
                         {"mass_placed", p.mass_placed}});
  }
  nlohmann::json profile = nlohmann::json::array();
  for (const PorosityShell& s : r.measures.profile) {
    profile.push_back({{"u_from", s.u_from}, {"u_to", s.u_to}, {"porosity", s.porosity}});
  }
  const PackingMeasures& m = r.measures;
  return {{"arrangement", arrangementName(r.arrangement)},
          {"fill", fillName(r.fill)},
          {"seed", r.seed},
          {"asked", r.asked},
          {"placed", r.placed},
          {"placed_fraction_number", r.placedFractionNumber()},
          {"placed_fraction_mass", r.placedFractionMass()},
          {"target_porosity", r.target_porosity},
          {"container_height", r.container_height},
          {"specimen_height", r.specimen_height},
          {"densification",
           {{"applied", r.densification.applied},
            {"height_before", r.densification.height_before},
            {"height_after", r.densification.height_after},
            {"jammed", r.densification.jammed},
            {"steps", r.densification.steps},
            {"unbalanced_force", r.densification.unbalanced_force},
            {"released_energy", r.densification.released_energy}}},
          {"porosity", m.porosity},
          {"core_porosity", optionalToJson(m.core_porosity)},
          {"shell_porosity", optionalToJson(m.shell_porosity)},
          {"wall_layer_porosity", optionalToJson(m.wall_layer_porosity)},
          {"porosity_profile", profile},
          {"worst_overlap", m.worst_overlap},
          {"worst_overlap_relative", m.worst_overlap_relative},
          {"touching_pairs", m.touching_pairs},
          {"mean_coordination", m.mean_coordination},
          {"mean_abs_log_size_ratio", m.mean_abs_log_size_ratio},
          {"size_distance_correlation", m.size_distance_correlation},
          {"intervals", intervals},
          {"placed_by_overlap_rule", r.placed_by_overlap_rule},
          {"placed_by_finer_fallback", r.placed_by_finer_fallback},
          {"placed_in_constriction", r.placed_in_constriction},
          {"unplaced", r.unplaced_reasons},
          {"warnings", r.warnings}};
}

}  // namespace soilfabric
