#pragma once
/// \file
/// Parameters of the linear contact law (method.md, section 3) for one kind of contact
/// (particle-particle or particle-wall), and the pair-wise normal damping.

#include <optional>

#include "scene/scene.hpp"

namespace soilfabric::dem {

struct ContactParameters {
  double kn = 2.0e7;  ///< Normal stiffness (N/m).
  double kt = 2.0e7;  ///< Tangential stiffness (N/m).
  double gn = 1.6e4;  ///< Normal damping per effective mass (1/s); unused with restitution.
  double gt = 0.8e4;  ///< Tangential damping per effective mass (1/s).
  double mu = 0.5;    ///< Coulomb friction coefficient (-).
  std::optional<double> restitution;  ///< Collision restitution; replaces gn when set (-).
  bool tension = false;               ///< Whether the damped normal force may pull.
  double beta = 0.12;  ///< Rolling stiffness factor, Kr = beta Kt (-); 0 turns rolling off.
  double eta = 1.0;    ///< Rolling moment cap factor, eta mu |Fn| R_eff (-).
};

/// Particle-particle parameters of a scene.
ContactParameters particleContact(const ContactSection& c);
/// Particle-wall parameters: the scene's `contact.wall` values, the particle ones where unset.
ContactParameters wallContact(const ContactSection& c);

/// Restitution of a binary collision under the linear law without tension (the normal
/// force clamped at zero), at damping ratio zeta = Gn / (2 sqrt(Kn / m_eff)) >= 0 (-).
/// The contact ends when the force reaches zero, before the overlap closes, so the
/// rebound is faster than the textbook exp(-zeta pi / sqrt(1 - zeta^2)) (Schwager and
/// Poeschel 2007): e = exp(-zeta (pi - a) / w), w = sqrt(1 - zeta^2),
/// a = atan2(2 zeta w, 1 - 2 zeta^2), below critical damping; exp(-2) at it; above it,
/// still positive, from the overdamped motion.
double restitutionWithoutTension(double zeta);

/// The damping ratio zeta = Gn / (2 sqrt(Kn / m_eff)) (-) at which a binary collision
/// rebounds with restitution e in (0, 1): with tension -ln e / sqrt(pi^2 + ln^2 e),
/// without it the inverse of restitutionWithoutTension. Independent of the masses.
double dampingRatio(double e, bool tension);

/// The normal damping Gn (1/s) of one contact law for pairs of any effective mass: `gn`,
/// or the damping that gives the restitution e exactly for the law as it acts (with or
/// without tension). The conversion is solved once, here, not per pair.
class NormalDamping {
 public:
  explicit NormalDamping(const ContactParameters& p);
  /// Gn (1/s) for a pair of effective mass `m_eff` (kg); a wall contact's is the grain's.
  double operator()(double m_eff) const;

 private:
  double kn_ = 0.0;  // N/m
  double gn_ = 0.0;  // the law's gn, without restitution (1/s)
  bool from_restitution_ = false;
  bool tension_ = false;
  double log2_e_ = 0.0;  // ln^2 e, for the textbook formula, with tension (-)
  double ratio_ = 0.0;   // damping ratio, without tension (-)
};

/// NormalDamping(p)(m_eff), for a single pair.
double normalDamping(const ContactParameters& p, double m_eff);

}  // namespace soilfabric::dem
