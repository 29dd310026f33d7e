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

double restitutionWithoutTension(double zeta) {
  if (!(zeta > 0.0)) return 1.0;
  if (zeta < 1.0) {
    const double w = std::sqrt(1.0 - zeta * zeta);
    const double a = std::atan2(2.0 * zeta * w, 1.0 - 2.0 * zeta * zeta);
    return std::exp(-zeta * (std::numbers::pi - a) / w);
  }
  if (zeta == 1.0) return std::exp(-2.0);
  // Overdamped: overlap x = (e^{r1 t} - e^{r2 t}) / 2s per unit approach speed and unit
  // 1/omega; the force x + 2 zeta x' is zero at t_end, where the rebound speed is x / 2 zeta.
  const double s = std::sqrt(zeta * zeta - 1.0);
  const double r1 = -zeta + s, r2 = -zeta - s;
  const double t_end = std::log((1.0 + 2.0 * zeta * r2) / (1.0 + 2.0 * zeta * r1)) / (2.0 * s);
  return (std::exp(r1 * t_end) - std::exp(r2 * t_end)) / (2.0 * s) / (2.0 * zeta);
}

double dampingRatio(double e, bool tension) {
  if (!(e < 1.0)) return 0.0;
  const double l = std::log(e);
  if (tension) return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  // restitutionWithoutTension falls from 1 to 0 as zeta grows: bisection.
  double lo = 0.0, hi = 1.0;
  while (restitutionWithoutTension(hi) > e && hi < 1e12) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (restitutionWithoutTension(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

NormalDamping::NormalDamping(const ContactParameters& p)
    : kn_(p.kn), gn_(p.gn), from_restitution_(p.restitution.has_value()), tension_(p.tension) {
  if (!from_restitution_) return;
  const double e = *p.restitution;
  // Each branch of operator() needs only its own constant.
  if (tension_) {
    log2_e_ = e < 1.0 ? std::log(e) * std::log(e) : 0.0;
  } else {
    ratio_ = dampingRatio(e, false);
  }
}

double NormalDamping::operator()(double m_eff) const {
  if (!from_restitution_) return gn_;
  if (tension_) {
    // Gn = 2 sqrt(ln^2 e Kn / m_eff / (pi^2 + ln^2 e)), the method's formula (exact here).
    return 2.0 * std::sqrt(log2_e_ * kn_ / m_eff / (std::numbers::pi * std::numbers::pi + log2_e_));
  }
  return 2.0 * ratio_ * std::sqrt(kn_ / m_eff);
}

double normalDamping(const ContactParameters& p, double m_eff) { return NormalDamping(p)(m_eff); }

}  // namespace soilfabric::dem
