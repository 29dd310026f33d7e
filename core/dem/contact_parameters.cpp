#include "dem/contact_parameters.hpp"

#include <cmath>
#include <numbers>

namespace soilfabric::dem {

ContactParameters particleContact(const ContactSection& c) {
  return {c.kn, c.kt, c.gn, c.gt, c.mu, c.restitution, c.tension, c.beta, c.eta};
}

ContactParameters wallContact(const ContactSection& c) {
  const WallContactSection& w = c.wall;
  ContactParameters p = particleContact(c);
  p.kn = w.kn.value_or(p.kn);
  p.kt = w.kt.value_or(p.kt);
  p.gn = w.gn.value_or(p.gn);
  p.gt = w.gt.value_or(p.gt);
  p.mu = w.mu.value_or(p.mu);
  if (w.restitution) p.restitution = w.restitution;
  return p;
}

double normalDamping(const ContactParameters& p, double m_eff) {
  if (!p.restitution) return p.gn;
  const double e = *p.restitution;
  if (e >= 1.0) return 0.0;
  const double l2 = std::log(e) * std::log(e);
  return 2.0 * std::sqrt(l2 * p.kn / m_eff / (std::numbers::pi * std::numbers::pi + l2));
}

}  // namespace soilfabric::dem
