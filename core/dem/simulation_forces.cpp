// The Simulation's forces: the linear contact law, the force loops instantiated per
// contact feature set, and the wall totals.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include <omp.h>

#include "dem/pair_kernel.hpp"
#include "dem/rolling_resistance.hpp"
#include "dem/simulation.hpp"
#include "dem/simulation_detail.hpp"
#include "dem/simulation_thread_runs.hpp"
#include "dem/wall_contact.hpp"

namespace soilfabric::dem {

using detail::chunkCount;
using detail::kChunk;
using detail::kParallelFrom;

namespace {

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

}  // namespace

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

void Simulation::computeForces(bool keep_pair_results, double kick_dt, double drift_dt) {
  // One instantiation per combination of features, chosen once per step.
  using Kernel = void (Simulation::*)(bool, double, double);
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
                  (f.gravity ? 1 : 0)])(keep_pair_results, kick_dt, drift_dt);
}

std::int64_t Simulation::firstPairOf(std::size_t i) const {
  const auto at = std::partition_point(pairs_.begin(), pairs_.end(), [&](const Pair& p) {
    return static_cast<std::size_t>(p.i) < i;
  });
  return at - pairs_.begin();
}

template <bool Friction, bool Damping, bool Rolling, bool Gravity>
void Simulation::computeForcesFor(bool keep_pair_results, double kick_dt, double drift_dt) {
  const std::size_t n = p_.size();
  const double dt = settings_.dt;
  const ContactParameters& pp = settings_.particle;
  // Each thread owns a run of particles and the pairs whose first particle is in it (the
  // list is sorted by it), and the pair loop (scalar, or the AVX-512 kernel) adds each
  // pair's force to both particles at once (Newton's third law), from the last pair down.
  // Every particle so sums its pairs in reverse list order, with one thread or many, to
  // the bit (identicalForOneTwoAndFourThreads):
  // - a run's tail, from its first particle with a partner in a later run, comes first;
  //   a partner there gets nothing, and its owner adds the tail's results to it when it
  //   is done with its own pairs: those pairs (their first particles in earlier runs) come
  //   last in its sums;
  // - so no thread waits, as a rule: a tail is its run's first work, and the later runs'
  //   last. (Forward order made a thread wait for the run before it, and a scheme with a
  //   barrier after the tails was no faster.)
  const bool kernel = Friction && Damping && use_pair_kernel_;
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
                                .force = doubles(force_),
                                .torque = doubles(torque_),
                                .second_below = static_cast<std::int64_t>(n),
                                .kn = pp.kn,
                                .kt = pp.kt,
                                .gt = pp.gt,
                                .mu = pp.mu,
                                .dt = dt,
                                .kr = pp.beta * pp.kt,
                                .eta_mu = pp.eta * pp.mu,
                                .tension = pp.tension,
                                .keep = keep_pair_results,
                                .rolling = Rolling,
                                .rolling_active = Rolling && pp.beta > 0.0};
  // The pairs [first, last), from the last down: their springs, their forces added to
  // both particles (to the second only below second_below), and their results kept
  // (store).
  const auto pairRun = [&](std::int64_t first, std::int64_t last, std::size_t second_below,
                           bool store) {
    if (kernel) {
      PairKernelArrays run = arrays;
      run.second_below = static_cast<std::int64_t>(second_below);
      run.keep = store;
      pairKernel(run, first, last);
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
    for (std::int64_t k = last - 1; k >= first; --k) {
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
          if (Rolling) rolling[kk].setZero();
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
      if (store || j >= second_below) {  // another run adds the latter
        results[kk] = result;
        pair_fn[kk] = c.fn;
      }
      force[i] += result.force;
      if (Friction) torque[i] -= radius[i] * result.lever;
      if (Rolling) torque[i] += rolling_moment;
      if (j >= second_below) continue;
      force[j] -= result.force;
      if (Friction) torque[j] -= radius[j] * result.lever;
      if (Rolling) torque[j] -= rolling_moment;
    }
  };
  // The particles [first, last): the earlier runs' pairs (before pair `begin`) of which
  // they are the second particle, added to their sums last, where reverse list order has
  // them.
  const auto addEarlierRuns = [&](std::size_t first, std::size_t last, std::int64_t begin) {
    for (std::size_t i = first; i < last; ++i) {
      const std::int32_t from = second_offset_[i];
      // Listed in increasing order: the earlier runs' pairs come first.
      std::int32_t to = from;
      while (to < second_offset_[i + 1] && second_pair_[static_cast<std::size_t>(to)] < begin) ++to;
      for (std::int32_t e = to - 1; e >= from; --e) {
        const auto k = static_cast<std::size_t>(second_pair_[static_cast<std::size_t>(e)]);
        // An apart pair's result is zero (cleared when it parted), and subtracting +0
        // changes no bit: the overlap, which would tell, is not read, so its lines stay
        // with the core that writes them every step.
        const PairResult& r = pair_result_[k];
        force_[i] -= r.force;
        if (Friction) torque_[i] -= p_.radius[i] * r.lever;
        if (Rolling) torque_[i] -= pair_rolling_moment_[k];
      }
    }
  };
  const ContactParameters& wp = settings_.wall;
  const std::size_t walls = walls_.size();
  // Particle i's wall slots [first, last): their forces added to its sums.
  const auto addWalls = [&](std::size_t i, std::int32_t first, std::int32_t last) {
    Vec3 f = force_[i], t = torque_[i];
    for (std::int32_t e = first; e < last; ++e) {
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
  };
  // The particles [first, last): their walls' forces added, and the step's second
  // half-kick while their sums are at hand (the same operations as a pass of its own).
  const auto particleRun = [&](std::size_t first, std::size_t last) {
    // Plain pointers, as in the pair loop: the stores cannot move the arrays.
    const std::int32_t* near = wall_near_offset_.data();
    const Vec3 *force = force_.data(), *torque = torque_.data();
    Vec3 *velocity = p_.velocity.data(), *spin = p_.angular_velocity.data();
    const double *inv_mass = inv_mass_.data(), *inv_inertia = inv_inertia_.data();
    const double kick = kick_dt;
    for (std::size_t i = first; i < last; ++i) {
      if (near[i] != near[i + 1]) addWalls(i, near[i], near[i + 1]);
      if (kick > 0.0) {
        velocity[i] += kick * inv_mass[i] * force[i];
        spin[i] += kick * inv_inertia[i] * torque[i];
      }
    }
  };
  // A run's tail: from its first particle with a partner at or beyond its end.
  const auto tailOf = [&](std::size_t first, std::size_t last) {
    return static_cast<std::size_t>(
        std::partition_point(reach_up_to_.begin() + static_cast<std::ptrdiff_t>(first),
                             reach_up_to_.begin() + static_cast<std::ptrdiff_t>(last),
                             [&](std::int32_t j) {  // -1: no partner yet
                               return j < 0 || static_cast<std::size_t>(j) < last;
                             }) -
        reach_up_to_.begin());
  };
  const int max_runs = std::max(omp_get_max_threads(), 1);
  std::vector<std::atomic<bool>> tail_done(static_cast<std::size_t>(max_runs));
  for (std::atomic<bool>& done : tail_done) done.store(false, std::memory_order_relaxed);
  const auto ownRun = [&](const ThreadRun& run) {
    for (std::size_t i = run.first; i < run.last; ++i) {
      force_[i] = Gravity ? Vec3(mass_[i] * settings_.gravity) : Vec3(Vec3::Zero());
      torque_[i].setZero();
    }
    const std::int64_t begin = firstPairOf(run.first),
                       tail = firstPairOf(tailOf(run.first, run.last)), end = firstPairOf(run.last);
    pairRun(tail, end, run.last, keep_pair_results);
    tail_done[static_cast<std::size_t>(run.index)].store(true, std::memory_order_release);
    pairRun(begin, tail, run.last, keep_pair_results);
    if (run.index > 0) {
      for (int r = 0; r < run.index; ++r) {
        while (!tail_done[static_cast<std::size_t>(r)].load(std::memory_order_acquire))
          std::this_thread::yield();
      }
      addEarlierRuns(run.first, run.last, begin);
    }
    particleRun(run.first, run.last);
    // No other run reads these particles any more: the earlier runs' tails, the only
    // readers, are done (waited for above).
    if (drift_dt > 0.0) driftRun(run, drift_dt);
  };
  forEachThreadRun(ownRun);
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

}  // namespace soilfabric::dem
