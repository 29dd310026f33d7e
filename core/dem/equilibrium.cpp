#include "dem/equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric::dem {

namespace {

void checkPiston(const Piston& piston, const Simulation& sim) {
  const std::string where = "piston";
  if (piston.wall >= sim.walls().size() || sim.walls()[piston.wall].cylinder()) {
    throw InputError::field(where + ".wall", std::to_string(piston.wall),
                            "must be the index of a plane wall of the simulation (0 to " +
                                std::to_string(sim.walls().size()) + " - 1)");
  }
  const auto positive = [&](const char* name, double value, const char* what) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError::field(where + "." + name, formatShort(value),
                              std::string("must be ") + what + " > 0");
    }
  };
  positive("load", piston.load, "a force (N)");
  positive("mass", piston.mass, "a mass (kg)");
  positive("max_speed", piston.max_speed, "a speed (m/s)");
  if (!(piston.max_travel > 0.0)) {
    throw InputError::field(where + ".max_travel", formatShort(piston.max_travel),
                            "must be a distance > 0 m (or infinite)");
  }
}

// The piston as one more degree of freedom of the minimiser: its speed along the wall's
// normal (> 0 advances into the particles) and the net force on it.
class PistonState {
 public:
  PistonState(const Piston& piston, const Simulation& sim)
      : p_(piston), start_(sim.walls()[piston.wall].point) {}

  double netForce(const Simulation& sim) const { return p_.load - sim.wallLoad(p_.wall); }
  double power(const Simulation& sim) const { return netForce(sim) * speed_; }
  bool balanced(const Simulation& sim, double tolerance) const {
    return std::abs(netForce(sim)) <= tolerance * p_.load;
  }
  // FIRE's mixing for this degree of freedom alone: its speed kept, turned to the force.
  void steer(const Simulation& sim, double alpha) {
    speed_ = (1.0 - alpha) * speed_ + alpha * std::abs(speed_) * std::copysign(1.0, netForce(sim));
  }
  void stop() { speed_ = 0.0; }
  // Newton's law over the next `interval` (s), the speed capped so that the wall lands on
  // its travel limit rather than passing it. Returns false once it is there.
  bool advance(Simulation& sim, double interval) {
    const Wall& wall = sim.walls()[p_.wall];
    const double remaining = p_.max_travel - (wall.point - start_).dot(wall.normal);
    if (std::isfinite(p_.max_travel) && remaining <= 1e-9 * p_.max_travel) {
      sim.setWallVelocity(p_.wall, Vec3::Zero());
      return false;
    }
    speed_ += netForce(sim) / p_.mass * interval;
    speed_ = std::clamp(speed_, -p_.max_speed, std::min(p_.max_speed, remaining / interval));
    sim.setWallVelocity(p_.wall, speed_ * wall.normal);
    return true;
  }

 private:
  Piston p_;
  Vec3 start_;
  double speed_ = 0.0;
};

}  // namespace

EquilibriumResult relaxToEquilibrium(Simulation& sim, const EquilibriumTarget& target) {
  // FIRE's published defaults (N_min, f_alpha, alpha_start); the time step stays fixed,
  // since the engine's step is already near the lightest grain's limit.
  constexpr int kSteerEvery = 5;      // steps between updates: an update is up to four passes
  constexpr int kCheckEvery = 10;     // updates between equilibrium checks
  constexpr int kPositiveBefore = 5;  // N_min
  constexpr double kAlphaStart = 0.1, kAlphaShrink = 0.99;
  std::optional<PistonState> piston;
  if (target.piston) {
    checkPiston(*target.piston, sim);
    piston.emplace(*target.piston, sim);
  }
  constexpr double kDtGrow = 1.1, kDtShrink = 0.5;  // f_inc, f_dec
  const double dt_start = sim.dt();
  const double dt_max = std::max(target.max_dt, dt_start);
  // However the run ends, the simulation gets its own step back.
  struct RestoreTimeStep {
    Simulation& sim;
    double dt;
    ~RestoreTimeStep() { sim.setTimeStep(dt); }
  } restore{sim, dt_start};
  // And its own damping.
  struct RestoreDamping {
    Simulation& sim;
    bool changed;
    ~RestoreDamping() {
      if (changed) sim.setNormalRestitution(std::nullopt);
    }
  } restore_damping{sim, target.restitution.has_value()};
  if (target.restitution) sim.setNormalRestitution(target.restitution);
  EquilibriumResult out;
  double alpha = kAlphaStart;
  int positive = 0;
  const auto done = [&] {
    return (out.unbalanced_force < target.unbalanced_force &&
            (!piston || piston->balanced(sim, target.unbalanced_force))) ||
           (target.elastic_energy > 0.0 && sim.elasticEnergy() <= target.elastic_energy);
  };
  out.unbalanced_force = sim.unbalancedForceRatio();
  if (piston && !piston->advance(sim, kSteerEvery * sim.dt())) out.piston_stopped = true;
  while (out.steps < target.max_steps && !out.piston_stopped) {
    if (done()) {
      out.reached = true;
      break;
    }
    for (int update = 0; update < kCheckEvery && !out.piston_stopped; ++update) {
      out.status = sim.step(kSteerEvery);
      out.steps += kSteerEvery;
      if (!out.status.ok) return out;
      const double power = sim.power() + (piston ? piston->power(sim) : 0.0);
      if (power > 0.0) {
        sim.steerAlongForces(alpha);
        if (piston) piston->steer(sim, alpha);
        if (++positive > kPositiveBefore) {
          alpha *= kAlphaShrink;
          if (sim.dt() < dt_max) sim.setTimeStep(std::min(dt_max, kDtGrow * sim.dt()));
        }
      } else {
        sim.stopParticles();
        if (piston) piston->stop();
        alpha = kAlphaStart;
        positive = 0;
        if (sim.dt() > dt_start) sim.setTimeStep(std::max(dt_start, kDtShrink * sim.dt()));
      }
      if (piston && !piston->advance(sim, kSteerEvery * sim.dt())) out.piston_stopped = true;
    }
    out.unbalanced_force = sim.unbalancedForceRatio();
    if (target.on_check) target.on_check(sim, out.unbalanced_force);
    if (target.cancel != nullptr && target.cancel->load()) {
      out.cancelled = true;
      return out;
    }
  }
  out.reached = done();
  sim.stopParticles();
  if (piston) sim.setWallVelocity(target.piston->wall, Vec3::Zero());
  return out;
}

}  // namespace soilfabric::dem
