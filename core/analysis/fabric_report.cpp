#include "analysis/fabric_report.hpp"

#include "common/error.hpp"

namespace soilfabric::analysis {

FabricReport makeFabricReport(const ResultFile& state, const FabricCriterion& criterion) {
  if (!state.gsd) {
    throw InputError(
        "the file to analyse holds no grading curve (/gsd): it must come from "
        "pack, compact or run");
  }
  // A compacted state may have no contacts left (a few grains in a large cell): then no
  // particle carries load. Anything else without contacts was never compacted.
  if (state.contacts.empty() && state.stage != "compaction") {
    throw InputError(
        "the file to analyse holds no contacts (/contacts): analyse a compacted "
        "state (compact or run), not a packed specimen");
  }
  std::vector<SizeInterval> intervals;
  for (const IntervalCount& c : state.gsd->list.intervals) intervals.push_back(c.interval);
  FabricReport r;
  r.fabric = classifyFabric(state.particles, state.contacts, intervals, criterion);
  r.sensitivity = fabricSensitivity(state.particles, state.contacts, intervals, criterion);
  r.criteria = internalStabilityCriteria(state.gsd->curve);
  r.gsd = state.gsd;
  const TimeSeries& s = state.time_series;
  if (!s.porosity.empty()) r.porosity = s.porosity.back();
  if (!s.piston_stress.empty()) r.piston_stress = s.piston_stress.back();
  if (!s.k0.empty()) r.k0 = s.k0.back();
  r.source_stage = state.stage;
  r.compaction_end = state.compaction_end;
  r.compaction_end_reason = state.compaction_end_reason;
  return r;
}

}  // namespace soilfabric::analysis
