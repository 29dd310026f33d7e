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
  std::optional<double> restitution;  ///< Replaces gn pair by pair when set (-).
  bool tension = false;               ///< Whether the damped normal force may pull.
  double beta = 0.12;  ///< Rolling stiffness factor, Kr = beta Kt (-); 0 turns rolling off.
  double eta = 1.0;    ///< Rolling moment cap factor, eta mu |Fn| R_eff (-).
};

/// Particle-particle parameters of a scene.
ContactParameters particleContact(const ContactSection& c);
/// Particle-wall parameters: the scene's `contact.wall` values, the particle ones where unset.
ContactParameters wallContact(const ContactSection& c);

/// Normal damping Gn (1/s) for a pair of effective mass `m_eff` (kg): `gn`, or from the
/// restitution coefficient e: Gn = 2 sqrt(ln^2 e Kn / m_eff / (pi^2 + ln^2 e)), exact for the
/// linear spring-dashpot when the force may pull.
double normalDamping(const ContactParameters& p, double m_eff);

}  // namespace soilfabric::dem
