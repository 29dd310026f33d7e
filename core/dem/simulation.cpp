#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <omp.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/rolling_resistance.hpp"
#include "dem/simulation_detail.hpp"
#include "dem/wall_contact.hpp"

namespace soilfabric::dem {

using detail::chunkCount;
using detail::chunkedSum;
using detail::kChunk;
using detail::kParallelFrom;

namespace {

// Finiteness is checked every few steps: a NaN spreads to every neighbour within a few
// steps anyway, and the check costs a pass over all particles.
constexpr int kFiniteCheckEvery = 16;

struct ContactForce {
  Vec3 force = Vec3::Zero();  // on the first body (N)
  double fn = 0.0;            // normal force, > 0 pushes apart (N)
};

// The linear law for one contact. n points from the second body to the first, v_rel is
// the first body's contact-point velocity relative to the second's, `shear` the
// tangential spring (updated in place).
// Friction and Damping are known at compile time (ContactFeatures): a scene without them
// does not pay for their arithmetic.
template <bool Friction, bool Damping>
[[gnu::always_inline]] inline ContactForce linearContact(const Vec3& n, double overlap,
                                                         const Vec3& v_rel, double m_eff, double gn,
                                                         const ContactParameters& p, double dt,
                                                         Vec3& shear) {
  ContactForce out;
  const double vn = v_rel.dot(n);
  double fn = p.kn * overlap;
  if constexpr (Damping) fn -= gn * m_eff * vn;
  if (!p.tension && fn < 0.0) fn = 0.0;
  if constexpr (!Friction) {
    out.force = fn * n;
    out.fn = fn;
    return out;
  }
  const Vec3 vt = v_rel - vn * n;
  // Keep the spring in the tangent plane as the contact rotates, at its length.
  const double length2 = shear.squaredNorm();
  shear -= shear.dot(n) * n;
  const double projected2 = shear.squaredNorm();
  if (projected2 > 0.0) shear *= std::sqrt(length2 / projected2);
  shear += vt * dt;
  const Vec3 damping = Damping ? Vec3(-p.gt * m_eff * vt) : Vec3(Vec3::Zero());
  Vec3 ft = -p.kt * shear + damping;
  const double cap = p.mu * std::abs(fn);
  // Squared, so a sticking contact needs no square root.
  const double magnitude2 = ft.squaredNorm();
  if (magnitude2 > cap * cap) {
    // Sliding: the force sits on the Coulomb limit and the spring shrinks to match it.
    ft *= cap / std::sqrt(magnitude2);
    if (p.kt > 0.0) shear = -(ft - damping) / p.kt;
  }
  out.force = fn * n + ft;
  out.fn = fn;
  return out;
}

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
  rolling_ = c.rolling;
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
  c.rolling = rolling_;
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

ContactFeatures contactFeatures(const SimulationSettings& s) {
  if (!s.specialise) return ContactFeatures{true, true, true, true};
  ContactFeatures f{false, false, false, false};
  for (const ContactParameters* p : {&s.particle, &s.wall}) {
    f.friction = f.friction || p->mu > 0.0;  // with kt = 0 the viscous part still acts
    // A restitution of 1 means no normal damping, as gn = 0 does.
    const bool normal = p->restitution ? *p->restitution < 1.0 : p->gn != 0.0;
    f.damping = f.damping || normal || p->gt != 0.0;
    f.rolling = f.rolling || (p->beta > 0.0 && p->kt > 0.0 && p->mu > 0.0 && p->eta > 0.0);
  }
  f.gravity = s.gravity != Vec3::Zero();
  return f;
}

void Simulation::computeForces(bool keep_pair_results) {
  // One instantiation per combination of features, chosen once per step.
  using Kernel = void (Simulation::*)(bool);
  static constexpr Kernel kernels[16] = {
      &Simulation::computeForcesFor<false, false, false, false>,
      &Simulation::computeForcesFor<false, false, false, true>,
      &Simulation::computeForcesFor<false, false, true, false>,
      &Simulation::computeForcesFor<false, false, true, true>,
      &Simulation::computeForcesFor<false, true, false, false>,
      &Simulation::computeForcesFor<false, true, false, true>,
      &Simulation::computeForcesFor<false, true, true, false>,
      &Simulation::computeForcesFor<false, true, true, true>,
      &Simulation::computeForcesFor<true, false, false, false>,
      &Simulation::computeForcesFor<true, false, false, true>,
      &Simulation::computeForcesFor<true, false, true, false>,
      &Simulation::computeForcesFor<true, false, true, true>,
      &Simulation::computeForcesFor<true, true, false, false>,
      &Simulation::computeForcesFor<true, true, false, true>,
      &Simulation::computeForcesFor<true, true, true, false>,
      &Simulation::computeForcesFor<true, true, true, true>,
  };
  const ContactFeatures& f = features_;
  (this->*kernels[(f.friction ? 8 : 0) + (f.damping ? 4 : 0) + (f.rolling ? 2 : 0) +
                  (f.gravity ? 1 : 0)])(keep_pair_results);
}

template <typename... Phases>
void Simulation::forEachThreadRun(Phases&&... phases) {
  const int team = omp_get_max_threads();
  shares_.use(team);
  const std::size_t n = p_.size();
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    // A smaller team than planned (nested, limited) splits evenly and measures nothing.
    const bool planned = threads == team;
    const std::size_t first = planned ? shares_.bound(t, n) : n * t / threads,
                      last = planned ? shares_.bound(t + 1, n) : n * (t + 1) / threads;
    double busy = 0.0;
    bool after_first = false;
    const auto run = [&](auto& phase) {
      if (after_first) {
#pragma omp barrier
      }
      after_first = true;
      const double start = omp_get_wtime();
      phase(first, last);
      busy += omp_get_wtime() - start;
    };
    (run(phases), ...);
    if (planned) shares_.record(t, busy);
  }
  shares_.rebalance();
}

std::int64_t Simulation::firstPairOf(std::size_t i) const {
  const auto at = std::partition_point(pairs_.begin(), pairs_.end(), [&](const Pair& p) {
    return static_cast<std::size_t>(p.i) < i;
  });
  return at - pairs_.begin();
}

template <bool Friction, bool Damping, bool Rolling, bool Gravity>
void Simulation::computeForcesFor(bool keep_pair_results) {
  const std::size_t n = p_.size();
  const double dt = settings_.dt;
  const ContactParameters& pp = settings_.particle;
  const auto m = static_cast<std::int64_t>(pairs_.size());
  // On one thread the pair loop (scalar, or the AVX-512 kernel) adds each pair's force to
  // both particles at once (Newton's third law), which saves the particle loop's gather. The pairs
  // are taken in list order, the order in which the gather visits a particle's pairs, so the sums
  // are bit for bit the same as with several threads (identicalForOneTwoAndFourThreads).
  const bool kernel = Friction && Damping && use_pair_kernel_;
  const bool scatter = n <= kParallelFrom || omp_get_max_threads() == 1;
  const bool keep = !scatter || keep_pair_results;
  if (scatter) {
    for (std::size_t i = 0; i < n; ++i) {
      force_[i] = Gravity ? Vec3(mass_[i] * settings_.gravity) : Vec3(Vec3::Zero());
      torque_[i].setZero();
    }
  }
  // Vec3 is three doubles, PairResult six and Pair two ints, without padding (the
  // kernel reads them as such).
  static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(PairResult) == 2 * sizeof(Vec3) &&
                sizeof(Pair) == 2 * sizeof(std::int32_t));
  const auto doubles = [](auto& v) { return reinterpret_cast<double*>(v.data()); };
  const PairKernelArrays arrays{.pairs = reinterpret_cast<const std::int32_t*>(pairs_.data()),
                                .position = doubles(p_.position),
                                .velocity = doubles(p_.velocity),
                                .spin = doubles(p_.angular_velocity),
                                .radius = p_.radius.data(),
                                .m_eff = pair_m_eff_.data(),
                                .gn = pair_gn_.data(),
                                .shear = doubles(shear_),
                                .rolling_spring = doubles(rolling_),
                                .overlap = pair_overlap_.data(),
                                .fn = pair_fn_.data(),
                                .result = doubles(pair_result_),
                                .rolling_moment = doubles(pair_rolling_moment_),
                                .force = scatter ? doubles(force_) : nullptr,
                                .torque = scatter ? doubles(torque_) : nullptr,
                                .kn = pp.kn,
                                .kt = pp.kt,
                                .gt = pp.gt,
                                .mu = pp.mu,
                                .dt = dt,
                                .kr = pp.beta * pp.kt,
                                .eta_mu = pp.eta * pp.mu,
                                .tension = pp.tension,
                                .keep = keep,
                                .rolling = Rolling,
                                .rolling_active = Rolling && pp.beta > 0.0};
  // The pairs [first, last): their forces, springs and (when kept) results.
  const auto pairRun = [&](std::int64_t first, std::int64_t last) {
    if (kernel) {
      pairKernel(arrays, first, last);
      return;
    }
    // Plain pointers: the stores to forces and springs cannot then be taken to move the
    // arrays the loop reads (through this), so their addresses stay in registers.
    const Pair* pairs = pairs_.data();
    const Vec3 *position = p_.position.data(), *velocity = p_.velocity.data(),
               *spin = p_.angular_velocity.data();
    const double *radius = p_.radius.data(), *pair_m_eff = pair_m_eff_.data(),
                 *pair_gn = pair_gn_.data();
    Vec3 *force = force_.data(), *torque = torque_.data(), *shear = shear_.data(),
         *rolling = rolling_.data(), *moments = pair_rolling_moment_.data();
    double *pair_overlap = pair_overlap_.data(), *pair_fn = pair_fn_.data();
    PairResult* results = pair_result_.data();
    // Local copies for the same reason: a store through a double* could otherwise be
    // the law's stiffness or the step.
    const ContactParameters law = pp;
    const double step = dt;
    const bool add_both = scatter, store = keep;
    for (std::int64_t k = first; k < last; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const auto i = static_cast<std::size_t>(pairs[kk].i),
                 j = static_cast<std::size_t>(pairs[kk].j);
      const Vec3 d = position[i] - position[j];
      const double reach = radius[i] + radius[j];
      const double distance2 = d.squaredNorm();
      // Apart (no square root needed to tell), or centres coinciding (no normal).
      const bool apart = !(distance2 < reach * reach) || distance2 <= 0.0;
      const double distance = apart ? 0.0 : std::sqrt(distance2);
      const double overlap = reach - distance;
      if (apart || overlap <= 0.0) {
        // A pair that did not touch at its last computation has its results and springs
        // zero already (carried springs are marked, see deriveListArrays): most listed
        // pairs stay apart, and rewriting them every step is memory traffic for nothing.
        if (pair_overlap[kk] != 0.0) {
          shear[kk].setZero();
          rolling[kk].setZero();
          results[kk] = PairResult{};
          if (Rolling) moments[kk].setZero();
          pair_fn[kk] = pair_overlap[kk] = 0.0;
        }
        continue;
      }
      const Vec3 normal = d / distance;  // from j to i
      const Vec3 arm_i = -radius[i] * normal, arm_j = radius[j] * normal;
      const Vec3 v_rel =
          (velocity[i] + spin[i].cross(arm_i)) - (velocity[j] + spin[j].cross(arm_j));
      const double m_eff = pair_m_eff[kk];
      const ContactForce c = linearContact<Friction, Damping>(normal, overlap, v_rel, m_eff,
                                                              pair_gn[kk], law, step, shear[kk]);
      PairResult result;
      result.force = c.force;
      Vec3 rolling_moment = Vec3::Zero();
      if (Rolling && law.beta > 0.0) {
        const double r_eff = radius[i] * radius[j] / (radius[i] + radius[j]);
        rolling_moment = rollingMoment(normal, spin[i] - spin[j], r_eff, c.fn, law.beta * law.kt,
                                       law.eta * law.mu, step, rolling[kk]);
      }
      // Both torques from one vector: arm_i x t = -r_i (n x t), arm_j x (-t) = -r_j (n x t).
      // Without friction there is no tangential force: the lever stays zero, as set.
      if constexpr (Friction) result.lever = normal.cross(c.force - c.fn * normal);
      if (Rolling) moments[kk] = rolling_moment;
      pair_overlap[kk] = overlap;
      if (store) {
        results[kk] = result;
        pair_fn[kk] = c.fn;
      }
      if (add_both) {
        force[i] += result.force;
        if (Friction) torque[i] -= radius[i] * result.lever;
        if (Rolling) torque[i] += rolling_moment;
        force[j] -= result.force;
        if (Friction) torque[j] -= radius[j] * result.lever;
        if (Rolling) torque[j] -= rolling_moment;
      }
    }
  };
  const ContactParameters& wp = settings_.wall;
  const std::size_t walls = walls_.size();
  // The particles [first, last): their pairs' forces gathered, their walls' added.
  const auto particleRun = [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      Vec3 f = scatter   ? force_[i]
               : Gravity ? Vec3(mass_[i] * settings_.gravity)
                         : Vec3(Vec3::Zero());
      Vec3 t = scatter ? torque_[i] : Vec3(Vec3::Zero());
      // Fixed order: the pairs of i as listed (added above when scattering), then the walls.
      for (std::int32_t e = scatter ? incidence_offset_[i + 1] : incidence_offset_[i];
           e < incidence_offset_[i + 1]; ++e) {
        // i is the pair's first particle (code k) or its second (~k), which takes the
        // reaction. Adding (-1 x) is subtracting x, to the bit: no branch to mispredict.
        const std::int32_t code = incidence_pair_[static_cast<std::size_t>(e)];
        const auto k = static_cast<std::size_t>(code >= 0 ? code : ~code);
        const double side = code >= 0 ? 1.0 : -1.0;
        const PairResult& r = pair_result_[k];
        f += side * r.force;
        if (Friction) t -= p_.radius[i] * r.lever;
        if (Rolling) t += side * pair_rolling_moment_[k];
      }
      for (std::int32_t e = wall_near_offset_[i]; e < wall_near_offset_[i + 1]; ++e) {
        const auto slot = static_cast<std::size_t>(e);
        const Wall& wall = walls_[wall_near_[slot]];
        const WallTouch touch = touchWall(wall, p_.position[i], p_.radius[i]);
        const double overlap = touch.overlap;
        if (overlap <= 0.0) {
          // Most particles touch no wall: their slots are zero already (cleared when they
          // last let go; springs may come from a checkpoint), so only an opening contact is.
          const bool springs = (Friction && wall_shear_[slot] != Vec3::Zero()) ||
                               (Rolling && wall_rolling_[slot] != Vec3::Zero());
          if (wall_overlap_[slot] != 0.0 || springs) {
            wall_shear_[slot].setZero();
            wall_rolling_[slot].setZero();
            wall_fn_[slot] = wall_overlap_[slot] = 0.0;
            wall_particle_force_[slot].setZero();
          }
          continue;
        }
        const Vec3& normal = touch.normal;
        const Vec3 arm = -p_.radius[i] * normal;
        const Vec3 v_rel = p_.velocity[i] + p_.angular_velocity[i].cross(arm) - wall.velocity;
        const ContactForce c = linearContact<Friction, Damping>(
            normal, overlap, v_rel, mass_[i], wall_gn_[i], wp, dt, wall_shear_[slot]);
        f += c.force;
        if (Friction) t += arm.cross(c.force - c.fn * normal);
        if (Rolling && wp.beta > 0.0) {
          t += rollingMoment(normal, p_.angular_velocity[i], p_.radius[i], c.fn, wp.beta * wp.kt,
                             wp.eta * wp.mu, dt, wall_rolling_[slot]);
        }
        wall_fn_[slot] = c.fn;
        wall_overlap_[slot] = overlap;
        wall_particle_force_[slot] = c.force;
      }
      force_[i] = f;
      torque_[i] = t;
    }
  };
  if (n > kParallelFrom && !scatter) {
    forEachThreadRun([&](std::size_t first,
                         std::size_t last) { pairRun(firstPairOf(first), firstPairOf(last)); },
                     particleRun);
  } else {
    pairRun(0, m);
    particleRun(0, n);
  }
  // Wall totals: per chunk of particles (in internal order) then over the chunks in
  // order, so the sums are the same for any thread count; only touching slots add. A
  // chunk's slots are one run of the wall list (it is in particle order), so only the
  // listed slots are visited, not every particle.
  const std::size_t chunks = chunkCount(n);
  wall_partial_.assign(chunks * walls, WallTotals{});
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::size_t c = 0; c < chunks; ++c) {
    WallTotals* totals = wall_partial_.data() + c * walls;  // no walls: an empty array
    const auto first = static_cast<std::size_t>(wall_near_offset_[c * kChunk]);
    const auto end = static_cast<std::size_t>(wall_near_offset_[std::min(n, (c + 1) * kChunk)]);
    for (std::size_t slot = first; slot < end; ++slot) {
      if (!(wall_overlap_[slot] > 0.0)) continue;
      const std::size_t w = wall_near_[slot];
      const auto i = static_cast<std::size_t>(wall_owner_[slot]);
      totals[w].force -= wall_particle_force_[slot];
      totals[w].normal += wall_fn_[slot];
      ++totals[w].contacts;
      totals[w].damping += wall_gn_[i] * mass_[i];
    }
  }
  std::fill(wall_force_.begin(), wall_force_.end(), Vec3::Zero());
  std::fill(wall_contacts_.begin(), wall_contacts_.end(), 0);
  std::fill(wall_damping_.begin(), wall_damping_.end(), 0.0);
  std::fill(wall_normal_sum_.begin(), wall_normal_sum_.end(), 0.0);
  for (std::size_t c = 0; c < chunks; ++c) {
    for (std::size_t w = 0; w < walls; ++w) {
      const WallTotals& t = wall_partial_[c * walls + w];
      wall_force_[w] += t.force;
      wall_normal_sum_[w] += t.normal;
      wall_contacts_[w] += t.contacts;
      wall_damping_[w] += t.damping;
    }
  }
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
  const bool parallel = n > kParallelFrom && omp_get_max_threads() > 1;
  for (std::int64_t s = 0; s < count; ++s) {
    // Each thread moves the particles it computes the forces of (forEachThreadRun):
    // their data stays in its core's cache.
    const auto kickAndDrift = [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i) {
        p_.velocity[i] += 0.5 * dt * inv_mass_[i] * force_[i];
        p_.angular_velocity[i] += 0.5 * dt * inv_inertia_[i] * torque_[i];
        p_.position[i] += dt * p_.velocity[i];
      }
    };
    const auto kick = [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i) {
        p_.velocity[i] += 0.5 * dt * inv_mass_[i] * force_[i];
        p_.angular_velocity[i] += 0.5 * dt * inv_inertia_[i] * torque_[i];
      }
    };
    if (parallel) {
      forEachThreadRun(kickAndDrift);
    } else {
      kickAndDrift(0, n);
    }
    wall_force_before_ = wall_force_;
    for (Wall& w : walls_) w.point += dt * w.velocity;
    if (needsRebuild()) buildNeighbourList();
    // The checks below end the call when they fail, so the pair results are read only
    // after them and after the last step: only those steps keep them.
    const bool checked = (steps_ + 1) % kFiniteCheckEvery == 0 || s + 1 == count;
    computeForces(checked);
    // Work of the moving walls on the particles over the step (trapezoid rule: exact
    // for a force growing linearly, as when a wall first touches a particle).
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const double work =
          -0.5 * (wall_force_before_[w] + wall_force_[w]).dot(walls_[w].velocity) * dt;
      wall_work_ += work;
      wall_work_gross_ += std::abs(work);
    }
    driveServoWalls();
    if (parallel) {
      forEachThreadRun(kick);
    } else {
      kick(0, n);
    }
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
       bytesOf(incidence_offset_);
  b += bytesOf(pairs_) + bytesOf(shear_) + bytesOf(rolling_) + bytesOf(pair_result_) +
       bytesOf(pair_rolling_moment_) + bytesOf(pair_fn_) + bytesOf(pair_overlap_) +
       bytesOf(pair_m_eff_) + bytesOf(pair_gn_) + bytesOf(incidence_pair_);
  b += bytesOf(wall_shear_) + bytesOf(wall_rolling_) + bytesOf(wall_fn_) + bytesOf(wall_overlap_) +
       bytesOf(wall_particle_force_) + bytesOf(wall_near_offset_) + bytesOf(wall_near_) +
       bytesOf(wall_owner_) + bytesOf(walls_built_at_);
  b += bytesOf(walls_) + bytesOf(wall_force_) + bytesOf(wall_contacts_) + bytesOf(wall_damping_) +
       bytesOf(wall_force_before_);
  return b;
}

}  // namespace soilfabric::dem
