#include "io/gsd_json.hpp"

namespace soilfabric {

nlohmann::json gsdReportToJson(const GsdReport& r) {
  nlohmann::json intervals = nlohmann::json::array();
  for (const IntervalCount& c : r.list.intervals) {
    intervals.push_back({{"index", c.interval.index},
                         {"d_begin", c.interval.d_begin},
                         {"d_end", c.interval.d_end},
                         {"d", c.interval.d},
                         {"mass_fraction", c.interval.mass_fraction},
                         {"count", c.count},
                         {"particle_mass", c.particle_mass},
                         {"mass_asked", c.mass_asked},
                         {"mass_realised", c.mass_realised}});
  }
  return {{"d10", r.d10},
          {"d30", r.d30},
          {"d60", r.d60},
          {"cu", r.cu},
          {"cc", r.cc},
          {"class", gradingClassName(r.grading_class)},
          {"particles", r.list.total_count},
          {"solid_mass", r.list.solid_mass},
          {"realised_mass", r.list.realised_mass},
          {"unrealised_mass", r.list.unrealised_mass},
          {"intervals", intervals},
          {"warnings", r.warnings}};
}

}  // namespace soilfabric
