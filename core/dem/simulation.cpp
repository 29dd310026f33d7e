#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/simulation_detail.hpp"
#include "dem/simulation_thread_runs.hpp"
#include "dem/wall_contact.hpp"

namespace soilfabric::dem {

using detail::chunkedSum;
using detail::kParallelFrom;

namespace {

// Finiteness is checked every few steps: a NaN spreads to every neighbour within a few
// steps anyway, and the check costs a pass over all particles.
constexpr int kFiniteCheckEvery = 16;

void checkServo(const WallServo& servo, std::size_t wall) {
  const std::string where = "walls[" + std::to_string(wall) + "].servo";
  if (!(servo.gain > 0.0 && servo.gain <= 1.0)) {
    throw InputError::field(where + ".gain", formatShort(servo.gain),
                            "must be in (0, 1]: the fraction of the load error corrected per step");
  }
  if (!(servo.max_speed > 0.0) || !std::isfinite(servo.max_speed)) {
    throw InputError::field(where + ".max_speed", formatShort(servo.max_speed),
                            "must be a speed > 0 m/s");
  }
  if (!std::isfinite(servo.target_force)) {
    throw InputError::field(where + ".target_force", formatShort(servo.target_force),
                            "must be a finite force (N)");
  }
}

void checkWall(const Wall& wall, std::size_t w) {
  const std::string where = "walls[" + std::to_string(w) + "]";
  if (!wall.point.allFinite() || !wall.velocity.allFinite() ||
      !(std::abs(wall.normal.norm() - 1.0) < 1e-6)) {
    throw InputError::field(where, "point, normal, velocity",
                            "need a finite point and velocity and a unit normal (axis)");
  }
  if (!(wall.radius >= 0.0) || !std::isfinite(wall.radius)) {
    throw InputError::field(where + ".radius", formatShort(wall.radius),
                            "must be 0 (a plane) or a cylinder radius > 0 m");
  }
  if (wall.servo) {
    if (wall.cylinder()) {
      throw InputError::field(where + ".servo", "a cylinder wall",
                              "force control moves a plane along its normal: planes only");
    }
    checkServo(*wall.servo, w);
  }
}

}  // namespace

double stableTimeStep(const ParticleSet& particles, double k_max) {
  double m_min = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < particles.size(); ++i) m_min = std::min(m_min, particles.mass(i));
  return std::sqrt(2.0 * m_min / k_max);
}

Simulation::Simulation(const ParticleSet& particles, std::vector<Wall> walls,
                       const SimulationSettings& s)
    : settings_(s), p_(particles), walls_(std::move(walls)) {
  if (!(s.dt > 0.0) || !std::isfinite(s.dt)) {
    throw InputError::field("time.dt", formatShort(s.dt), "must be a time step > 0 s");
  }
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p_.radius[i] > 0.0) || !(p_.density[i] > 0.0) || !p_.position[i].allFinite()) {
      throw InputError::field("particles[" + std::to_string(i) + "]",
                              "radius " + formatShort(p_.radius[i]) + " m, density " +
                                  formatShort(p_.density[i]) + " kg/m^3",
                              "radius and density must be > 0 and the position finite");
    }
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) checkWall(walls_[w], w);
  orderByCell();
  setUpParticles();
  buildNeighbourList();
  refuseImpossibleStart();
  computeForces();
  driveServoWalls();
  energy_start_ = totalEnergy();
}

void Simulation::refuseImpossibleStart() const {
  const auto moves = [&](std::size_t i) { return p_.fixed[i] == 0; };
  for (const Pair& pr : pairs_) {
    const auto i = static_cast<std::size_t>(pr.i), j = static_cast<std::size_t>(pr.j);
    if (p_.position[i] != p_.position[j] || !(moves(i) || moves(j))) continue;
    const auto [a, b] = std::minmax(id_of_[i], id_of_[j]);
    throw InputError::field(
        "particles[" + std::to_string(a) + "] and particles[" + std::to_string(b) + "]",
        "the same centre",
        "two particles may not start at one point: their contact has no "
        "normal to push them apart along");
  }
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!moves(i)) continue;
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      // The centre's own clearance: below 0 it lies on the wall's far side.
      const double clearance = wallGap(walls_[w], p_.position[i], 0.0);
      if (clearance >= 0.0) continue;
      throw InputError::field(
          "particles[" + std::to_string(id_of_[i]) + "]",
          "centre " + formatShort(-clearance) + " m beyond walls[" + std::to_string(w) + "]",
          walls_[w].cylinder() ? "a free particle must start with its centre inside the cylinder"
                               : "a free particle must start with its centre on the side the "
                                 "wall's normal points to");
    }
  }
}

Simulation::Simulation(const SimulationCheckpoint& c, const SimulationSettings& s)
    : settings_(s), p_(c.particles), id_of_(c.id_of), walls_(c.walls) {
  const std::size_t n = p_.size(), slots = n * walls_.size(), m = c.pair_i.size();
  const bool fits = p_.consistent() && id_of_.size() == n && c.force.size() == n &&
                    c.torque.size() == n && c.wall_force.size() == walls_.size() &&
                    c.pair_j.size() == m && c.shear.size() == m && c.rolling.size() == m &&
                    c.wall_shear.size() == slots && c.wall_rolling.size() == slots &&
                    c.built_at.size() == n && s.dt > 0.0;
  if (!fits) throw InputError("checkpoint: its arrays do not fit together (a damaged file?)");
  for (std::size_t k = 0; k < m; ++k) {
    if (c.pair_i[k] < 0 || c.pair_j[k] < 0 || static_cast<std::size_t>(c.pair_i[k]) >= n ||
        static_cast<std::size_t>(c.pair_j[k]) >= n) {
      throw InputError("checkpoint: neighbour pair " + std::to_string(k) + " names particle " +
                       std::to_string(std::max(c.pair_i[k], c.pair_j[k])) + " of " +
                       std::to_string(n));
    }
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) checkWall(walls_[w], w);
  setUpParticles();
  force_ = c.force;
  torque_ = c.torque;
  wall_force_ = c.wall_force;
  pairs_.resize(m);
  for (std::size_t k = 0; k < m; ++k) pairs_[k] = {c.pair_i[k], c.pair_j[k]};
  shear_ = c.shear;
  if (features_.rolling) rolling_ = c.rolling;  // without the law, no rolling springs
  built_at_ = c.built_at;
  deriveListArrays();
  // The particles may already have moved up to half the skin since the list was built
  // (built_at_), and may move up to half of it more: twice the reach keeps every wall
  // they can touch before the next build. The springs come from the checkpoint's slots.
  buildWallList(2.0 * skin_, &c.wall_shear, &c.wall_rolling);
  energy_start_ = c.energy_start;
  wall_work_ = c.wall_work;
  wall_work_gross_ = c.wall_work_gross;
  time_ = c.time;
  steps_ = c.steps;
}

SimulationCheckpoint Simulation::checkpoint() const {
  SimulationCheckpoint c;
  c.particles = p_;
  c.id_of = id_of_;
  c.force = force_;
  c.torque = torque_;
  c.walls = walls_;
  c.wall_force = wall_force_;
  for (const Pair& pr : pairs_) {
    c.pair_i.push_back(pr.i);
    c.pair_j.push_back(pr.j);
  }
  c.shear = shear_;
  c.rolling = features_.rolling ? rolling_ : std::vector<Vec3>(pairs_.size(), Vec3::Zero());
  // Every particle-wall slot, as the file has them (entries only for the listed walls).
  const std::size_t walls = walls_.size();
  c.wall_shear.assign(p_.size() * walls, Vec3::Zero());
  c.wall_rolling.assign(p_.size() * walls, Vec3::Zero());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::int32_t e = wall_near_offset_[i]; e < wall_near_offset_[i + 1]; ++e) {
      const std::size_t slot = i * walls + wall_near_[static_cast<std::size_t>(e)];
      c.wall_shear[slot] = wall_shear_[static_cast<std::size_t>(e)];
      c.wall_rolling[slot] = wall_rolling_[static_cast<std::size_t>(e)];
    }
  }
  c.built_at = built_at_;
  c.energy_start = energy_start_;
  c.wall_work = wall_work_;
  c.wall_work_gross = wall_work_gross_;
  c.time = time_;
  c.steps = steps_;
  return c;
}

void Simulation::setUpParticles() {
  const std::size_t n = p_.size();
  mass_.resize(n);
  inv_mass_.resize(n);
  inv_inertia_.resize(n);
  double r_min = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < n; ++i) {
    mass_[i] = p_.mass(i);
    const bool fixed = p_.fixed[i] != 0;
    inv_mass_[i] = fixed ? 0.0 : 1.0 / mass_[i];
    inv_inertia_[i] = fixed ? 0.0 : 1.0 / (0.4 * mass_[i] * p_.radius[i] * p_.radius[i]);
    r_min = std::min(r_min, p_.radius[i]);
  }
  skin_ = n > 0 ? settings_.skin_fraction * r_min : 0.0;
  made_particle_restitution_ = settings_.particle.restitution;
  made_wall_restitution_ = settings_.wall.restitution;
  wall_gn_.resize(n);
  const NormalDamping wall_damping(settings_.wall);
  for (std::size_t i = 0; i < n; ++i) wall_gn_[i] = wall_damping(mass_[i]);
  features_ = contactFeatures(settings_);
  use_pair_kernel_ = settings_.vector_pairs && pairKernelAvailable();
  force_.assign(n, Vec3::Zero());
  torque_.assign(n, Vec3::Zero());
  wall_force_.assign(walls_.size(), Vec3::Zero());
  wall_contacts_.assign(walls_.size(), 0);
  wall_damping_.assign(walls_.size(), 0.0);
  wall_normal_sum_.assign(walls_.size(), 0.0);
  wall_near_offset_.assign(n + 1, 0);  // no wall entries until the first list build
  wall_near_.clear();
  wall_owner_.clear();
}

void Simulation::setWallVelocity(std::size_t w, const Vec3& v) {
  walls_.at(w).servo.reset();
  walls_[w].velocity = v;
}

void Simulation::setWallServo(std::size_t w, const WallServo& servo) {
  Wall controlled = walls_.at(w);
  controlled.servo = servo;
  checkWall(controlled, w);
  walls_[w].servo = servo;
  driveServoWalls();
}

void Simulation::driveServoWalls() {
  const double dt = settings_.dt;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Wall& wall = walls_[w];
    if (!wall.servo) continue;
    const WallServo& servo = *wall.servo;
    // An untouched wall approaches at full speed. Otherwise: how much the load changes in
    // one step per unit of wall speed is the contacts' springs times dt plus their
    // dashpots, which answer a speed change at once (leaving them out makes the loop
    // oscillate when damping is strong).
    const double response = settings_.wall.kn * wall_contacts_[w] * dt + wall_damping_[w];
    const double error = servo.target_force - wallLoad(w);
    const double speed = wall_contacts_[w] == 0 ? std::copysign(servo.max_speed, error)
                                                : servo.gain * error / response;
    wall.velocity = std::clamp(speed, -servo.max_speed, servo.max_speed) * wall.normal;
  }
}

double Simulation::unbalancedForceRatio() const {
  const std::size_t n = p_.size();
  std::vector<char> touching(n, 0);
  double fn_sum = 0.0;
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pair_overlap_[k] <= 0.0) continue;
    touching[static_cast<std::size_t>(pairs_[k].i)] = 1;
    touching[static_cast<std::size_t>(pairs_[k].j)] = 1;
    fn_sum += std::abs(pair_fn_[k]);
    ++contacts;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (auto e = static_cast<std::size_t>(wall_near_offset_[i]);
         e < static_cast<std::size_t>(wall_near_offset_[i + 1]); ++e) {
      if (wall_overlap_[e] <= 0.0) continue;
      touching[i] = 1;
      fn_sum += std::abs(wall_fn_[e]);
      ++contacts;
    }
  }
  double net = 0.0;
  std::size_t bodies = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (touching[i] == 0 || p_.fixed[i] != 0) continue;
    net += force_[i].norm();
    ++bodies;
  }
  if (contacts == 0 || bodies == 0 || fn_sum <= 0.0) return 0.0;
  return (net / static_cast<double>(bodies)) / (fn_sum / static_cast<double>(contacts));
}

std::size_t Simulation::particleContactCount() const {
  return static_cast<std::size_t>(
      std::count_if(pair_overlap_.begin(), pair_overlap_.end(), [](double o) { return o > 0.0; }));
}

double Simulation::totalEnergy() const {
  const double potential =
      settings_.gravity == Vec3::Zero() ? 0.0 : chunkedSum(p_.size(), [&](std::size_t i) {
        return p_.fixed[i] != 0 ? 0.0 : -mass_[i] * settings_.gravity.dot(p_.position[i]);
      });
  return kineticEnergy() + elasticEnergy() + potential;
}

void Simulation::setTimeStep(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError::field("time step", formatShort(dt), "must be > 0 s");
  }
  settings_.dt = dt;
}

StepStatus Simulation::step(std::int64_t count) {
  const double dt = settings_.dt;
  const std::size_t n = p_.size();
  const std::size_t runs = static_cast<std::size_t>(std::max(omp_get_max_threads(), 1));
  bool drifted = false;  // this step's drift done at the end of the last one
  for (std::int64_t s = 0; s < count; ++s) {
    // Each thread moves the particles whose forces it sums (forEachThreadRun's particle
    // split): their data stays in its core's cache.
    if (!drifted) {
      moved2_.assign(runs, 0.0);
      forEachThreadRun([&](const ThreadRun& run) { driftRun(run, dt); });
    }
    wall_force_before_ = wall_force_;
    for (Wall& w : walls_) w.point += dt * w.velocity;
    if (needsRebuild(*std::max_element(moved2_.begin(), moved2_.end()))) buildNeighbourList();
    // The checks below end the call when they fail, so the pair results are read only
    // after them and after the last step: only those steps keep them. The second
    // half-kick comes with the forces: walls and servos below read no particle velocity.
    const bool checked = (steps_ + 1) % kFiniteCheckEvery == 0 || s + 1 == count;
    // The next step's drift comes with the forces, unless the checks below (or the
    // caller, after the last step) read this step's velocities.
    drifted = !checked;
    if (drifted) moved2_.assign(runs, 0.0);
    computeForces(checked, 0.5 * dt, drifted ? dt : 0.0);
    // Work of the moving walls on the particles over the step (trapezoid rule: exact
    // for a force growing linearly, as when a wall first touches a particle).
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const double work =
          -0.5 * (wall_force_before_[w] + wall_force_[w]).dot(walls_[w].velocity) * dt;
      wall_work_ += work;
      wall_work_gross_ += std::abs(work);
    }
    driveServoWalls();
    time_ += dt;
    ++steps_;
    if (checked) {
      bool finite = true;
#pragma omp parallel for schedule(static) reduction(&& : finite) if (n > kParallelFrom)
      for (std::size_t i = 0; i < n; ++i)
        finite = finite && p_.position[i].allFinite() && p_.velocity[i].allFinite();
      for (std::size_t i = 0; !finite && i < n; ++i) {  // name the first bad particle
        if (!p_.position[i].allFinite() || !p_.velocity[i].allFinite()) {
          return {false, "state of particle " + std::to_string(id_of_[i]) +
                             " is not finite at t = " + formatShort(time_) + " s (step " +
                             std::to_string(steps_) +
                             "): the time step is likely too large for the stiffness, or "
                             "the particles started overlapping deeply"};
        }
      }
      // Damping only removes energy; growth beyond the work put in is an instability.
      const double energy = totalEnergy();
      // The allowance uses the gross wall work: a force jump within a step (a damped
      // contact opening as a servo-driven wall reverses) makes the trapezoid rule
      // inexact, but never by more than the work moved either way.
      const double allowed = 1.5 * (std::abs(energy_start_) + wall_work_gross_) + 1e-30;
      if (energy - energy_start_ - wall_work_ > allowed) {
        return {false,
                "energy grew from " + formatShort(energy_start_) + " J to " + formatShort(energy) +
                    " J without matching work input by t = " + formatShort(time_) + " s (step " +
                    std::to_string(steps_) + "): the time step " + formatShort(dt) +
                    " s is likely above the stable limit, or particles overlap deeply"};
      }
    }
  }
  return {};
}

void Simulation::driftRun(const ThreadRun& run, double dt) {
  double moved2 = 0.0;
  for (std::size_t i = run.first; i < run.last; ++i) {
    p_.velocity[i] += 0.5 * dt * inv_mass_[i] * force_[i];
    p_.angular_velocity[i] += 0.5 * dt * inv_inertia_[i] * torque_[i];
    p_.position[i] += dt * p_.velocity[i];
    moved2 = std::max(moved2, (p_.position[i] - built_at_[i]).squaredNorm());
  }
  moved2_[static_cast<std::size_t>(run.index)] = moved2;
}

double Simulation::kineticEnergy() const {
  return chunkedSum(p_.size(), [&](std::size_t i) {
    if (p_.fixed[i] != 0) return 0.0;
    const double inertia = 0.4 * mass_[i] * p_.radius[i] * p_.radius[i];
    return 0.5 * mass_[i] * p_.velocity[i].squaredNorm() +
           0.5 * inertia * p_.angular_velocity[i].squaredNorm();
  });
}

double Simulation::elasticEnergy() const {
  const double pairs = chunkedSum(pairs_.size(), [&](std::size_t k) {
    const double overlap = std::max(pair_overlap_[k], 0.0);  // not the carried-springs mark
    return 0.5 * settings_.particle.kn * overlap * overlap +
           0.5 * settings_.particle.kt * shear_[k].squaredNorm();
  });
  const double walls = chunkedSum(wall_overlap_.size(), [&](std::size_t s) {
    return 0.5 * settings_.wall.kn * wall_overlap_[s] * wall_overlap_[s] +
           0.5 * settings_.wall.kt * wall_shear_[s].squaredNorm();
  });
  return pairs + walls;
}

ParticleSet Simulation::state() const {
  ParticleSet out = p_;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const auto id = static_cast<std::size_t>(id_of_[i]);
    out.position[id] = p_.position[i];
    out.velocity[id] = p_.velocity[i];
    out.angular_velocity[id] = p_.angular_velocity[i];
    out.radius[id] = p_.radius[i];
    out.density[id] = p_.density[i];
    out.interval[id] = p_.interval[i];
    out.fabric[id] = p_.fabric[i];
    out.fixed[id] = p_.fixed[i];
  }
  return out;
}

std::vector<ContactRow> Simulation::contacts() const {
  std::vector<ContactRow> out;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pair_overlap_[k] <= 0.0) continue;
    const std::int32_t a = id_of_[static_cast<std::size_t>(pairs_[k].i)];
    const std::int32_t b = id_of_[static_cast<std::size_t>(pairs_[k].j)];
    // The tangential force is what the contact force has beside its normal part.
    const std::size_t i = static_cast<std::size_t>(pairs_[k].i),
                      j = static_cast<std::size_t>(pairs_[k].j);
    const Vec3 normal = (p_.position[i] - p_.position[j]).normalized();
    const double ft = (pair_result_[k].force - pair_fn_[k] * normal).norm();
    out.push_back({std::min(a, b), std::max(a, b), pair_fn_[k], ft, pair_overlap_[k]});
  }
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (auto slot = static_cast<std::size_t>(wall_near_offset_[i]);
         slot < static_cast<std::size_t>(wall_near_offset_[i + 1]); ++slot) {
      const std::size_t w = wall_near_[slot];
      if (wall_overlap_[slot] > 0.0) {
        const Vec3 normal = touchWall(walls_[w], p_.position[i], p_.radius[i]).normal;
        const double ft = (wall_particle_force_[slot] - wall_fn_[slot] * normal).norm();
        out.push_back({id_of_[i], -1 - static_cast<std::int32_t>(w), wall_fn_[slot], ft,
                       wall_overlap_[slot]});
      }
    }
  }
  // Particle pairs first, then walls, each by particle id (as documented).
  std::sort(out.begin(), out.end(), [](const ContactRow& x, const ContactRow& y) {
    const bool xw = x.b < 0, yw = y.b < 0;
    if (xw != yw) return !xw;
    if (x.a != y.a) return x.a < y.a;
    return xw ? x.b > y.b : x.b < y.b;
  });
  return out;
}

namespace {
template <typename T>
std::size_t bytesOf(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t Simulation::memoryBytes() const {
  std::size_t b = bytesOf(p_.position) + bytesOf(p_.velocity) + bytesOf(p_.angular_velocity) +
                  bytesOf(p_.radius) + bytesOf(p_.density) + bytesOf(p_.interval) +
                  bytesOf(p_.fabric) + bytesOf(p_.fixed);
  b += bytesOf(id_of_) + bytesOf(mass_) + bytesOf(inv_mass_) + bytesOf(inv_inertia_) +
       bytesOf(force_) + bytesOf(torque_) + bytesOf(wall_gn_) + bytesOf(built_at_) +
       bytesOf(second_offset_) + bytesOf(reach_up_to_);
  b += bytesOf(pairs_) + bytesOf(shear_) + bytesOf(rolling_) + bytesOf(pair_result_) +
       bytesOf(pair_rolling_moment_) + bytesOf(pair_fn_) + bytesOf(pair_overlap_) +
       bytesOf(pair_m_eff_) + bytesOf(pair_gn_) + bytesOf(second_pair_);
  b += bytesOf(wall_shear_) + bytesOf(wall_rolling_) + bytesOf(wall_fn_) + bytesOf(wall_overlap_) +
       bytesOf(wall_particle_force_) + bytesOf(wall_near_offset_) + bytesOf(wall_near_) +
       bytesOf(wall_owner_) + bytesOf(walls_built_at_) + bytesOf(candidates_) +
       bytesOf(candidates_built_at_);
  b += bytesOf(walls_) + bytesOf(wall_force_) + bytesOf(wall_contacts_) + bytesOf(wall_damping_) +
       bytesOf(wall_force_before_);
  b += kept_pairs_.capacityBytes() + wall_entries_.capacityBytes() + bytesOf(spare_springs_);
  return b;
}

}  // namespace soilfabric::dem
