#pragma once
/// \file
/// Discrete element simulation of spheres, plane walls and cylinder walls with the linear contact
/// law (normal spring-dashpot, incremental tangential spring with Coulomb cap), velocity Verlet
/// integration and a Verlet neighbour list. Forces are summed per particle in a fixed order, so
/// results are identical for any number of OpenMP threads. Rolling resistance as in
/// rolling_resistance.hpp. A guard stops the run when the state stops being finite or the energy
/// grows beyond the work put in (gravity, moving walls).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/ordered_parts.hpp"
#include "dem/thread_shares.hpp"
#include "model/contact_set.hpp"
#include "model/particle_set.hpp"

namespace soilfabric::dem {

/// Force control of a wall (a servo): at every step the wall moves along its normal at
///   v = clamp(gain (F_target - F) / (K dt + C), -max_speed, max_speed),
/// F the normal load the particles put on it (N), K the summed normal stiffness of its
/// contacts (N/m), C their summed dashpot coefficients (N s/m); a wall touching nothing
/// moves at max_speed towards the target.
/// K dt + C is the load change per step per unit of wall speed, so with the particles at
/// rest the load error shrinks by the factor (1 - gain) per step: 0 < gain < 1 converges
/// without overshoot, gain >= 2 diverges. Particle inertia lowers the usable gain; 0.1-0.3
/// is robust.
struct WallServo {
  double target_force = 0.0;  ///< Normal load to hold (N), > 0 presses on the particles.
  double gain = 0.2;          ///< Fraction of the load error corrected per step (-), (0, 1].
  double max_speed = 0.1;     ///< Speed limit of the wall (m/s), > 0.
  bool operator==(const WallServo&) const = default;
};

/// A rigid wall: a plane (radius 0), particles on the side its unit normal points to, or
/// the inside of a cylinder (radius > 0) whose axis passes through `point` along `normal`,
/// particles within `radius` of the axis (the curved side of a cylindrical cell).
struct Wall {
  Vec3 point = Vec3::Zero();  ///< A point of the plane, or of the cylinder's axis (m).
  Vec3 normal =
      Vec3::UnitZ();  ///< Plane: unit normal towards the particles; cylinder: unit axis (-).
  Vec3 velocity = Vec3::Zero();  ///< Wall velocity (m/s); set by the servo when there is one.
  std::optional<WallServo>
      servo;            ///< Force control (planes only); none: the wall keeps `velocity`.
  double radius = 0.0;  ///< 0: a plane; > 0: the cylinder's inner radius (m).
  bool cylinder() const { return radius > 0.0; }
  bool operator==(const Wall&) const = default;
};

/// What a scene's contacts need, known when the simulation starts: the force loop is
/// instantiated for exactly these (a scene without friction or rolling resistance does
/// not pay for them). Results are the same as with every feature on.
struct ContactFeatures {
  bool friction = true;  ///< Some contact has mu > 0.
  bool damping = true;   ///< Some contact has normal or tangential damping.
  bool rolling = true;   ///< Some contact has rolling resistance (beta, kt, mu, eta > 0).
  bool gravity = true;   ///< Gravity is not zero.
};

struct SimulationSettings {
  ContactParameters particle;   ///< Particle-particle law.
  ContactParameters wall;       ///< Particle-wall law.
  Vec3 gravity = Vec3::Zero();  ///< m/s^2
  double dt = 0.0;              ///< Time step (s), > 0.
  /// Verlet skin as a fraction of the smallest radius: pairs closer than r_i + r_j + skin
  /// are listed; the list is rebuilt when a particle has moved half the skin.
  double skin_fraction = 0.2;
  /// false: the force loop computes every feature whatever the scene uses (for checking
  /// that the specialised loops give the same results, and for measuring their gain).
  bool specialise = true;
  /// true: the frictional, damped pair law runs eight pairs at a time with AVX-512 where
  /// the processor has it (pair_kernel.hpp; the same bits as the scalar loop). false: the
  /// scalar loop everywhere (for checking that, and for measuring the gain).
  bool vector_pairs = true;
};

/// The features the contacts of `settings` use (all of them when specialise is false).
ContactFeatures contactFeatures(const SimulationSettings& settings);

/// Everything a Simulation carries from one step to the next, in its internal (cell)
/// order: a run resumed from it continues bit for bit as if never stopped.
struct SimulationCheckpoint {
  ParticleSet particles;                     ///< Internal order: position, velocity, ... (SI).
  std::vector<std::int32_t> id_of;           ///< Particle id of each internal index.
  std::vector<Vec3> force, torque;           ///< Of the last step (N, N m), for the next half kick.
  std::vector<Wall> walls;                   ///< Where they are, how they move, their servos.
  std::vector<Vec3> wall_force;              ///< Of the last step (N), for the wall work.
  std::vector<std::int32_t> pair_i, pair_j;  ///< The Verlet list (internal indices).
  std::vector<Vec3> shear, rolling;          ///< Its tangential and rolling springs (m).
  std::vector<Vec3> wall_shear, wall_rolling;  ///< Per particle and wall (m).
  std::vector<Vec3> built_at;                  ///< Positions at the last list build (m).
  double energy_start = 0.0, wall_work = 0.0, wall_work_gross = 0.0;  ///< J, for the guard
  double time = 0.0;                                                  ///< s
  std::int64_t steps = 0;
  bool operator==(const SimulationCheckpoint&) const = default;
};

/// Outcome of step().
struct StepStatus {
  bool ok = true;
  std::string message;  ///< Why the run stopped (time, particle, likely cause).
};

class Simulation {
 public:
  /// Takes the particles' position, velocity, angular velocity, radius, density and fixed
  /// flags. Throws InputError if a particle has radius or density <= 0 or the step is not > 0,
  /// if two particles (not both fixed) share a centre, or if a free particle's centre lies
  /// beyond a wall (behind a plane, outside a cylinder).
  Simulation(const ParticleSet& particles, std::vector<Wall> walls, const SimulationSettings& s);
  /// Resumes the run `checkpoint` was taken from; `s` must be the settings it ran with.
  /// Throws InputError if the checkpoint's arrays do not fit together.
  Simulation(const SimulationCheckpoint& checkpoint, const SimulationSettings& s);
  /// The state to resume from (see SimulationCheckpoint).
  SimulationCheckpoint checkpoint() const;

  /// Advances `n` steps. Stops early, with ok = false, if the state stops being finite or
  /// the total energy (kinetic, elastic, gravitational) exceeds 1.5 times its start plus
  /// the work done by moving walls: a numerical instability, not physics.
  StepStatus step(std::int64_t n);

  double time() const { return time_; }  ///< s
  std::int64_t stepCount() const { return steps_; }
  double dt() const { return settings_.dt; }  ///< s
  /// Changes the time step for the following steps (s, > 0; for minimisers, which adapt
  /// it). The caller answers for its stability. Throws InputError otherwise.
  void setTimeStep(double dt);
  /// Translational plus rotational kinetic energy (J).
  double kineticEnergy() const;
  /// Energy stored in the normal and tangential springs (J).
  double elasticEnergy() const;
  /// The particle state now (same order and ids as given).
  ParticleSet state() const;
  /// Contacts with overlap > 0 now, particle pairs first (a < b) then walls, in id order.
  std::vector<ContactRow> contacts() const;
  const std::vector<Wall>& walls() const { return walls_; }
  /// Sum of the forces of every particle on wall w (N), from the last step.
  Vec3 wallForce(std::size_t w) const { return wall_force_[w]; }
  /// Normal load of the particles on wall w (N), > 0 when they press on it; for a cylinder
  /// the sum of its contacts' normal forces (their vector sum is about zero).
  double wallLoad(std::size_t w) const {
    return walls_[w].cylinder() ? wall_normal_sum_[w] : 0.0 - wall_force_[w].dot(walls_[w].normal);
  }
  /// Number of particles touching wall w now.
  int wallContactCount(std::size_t w) const { return wall_contacts_[w]; }
  /// Sets wall w's velocity (m/s) from the next step on; removes its servo.
  void setWallVelocity(std::size_t w, const Vec3& v);
  /// Puts wall w under force control (see WallServo) from the next step on.
  void setWallServo(std::size_t w, const WallServo& servo);
  /// Mean net force on the particles that touch anything, over the mean normal force of
  /// the contacts (-): 0 in static equilibrium, whatever loose particles fly about; 0 with
  /// no contacts at all.
  double unbalancedForceRatio() const;
  /// Number of particle-particle contacts with overlap > 0 now.
  std::size_t particleContactCount() const;
  /// Power of the forces of the last step on the free particles, sum of F_i . v_i (W):
  /// > 0 while they move the way the forces push them (downhill in energy).
  double power() const;
  /// Turns the free particles' velocities towards their accelerations (the mixing step of
  /// the FIRE minimiser, Bitzek et al. 2006, in mass-weighted coordinates):
  /// v_i <- (1 - alpha) v_i + alpha (|u| / |g|) F_i / m_i, with |u|^2 = sum m v^2 and
  /// |g|^2 = sum F^2 / m over the free particles. The kinetic energy never grows; for
  /// equal masses this is v <- (1 - alpha) v + alpha |v| F / |F|. Rotations are left
  /// alone. alpha in [0, 1].
  void steerAlongForces(double alpha);
  /// Sets every particle's velocity and angular velocity to zero.
  void stopParticles();
  /// Replaces the normal damping of every particle and wall contact by the one that gives
  /// restitution `e` (in (0, 1]), or, with no value, restores the laws the simulation was
  /// made with. Springs, friction and the contacts' histories are untouched, and so is
  /// any static equilibrium: for minimisers that damp the path only. Throws InputError for
  /// e outside (0, 1].
  void setNormalRestitution(std::optional<double> e);
  /// Gives back the storage the list builds keep from one build to the next (about 35
  /// bytes per listed pair), for a caller about to gather large results after its last
  /// step: the peak is then what a build or the results need, not both. A later build
  /// allocates it again.
  void releaseListScratch();
  /// Heap memory held by the simulation's arrays (bytes): particle state and per-particle
  /// work arrays, the Verlet list with its histories, and the wall contacts.
  std::size_t memoryBytes() const;

 private:
  struct Pair {
    std::int32_t i, j;
  };
  void setUpParticles();  // masses, skin, damping, features and zeroed work arrays
  void buildNeighbourList();
  // The pairs (i < j, sorted) whose gap is below `extra` (m), by a grid search.
  std::vector<Pair> searchPairs(double extra) const;
  // Whether candidates_ still hold every pair within the skin.
  bool candidatesCover() const;
  // Throws InputError for a start no run can make sense of: two particles (not both
  // fixed) at one centre, or a free particle's centre beyond a wall.
  void refuseImpossibleStart() const;
  // wall_near_* and the wall entries from the positions now: walls with a gap below
  // `reach` (m) or an open contact, springs carried over from the old entries (or, when
  // given, from per-slot arrays of n * walls, slot i * walls + w: a checkpoint's).
  void buildWallList(double reach, const std::vector<Vec3>* slot_shear = nullptr,
                     const std::vector<Vec3>* slot_rolling = nullptr);
  void deriveListArrays();  // per-pair masses and damping, and the lists by particle, from pairs_
  // springs[k] for the new list kept_pairs_ from the old one pairs_ (zero for a pair not
  // in it), through spare_springs_.
  void carrySprings(std::vector<Vec3>& springs);
  void listPairsBySecond();  // second_offset_, second_pair_ and reach_up_to_ from pairs_
  // keep_pair_results: whether pair_result_ and pair_fn_ must hold this computation's
  // contacts afterwards. The pair loop adds the forces itself, so only the steps after
  // which they may be read need them (and the pairs whose second particle is another
  // thread's), which spares most of its stores.
  // kick_dt: when > 0, each particle's velocities are then kicked by its new force and
  // torque over that time (s), in the same pass (the step's second half-kick).
  // drift_dt: when > 0 (with kick_dt), each run then starts the next step on its particles
  // (driftRun over that time, s) in the same parallel region: the next step needs no
  // region and no barrier of its own for it. Only when nothing reads the velocities before
  // the next step's forces.
  void computeForces(bool keep_pair_results = true, double kick_dt = 0.0, double drift_dt = 0.0);
  template <bool Friction, bool Damping, bool Rolling, bool Gravity>
  void computeForcesFor(bool keep_pair_results, double kick_dt, double drift_dt);
  // Whether a particle or wall has moved far enough since the last build to need a new
  // list; `moved2` is the largest squared particle displacement since then (m^2).
  bool needsRebuild(double moved2) const;
  // On several threads: each thread runs `work` (a callable taking a ThreadRun) on its
  // own run of particles; the runs follow the threads' measured speeds (shares_, on the
  // time `work` took). Below kParallelFrom particles, or on one thread, `work` runs on one
  // run of all particles.
  template <typename Work>
  void forEachThreadRun(Work&& work);
  // One thread's run of particles, [first, last), and where all the runs are: run r is
  // [bounds[r], bounds[r + 1]).
  struct ThreadRun {
    std::size_t first, last;
    int index;
    std::span<const std::size_t> bounds;
  };
  // A step's first half-kick (from force_ and torque_) and drift over dt (s) of the run's
  // particles; moved2_[run.index] becomes their largest squared displacement since the
  // last list build.
  void driftRun(const ThreadRun& run, double dt);
  // The first listed pair whose first particle is i or later (pairs_ is sorted by i).
  std::int64_t firstPairOf(std::size_t i) const;
  void driveServoWalls();

  void orderByCell();

  SimulationSettings settings_;
  std::optional<double> made_particle_restitution_, made_wall_restitution_;  // as constructed
  ThreadShares shares_;              // each thread's run of particles
  bool use_pair_kernel_ = false;     // the AVX-512 pair law (pair_kernel.hpp) runs the pairs
  ContactFeatures features_;         // what the force loop computes, from settings_ and damping
  ParticleSet p_;                    // in cell order (memory locality), not id order
  std::vector<std::int32_t> id_of_;  // particle id of each internal index
  std::vector<double> mass_, inv_mass_, inv_inertia_;
  std::vector<Vec3> force_, torque_;
  std::vector<Wall> walls_;
  std::vector<Vec3> wall_force_;
  std::vector<int> wall_contacts_;       // particles touching each wall
  std::vector<double> wall_damping_;     // summed dashpot coefficients of its contacts (N s/m)
  std::vector<double> wall_normal_sum_;  // summed normal forces of its contacts (N)
  struct WallTotals {                    // one chunk of particles' share of a wall's sums
    Vec3 force = Vec3::Zero();
    double normal = 0.0, damping = 0.0;
    int contacts = 0;
  };
  std::vector<WallTotals> wall_partial_;  // per chunk and wall, reused every step

  // Verlet list, its tangential histories and per-pair results.
  std::vector<Pair> pairs_;
  std::vector<Vec3> shear_;    // tangential spring per pair (m)
  std::vector<Vec3> rolling_;  // rolling spring per pair (m), only when rolling is on
  struct PairResult {  // what a later run adds to its particles, side by side (one memory read)
    Vec3 force = Vec3::Zero();  // on i (N)
    Vec3 lever = Vec3::Zero();  // n x tangential force (N); torques -r (n x t)
  };
  std::vector<PairResult> pair_result_;
  std::vector<Vec3> pair_rolling_moment_;  // on i (N m), only when rolling is on
  std::vector<double> pair_fn_, pair_overlap_;
  std::vector<double> pair_m_eff_, pair_gn_;  // effective mass (kg) and normal damping (1/s)
  std::vector<double> wall_gn_;               // normal damping of each particle on a wall (1/s)
  // second_pair_[second_offset_[i] ..]: the pairs whose second particle is i, in list
  // order (CSR), for the fixed-order sums of several threads.
  std::vector<std::int32_t> second_offset_, second_pair_;
  std::vector<std::int32_t> reach_up_to_;  // largest second particle of the pairs of 0..i
  // A list build's scratch, kept between builds (see OrderedParts): the pairs within the
  // skin, and the springs of the new list while the old one is still read.
  OrderedParts<Pair> kept_pairs_;
  std::vector<Vec3> spare_springs_;
  // Walls each particle may touch before the next list build (gap below the skin), in
  // wall order (CSR): most particles are far from every wall and skip the wall loop.
  std::vector<std::int32_t> wall_near_offset_;
  std::vector<std::uint8_t> wall_near_;
  std::vector<std::int32_t> wall_owner_;  // the particle of each entry of wall_near_
  std::vector<Vec3> walls_built_at_;      // wall points at the last list build (m)
  // Wall contacts: one entry per listed (particle, wall), index e of wall_near_.
  std::vector<Vec3> wall_shear_, wall_rolling_;
  std::vector<double> wall_fn_, wall_overlap_;
  std::vector<Vec3> wall_particle_force_;
  struct WallEntry {  // one entry of the wall list while it is built
    Vec3 shear, rolling, force;
    double fn, overlap;
    std::int32_t owner;
    std::uint8_t wall;
  };
  OrderedParts<WallEntry> wall_entries_;  // kept between builds, as kept_pairs_
  std::vector<Vec3> built_at_;            // positions at the last list build
  // Per thread, the largest squared displacement since then of its particles (m^2).
  std::vector<double> moved2_;
  double skin_ = 0.0;
  // The pairs with a gap below kCandidateSkins skins when last searched, and the
  // positions then: each list build keeps those within the skin, until a particle has
  // moved too far for them to hold every such pair (candidatesCover).
  static constexpr double kCandidateSkins = 5.0;
  std::vector<Pair> candidates_;
  std::vector<Vec3> candidates_built_at_;
  double totalEnergy() const;            // kinetic + elastic + gravitational potential (J)
  double energy_start_ = 0.0;            // totalEnergy() at the start (J)
  double wall_work_ = 0.0;               // work done on the particles by moving walls (J)
  double wall_work_gross_ = 0.0;         // the same with every step's work counted positive (J)
  std::vector<Vec3> wall_force_before_;  // wall forces of the previous step (N)
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

/// The largest stable step for the lightest particle: sqrt(2 m_min / k_max) (s), i.e.
/// 2 sqrt(m_eff / k) for a contact of the two lightest particles.
double stableTimeStep(const ParticleSet& particles, double k_max);

}  // namespace soilfabric::dem
