#include "gsd/particle_list.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric {

namespace {
double sphereMass(double diameter, double density) {
  return density * std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

void validate(const std::vector<SizeInterval>& intervals, const Container& container,
              const SpecimenMaterial& material) {
  if (!(material.porosity > 0.0 && material.porosity < 1.0)) {
    throw InputError::field("specimen.porosity", formatShort(material.porosity),
                            "must be in (0, 1), e.g. 0.35");
  }
  if (!(material.grain_density > 0.0) || !std::isfinite(material.grain_density)) {
    throw InputError::field("specimen.density", formatShort(material.grain_density),
                            "grain density must be > 0 kg/m^3, e.g. 2650");
  }
  if (intervals.empty()) {
    throw InputError::field("gsd.intervals", "0", "at least one size interval is needed");
  }
  const double largest = intervals.front().d;
  if (largest > container.smallestWidth()) {
    throw InputError::field("specimen.container", container.describe(),
                            "must be wider than the largest grain (" + formatShort(largest) +
                                " m); enlarge the container or check the units (gsd in mm)");
  }
}
}  // namespace

ParticleList buildParticleList(const std::vector<SizeInterval>& intervals,
                               const Container& container, const SpecimenMaterial& material) {
  validate(intervals, container, material);
  ParticleList list;
  list.solid_mass = container.volume() * material.grain_density * (1.0 - material.porosity);

  // Estimate first so an absurd scene fails before any large allocation.
  double estimated = 0.0;
  for (const SizeInterval& s : intervals) {
    estimated += s.mass_fraction * list.solid_mass / sphereMass(s.d, material.grain_density);
  }
  if (estimated > static_cast<double>(kMaxParticles)) {
    throw InputError::field("specimen.container", container.describe(),
                            "would need about " + formatShort(estimated) + " particles; at most " +
                                std::to_string(kMaxParticles) +
                                " are allowed (smaller container or coarser grading)");
  }

  // Coarse to fine; what one interval cannot realise is offered to the next finer one.
  double carry = 0.0;
  for (const SizeInterval& s : intervals) {
    IntervalCount c;
    c.interval = s;
    c.particle_mass = sphereMass(s.d, material.grain_density);
    c.mass_asked = s.mass_fraction * list.solid_mass;
    const double available = c.mass_asked + carry;
    c.count = static_cast<std::int64_t>(std::floor(available / c.particle_mass));
    c.mass_realised = static_cast<double>(c.count) * c.particle_mass;
    carry = available - c.mass_realised;
    list.total_count += c.count;
    list.realised_mass += c.mass_realised;
    list.intervals.push_back(c);
  }
  list.unrealised_mass = carry;
  return list;
}

std::vector<double> ParticleList::radii() const {
  std::vector<double> r;
  r.reserve(static_cast<std::size_t>(total_count));
  for (const IntervalCount& c : intervals) r.insert(r.end(), c.count, 0.5 * c.interval.d);
  return r;
}

std::vector<std::int32_t> ParticleList::intervalOfEach() const {
  std::vector<std::int32_t> index;
  index.reserve(static_cast<std::size_t>(total_count));
  for (const IntervalCount& c : intervals) index.insert(index.end(), c.count, c.interval.index);
  return index;
}

}  // namespace soilfabric
