#include "packing/column_densification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.hpp"
#include "common/log_progress.hpp"
#include "dem/container_walls.hpp"
#include "dem/equilibrium.hpp"
#include "dem/simulation.hpp"

namespace soilfabric {

namespace {

// The relaxation is geometric: only the final positions matter, so its law is chosen for
// speed and is scale-free, set by a reference grain of mean radius and mean mass.
struct Relaxation {
  double kn = 0.0;              // N/m, any value: times and loads scale with it
  double push_stress = 0.0;     // Pa: the top wall's load while pushing
  double release_stress = 0.0;  // Pa: its load while the grains come to rest
  double max_speed = 0.0;       // m/s
  double dt = 0.0;              // s: FIRE's starting step
  double max_dt = 0.0;          // s: the longest step FIRE may grow to
};

Relaxation relaxationFor(const ParticleSet& ps) {
  double r_sum = 0.0, m_sum = 0.0, m_min = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double m = ps.mass(i);
    r_sum += ps.radius[i];
    m_sum += m;
    m_min = std::min(m_min, m);
  }
  const double n = static_cast<double>(ps.size());
  const double d_ref = 2.0 * r_sum / n, m_ref = m_sum / n;
  Relaxation r;
  r.kn = 1.0e6;
  // A load that presses grains together by about 1e-4 of a diameter: enough to slide them
  // past each other, small enough that nothing is deformed.
  r.push_stress = 1.0e-4 * r.kn / d_ref;
  r.release_stress = 1.0e-3 * r.push_stress;
  // A few percent of the grain-scale wave speed: fast, yet the grains keep up.
  r.max_speed = 0.02 * d_ref * std::sqrt(r.kn / m_ref);
  // A fifth of sqrt(m/k) for the lightest grain (the stable limit is sqrt(2 m / k)), its
  // mass raised first (raiseLightGrains). Giving every grain the mean mass would allow a
  // larger step, but lightens the coarse grains that touch many fines, and made wide
  // gradings unstable (energy growing within 20 steps for WG Cu 3.5).
  r.dt = 0.2 * std::sqrt(m_min / r.kn);
  // FIRE grows the step while the grains run downhill and halves it when they overshoot.
  // A fixed 0.3 sqrt(m/k) takes as few steps, but 0.4 already leaves a few grains
  // rattling with no end (docs/benchmarks.md); 1.5 times the start, adapted, is safe.
  r.max_dt = 1.5 * r.dt;
  return r;
}

// Only the end state of the relaxation counts, so the grains' inertia is free: grains
// lighter than one of the mean diameter are given its mass (by raising their density).
// The step is set by the lightest grain and no grain becomes lighter, so the step grows
// by sqrt(m_floor / m_min) with the same margin: 1.6-1.9 times fewer steps on the
// presets (docs/packing.md).
void raiseLightGrains(ParticleSet& ps) {
  double r_sum = 0.0, rho_sum = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    r_sum += ps.radius[i];
    rho_sum += ps.density[i];
  }
  const double n = static_cast<double>(ps.size());
  const double r_ref = r_sum / n;
  const double floor = (rho_sum / n) * (4.0 / 3.0) * std::numbers::pi * r_ref * r_ref * r_ref;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double m = ps.mass(i);
    if (m < floor) ps.density[i] *= floor / m;
  }
}

dem::SimulationSettings settingsFor(const Relaxation& r) {
  dem::ContactParameters law;
  law.kn = r.kn;
  law.kt = r.kn;
  law.gt = 0.0;
  law.mu = 0.0;            // frictionless: grains slide into the densest state the grading allows
  law.beta = 0.0;          // no rolling resistance
  law.restitution = 0.25;  // strongly damped: collisions lose 94 % of their energy
  dem::SimulationSettings s;
  s.particle = law;
  s.wall = law;
  s.dt = r.dt;
  return s;
}

// Grain bottoms to tops along z.
std::pair<double, double> zExtent(const ParticleSet& ps) {
  double bottom = std::numeric_limits<double>::max(), top = -bottom;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    bottom = std::min(bottom, ps.position[i].z() - ps.radius[i]);
    top = std::max(top, ps.position[i].z() + ps.radius[i]);
  }
  return {bottom, top};
}

}  // namespace

ColumnDensification densifyColumn(ParticleSet& ps, const Container& container,
                                  const DensificationControl& control) {
  ColumnDensification out;
  if (ps.empty()) return out;
  const auto [bottom, top] = zExtent(ps);
  out.height_before = out.height_after = top - bottom;
  const double target = container.extent().z();
  if (out.height_before <= target) return out;
  out.applied = true;

  // The side walls: the container's, moved out where a grain pokes through; the base
  // under the column's lowest grain, the top on its highest.
  dem::CellBounds cell = dem::cellBounds(ps, container);
  cell.lo.z() = bottom;
  const bool cylinder = cell.radius > 0.0;
  const double area = cell.area();
  const double goal = bottom + target;  // where the top wall is to end

  ParticleSet start = ps;
  raiseLightGrains(start);
  const Relaxation law = relaxationFor(start);
  std::fill(start.velocity.begin(), start.velocity.end(), Vec3::Zero());
  std::fill(start.angular_velocity.begin(), start.angular_velocity.end(), Vec3::Zero());
  std::vector<dem::Wall> walls = dem::cellWalls(cell);
  const std::size_t kTop = dem::topWallIndex(walls.size());
  dem::Simulation sim(start, std::move(walls), settingsFor(law));

  // Equilibrium: the compaction's own criterion (stop.unbalanced_force). The step limit is
  // a safety net, seven times the default scene's push.
  constexpr double kEquilibriumRatio = 0.01;
  constexpr std::int64_t kPushSteps = 300000;
  constexpr std::int64_t kLiveEvery = 1000;      // steps between live views
  constexpr double kReleasedEnergy = 1e-6;       // of the elastic energy after the push
  constexpr std::int64_t kReleaseSteps = 20000;  // safety net

  // Push and settle in one minimisation: the top wall is a free piston under push_stress
  // (dem::Piston), and FIRE moves it and the grains together until they carry its load in
  // static equilibrium (jammed) or it lands on the goal. A stress servo creeps: its speed
  // is bounded by the springs of the grains it touches, which give way, so the pushed
  // grains were still moving at the end and had to be settled after it.
  // The piston's mass is the column's: a tenth of it chattered on the top grains and never
  // settled; the column's mass and three times it settle alike (docs/packing.md).
  double column_mass = 0.0;
  for (std::size_t i = 0; i < start.size(); ++i) column_mass += start.mass(i);
  const double travel = top - goal;
  dem::EquilibriumTarget push;
  push.unbalanced_force = kEquilibriumRatio;
  push.max_steps = kPushSteps;
  push.max_dt = law.max_dt;
  push.cancel = control.cancel;
  push.piston = dem::Piston{kTop, law.push_stress * area, column_mass, law.max_speed, travel};
  // Progress: the piston's share of the travel, and once the grains carry nearly all of
  // its load, the way of both equilibrium measures (the unbalanced force ratio and the
  // piston's load error) down to the target on a log scale, the slower of the two (a
  // jammed column stops short of the goal and spends about half its steps there; by the
  // ratio alone the bar stood at 100 % for the last sixth of the run), never going back.
  double shown = 0.0;
  push.on_check = [&](const dem::Simulation& now, double ratio) {
    const double remaining = now.walls()[kTop].point.z() - goal;
    double done = std::clamp(1.0 - remaining / travel, 0.0, 1.0);
    const double load_error = std::abs(1.0 - now.wallLoad(kTop) / push.piston->load);
    if (ratio > 0.0 && load_error <= 0.1)
      done = std::max(done, std::min(logProgress(ratio, 1.0, kEquilibriumRatio),
                                     logProgress(load_error, 1.0, kEquilibriumRatio)));
    shown = std::max(shown, done);
    if (control.progress) control.progress(shown);
    if (control.live && now.stepCount() % kLiveEvery == 0) control.live(now.state());
  };
  const dem::EquilibriumResult pushed = dem::relaxToEquilibrium(sim, push);
  out.steps = pushed.steps;
  if (!pushed.status.ok) {
    throw Error("densifying the grown column failed: " + pushed.status.message +
                " (the relaxation's own law; please report the scene)");
  }
  if (pushed.cancelled) {
    out.cancelled = true;
    return out;
  }
  const bool reached = pushed.piston_stopped;
  out.jammed = !reached;
  if (out.jammed) out.unbalanced_force = pushed.unbalanced_force;

  // Release, by the same minimisation until the springs hold a millionth of the energy
  // they held at the end of the push: a jammed column with the piston under a token load
  // (release_stress), a column that reached the goal with the wall held there. The
  // grains end touching, in the network the push built, neither pressed nor flung apart.
  // (Releasing for a fixed number of damped steps instead left some of the push's
  // overlaps in place, and the default scene's primary fabric varied from 54 to 69 % with
  // that number; docs/benchmarks.md.)
  dem::EquilibriumTarget release;
  release.unbalanced_force = 0.0;  // ended by the energy, or the step limit
  const double pushed_energy = sim.elasticEnergy();
  release.elastic_energy = kReleasedEnergy * pushed_energy;
  release.max_steps = kReleaseSteps;
  release.max_dt = law.max_dt;
  release.cancel = control.cancel;
  if (out.jammed) {
    release.piston = dem::Piston{kTop, law.release_stress * area, column_mass, law.max_speed};
  }
  if (pushed_energy > 0.0) {
    const dem::EquilibriumResult released = dem::relaxToEquilibrium(sim, release);
    out.steps += released.steps;
    if (!released.status.ok) {
      throw Error("releasing the densified column failed: " + released.status.message +
                  " (the relaxation's own law; please report the scene)");
    }
    out.released_energy = sim.elasticEnergy() / pushed_energy;
    if (released.cancelled) {
      out.cancelled = true;
      return out;
    }
  }

  ps.position = sim.state().position;
  // Centre on z = 0 and keep every grain inside the walls it rests on (it may press into
  // them by its tiny residual overlap).
  const double wall_top = sim.walls()[kTop].point.z();
  const double shift = -0.5 * (bottom + wall_top);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    Vec3& p = ps.position[i];
    const double r = ps.radius[i];
    p.z() = std::clamp(p.z() + shift, bottom + shift + r, wall_top + shift - r);
    if (cylinder) {
      const double rho = std::hypot(p.x(), p.y());
      if (rho + r > cell.radius) {
        p.x() *= (cell.radius - r) / rho;
        p.y() *= (cell.radius - r) / rho;
      }
    } else {
      p.x() = std::clamp(p.x(), cell.lo.x() + r, cell.hi.x() - r);
      p.y() = std::clamp(p.y(), cell.lo.y() + r, cell.hi.y() - r);
    }
  }
  out.height_after = wall_top - bottom;
  return out;
}

}  // namespace soilfabric
