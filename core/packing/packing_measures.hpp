#pragma once
/// \file
/// What a packed specimen looks like: porosity overall and from centre to wall, worst
/// overlap, and the arrangement measures that tell layer-wise from discrete packings.

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/container.hpp"
#include "model/particle_set.hpp"

namespace soilfabric {

/// One shell of the porosity profile, by normalised distance u from the centre (0) to
/// the walls (1) in the container's own shape (box: max |x_i|/half_i; cylinder:
/// max(rho/R, |z|/half_h)).
struct PorosityShell {
  double u_from = 0.0, u_to = 0.0;  ///< Shell bounds (-).
  double porosity = 0.0;            ///< Void fraction of the shell (-).
};

struct PackingMeasures {
  double porosity = 0.0;  ///< 1 - solid volume / container volume (-).
  std::vector<PorosityShell> profile;
  /// Porosity where u <= 0.5 but farther than one largest diameter from a wall (-); none
  /// when the wall layer covers that region (a box a few largest grains wide).
  std::optional<double> core_porosity;
  /// Porosity where u > 0.5 but farther than one largest diameter from a wall (-); none
  /// when the wall layer covers that region (the 10 mm box of NG Cu 2.5, grains to 2.7 mm).
  std::optional<double> shell_porosity;
  /// Within one largest diameter of a wall (-); none only if no sample point falls there.
  std::optional<double> wall_layer_porosity;
  double worst_overlap = 0.0;              ///< Largest overlap between two spheres (m).
  double worst_overlap_relative = 0.0;     ///< The same over the smaller radius of the pair (-).
  std::int64_t touching_pairs = 0;         ///< Pairs with |gap| <= 1e-7 (r_i + r_j) (-).
  double mean_coordination = 0.0;          ///< 2 * touching pairs / particles (-).
  double mean_abs_log_size_ratio = 0.0;    ///< Mean |ln(d_i/d_j)| over touching pairs (-).
  double size_distance_correlation = 0.0;  ///< Pearson correlation of d with |x| (-).
};

/// Measures `particles` in `container`. The profile and the core, shell and wall-layer
/// porosities sample `samples_per_axis`^3 points, one drawn uniformly within each cell of
/// a regular grid from a fixed seed (deterministic, unbiased for any arrangement of the
/// grains), into `shells` shells. Their statistical error is about
/// sqrt(n (1 - n) / points in the region): 0.003 for the core at the default 64.
PackingMeasures measurePacking(const ParticleSet& particles, const Container& container,
                               int shells = 10, int samples_per_axis = 64);

/// Normalised distance u of point `p` (m) from the container centre (0) to its walls (1).
double normalisedDistance(const Container& container, const Vec3& p);

}  // namespace soilfabric
