#include "packing/column_densification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dem/container_walls.hpp"
#include "dem/equilibrium.hpp"
#include "dem/simulation.hpp"

namespace soilfabric {

namespace {

// The relaxation is geometric: only the final positions matter, so its law is chosen for
// speed and is scale-free, set by a reference grain of mean radius and mean mass.
struct Relaxation {
  double kn = 0.0;               // N/m, any value: times and loads scale with it
  double push_stress = 0.0;      // Pa: the top wall's load while pushing
  double release_stress = 0.0;   // Pa: its load while the grains come to rest
  double max_speed = 0.0;        // m/s
  double dt = 0.0;               // s
  double settle_distance = 0.0;  // m: the wall is at its goal when this close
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
  // A fifth of sqrt(m/k) for the lightest grain (the stable limit is sqrt(2 m / k)).
  // Giving every grain the mean mass would allow a larger step, but made wide gradings
  // unstable (energy growing within 20 steps for WG Cu 3.5).
  r.dt = 0.2 * std::sqrt(m_min / r.kn);
  r.settle_distance = 1.0e-4 * d_ref;
  return r;
}

dem::SimulationSettings settingsFor(const Relaxation& r) {
  dem::ContactParameters law;
  law.kn = r.kn;
  law.kt = r.kn;
  law.gt = 0.0;
  law.mu = 0.0;           // frictionless: grains slide into the densest state the grading allows
  law.beta = 0.0;         // no rolling resistance
  law.restitution = 0.1;  // strongly damped: collisions lose 99 % of their energy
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

  const Relaxation law = relaxationFor(ps);
  ParticleSet start = ps;
  std::fill(start.velocity.begin(), start.velocity.end(), Vec3::Zero());
  std::fill(start.angular_velocity.begin(), start.angular_velocity.end(), Vec3::Zero());
  std::vector<dem::Wall> walls = dem::cellWalls(cell);
  const std::size_t kTop = dem::topWallIndex(walls.size());
  dem::Simulation sim(start, std::move(walls), settingsFor(law));

  // Push: a servo at push_stress whose speed limit shrinks near the goal so the wall lands
  // on it.
  constexpr std::int64_t kChunk = 50;
  constexpr int kWindow = 40;  // chunks (2000 steps)
  // Jammed: over the last window the wall, pressing with at least half its load, moved
  // forwards, but less than this fraction of its fastest window. (A wall that moved back
  // is not jammed: grains it hit fast are still springing back, as at high servo gains.)
  // Frictionless grains near jamming creep on for a long time: stopping at 1 % costs about
  // 0.005 in porosity and saves two thirds of the steps (docs/packing.md).
  constexpr double kJammedSpeed = 0.01;
  // Equilibrium: the compaction's own criterion (stop.unbalanced_force); the step limit is
  // about a third of the default scene's push, which settles in about 16,000 steps.
  constexpr double kEquilibriumRatio = 0.01;
  constexpr std::int64_t kEquilibriumSteps = 20000;
  const double travel = top - goal, push = law.push_stress * area;
  std::vector<double> history;
  double fastest = 0.0;  // most travel over a window so far (m)
  bool reached = false;
  while (!reached && !out.jammed) {
    const double z = sim.walls()[kTop].point.z();
    const double remaining = z - goal;
    if (remaining <= law.settle_distance) {
      reached = true;
      break;
    }
    const double speed = std::min(law.max_speed, remaining / (kChunk * law.dt));
    sim.setWallServo(kTop, {push, control.servo_gain, speed});
    const dem::StepStatus status = sim.step(kChunk);
    out.steps += kChunk;
    if (!status.ok) break;  // not seen with this law; keep the last good positions
    history.push_back(z);
    if (history.size() > static_cast<std::size_t>(kWindow)) {
      const double moved = history[history.size() - 1 - kWindow] - z;
      fastest = std::max(fastest, moved);
      out.jammed =
          moved > 0.0 && moved < kJammedSpeed * fastest && sim.wallLoad(kTop) >= 0.5 * push;
    }
    if (control.cancel != nullptr && control.cancel->load()) {
      out.cancelled = true;
      return out;
    }
    if (control.progress) control.progress(std::clamp(1.0 - remaining / travel, 0.0, 1.0));
    if (control.live && out.steps % (20 * kChunk) == 0) control.live(sim.state());
  }

  // Equilibrium at the jammed height: the pushed grains are still creeping (unbalanced
  // force ratio about 0.1), and how far the creep has gone decides how many of them touch.
  // Held at that height, FIRE settles them in a few thousand steps; without it the primary
  // fabric depended on the servo gain by 28 percentage points (docs/benchmarks.md). A
  // column that reached the container height is looser than jammed and has no network to
  // balance (on WG Cu 3.5 the ratio stayed at 0.77 over 20,000 steps): it is left as it is.
  if (out.jammed) {
    sim.setWallVelocity(kTop, Vec3::Zero());
    dem::EquilibriumTarget balance;
    balance.unbalanced_force = kEquilibriumRatio;
    balance.max_steps = kEquilibriumSteps;
    balance.cancel = control.cancel;
    const dem::EquilibriumResult settled = dem::relaxToEquilibrium(sim, balance);
    out.steps += settled.steps;
    out.unbalanced_force = settled.unbalanced_force;
    if (settled.cancelled) {
      out.cancelled = true;
      return out;
    }
  }

  // Release: a wall at the goal stays there; a jammed column is unloaded to a token load,
  // and the grains come to rest (kinetic energy a millionth of its peak, or a time limit).
  if (reached) {
    sim.setWallVelocity(kTop, Vec3::Zero());
  } else {
    sim.setWallServo(kTop, {law.release_stress * area, 0.2, 0.1 * law.max_speed});
  }
  double peak = sim.kineticEnergy();
  for (int chunk = 0; chunk < 200; ++chunk) {
    if (!sim.step(kChunk).ok) break;
    out.steps += kChunk;
    const double kinetic = sim.kineticEnergy();
    peak = std::max(peak, kinetic);
    if (kinetic <= 1e-6 * peak) break;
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
