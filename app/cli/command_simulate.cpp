#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/scene_source.hpp"
#include "cli/stages.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "dem/container_walls.hpp"
#include "dem/scene_settings.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_export.hpp"
#include "io/result_file.hpp"
#include "scene/scene_writer.hpp"

namespace soilfabric::cli {

namespace {

ParticleSet particlesOf(const Scene& scene) {
  ParticleSet ps;
  for (const ParticleSpec& p : scene.particles) {
    ps.add(Vec3(p.x[0], p.x[1], p.x[2]), p.radius, p.density, -1);
    ps.velocity.back() = Vec3(p.v[0], p.v[1], p.v[2]);
    ps.angular_velocity.back() = Vec3(p.w[0], p.w[1], p.w[2]);
    ps.fixed.back() = p.fixed ? 1 : 0;
  }
  return ps;
}

// The scene's walls; with none given and an oedometer, the six container walls.
std::vector<dem::Wall> wallsOf(const Scene& scene) {
  std::vector<dem::Wall> walls;
  if (scene.walls) {
    for (const WallSpec& w : *scene.walls) {
      walls.push_back({Vec3(w.point[0], w.point[1], w.point[2]),
                       Vec3(w.normal[0], w.normal[1], w.normal[2]), Vec3(w.v[0], w.v[1], w.v[2]),
                       std::nullopt});
    }
  } else if (scene.oedometer) {
    walls = dem::containerWalls(scene.specimen.container);
  }
  return walls;
}

// A trace file written under a temporary name as the run goes, renamed at the end.
class TraceFile {
 public:
  TraceFile(const std::string& path, const char* header) : atomic_(path), out_(atomic_.tempPath()) {
    if (!out_) throw Error("cannot create " + path);
    out_ << header << "\n";
  }
  std::ofstream& stream() { return out_; }
  void commit() {
    out_.flush();
    if (!out_) throw Error("writing " + atomic_.tempPath() + " failed");
    out_.close();
    atomic_.commit();
  }

 private:
  AtomicFileWrite atomic_;
  std::ofstream out_;
};

void traceParticles(std::ofstream& out, double t, const ParticleSet& ps) {
  const std::string time = formatRoundTrip(t);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    out << time << ',' << i;
    for (const Vec3* v : {&ps.position[i], &ps.velocity[i], &ps.angular_velocity[i]}) {
      for (int k = 0; k < 3; ++k) out << ',' << formatRoundTrip((*v)[k]);
    }
    out << '\n';
  }
}

void traceContacts(std::ofstream& out, double t, const std::vector<ContactRow>& contacts) {
  const std::string time = formatRoundTrip(t);
  for (const ContactRow& c : contacts) {
    out << time << ',' << c.a << ',' << c.b << ',' << formatRoundTrip(c.fn) << ','
        << formatRoundTrip(c.ft) << ',' << formatRoundTrip(c.overlap) << '\n';
  }
}

// A start with a deep overlap is allowed (runs that push particles apart), but the energy
// in its springs drives the run from the first step: the user should know.
void warnOfDeepStartingOverlap(const ParticleSet& initial, const dem::Simulation& sim) {
  constexpr double kDeep = 0.1;  // of the smaller radius
  double deepest = 0.0;
  const ContactRow* worst = nullptr;
  std::vector<ContactRow> contacts = sim.contacts();
  for (const ContactRow& c : contacts) {
    const bool held = initial.fixed[static_cast<std::size_t>(c.a)] != 0 &&
                      (c.b < 0 || initial.fixed[static_cast<std::size_t>(c.b)] != 0);
    if (held) continue;  // nothing moves: the springs never let go of their energy
    double r = initial.radius[static_cast<std::size_t>(c.a)];
    if (c.b >= 0) r = std::min(r, initial.radius[static_cast<std::size_t>(c.b)]);
    if (c.overlap / r > deepest) {
      deepest = c.overlap / r;
      worst = &c;
    }
  }
  if (worst == nullptr || deepest <= kDeep) return;
  const std::string other = worst->b >= 0 ? "particles[" + std::to_string(worst->b) + "]"
                                          : "walls[" + std::to_string(-1 - worst->b) + "]";
  std::fprintf(stderr,
               "simulate: warning: particles[%d] and %s start overlapping by %s m (%.0f %% of "
               "the smaller radius); the springs hold %s J, released from the first step\n",
               worst->a, other.c_str(), formatShort(worst->overlap).c_str(), 100.0 * deepest,
               formatShort(sim.elasticEnergy()).c_str());
}

}  // namespace

int runSimulateCommand(const Args& args) {
  const Arguments a(args, {"simulate", {"--out", "--csv", "--trace", "--trace-contacts"}, {}, 1});
  const std::string out = a.required("--out");
  const LoadedScene loaded = loadSceneArgument(a.positionals());
  const Scene& scene = loaded.scene;
  const ParticleSet initial = particlesOf(scene);
  const dem::TimeStepChoice step =
      dem::chooseTimeStep(initial, scene.time, dem::stiffest(scene.contact));
  if (step.above_limit) {
    std::fprintf(
        stderr,
        "simulate: warning: time.dt %s s is above the stable limit %s s (time.dt_check \"warn\")\n",
        formatShort(step.dt).c_str(), formatShort(step.stable_limit).c_str());
  }
  dem::Simulation sim(initial, wallsOf(scene), dem::simulationSettings(scene, step.dt));
  warnOfDeepStartingOverlap(initial, sim);

  const dem::RunLength length = dem::runLength(scene.time, step.dt);
  const std::int64_t every = length.output_every;
  const std::int64_t total_steps = length.steps;
  std::unique_ptr<TraceFile> trace, trace_contacts;
  if (auto path = a.value("--trace"))
    trace = std::make_unique<TraceFile>(*path, "t,id,x,y,z,vx,vy,vz,wx,wy,wz");
  if (auto path = a.value("--trace-contacts"))
    trace_contacts = std::make_unique<TraceFile>(*path, "t,a,b,fn,ft,overlap");

  ResultFile result;
  result.stage = "simulation";
  result.scene_json = dumpScene(scene);
  FrameRecorder frames(scene.time.frame_every, scene.time.output_every);
  const auto record = [&] {
    const auto sample = static_cast<std::int64_t>(result.time_series.time.size());
    if (frames.dueAt(sample)) frames.add(recordFrame(sim.time(), sim.state(), sim.contacts()));
    result.time_series.time.push_back(sim.time());
    result.time_series.kinetic_energy.push_back(sim.kineticEnergy());
    result.time_series.elastic_energy.push_back(sim.elasticEnergy());
    if (trace) traceParticles(trace->stream(), sim.time(), sim.state());
    if (trace_contacts) traceContacts(trace_contacts->stream(), sim.time(), sim.contacts());
  };
  std::fprintf(stderr, "simulate: %zu particles, %zu walls, dt %s s (%s), %lld steps\n",
               initial.size(), sim.walls().size(), formatShort(step.dt).c_str(),
               step.automatic ? "auto" : "given", static_cast<long long>(total_steps));
  Progress progress("simulate");
  record();
  for (std::int64_t done = 0; done < total_steps;) {
    const std::int64_t chunk = std::min(every, total_steps - done);
    const dem::StepStatus status = sim.step(chunk);
    done += chunk;
    if (!status.ok) {
      throw Error(status.message);  // nothing is written: no garbage under the output names
    }
    record();
    progress.update(
        static_cast<double>(done) / static_cast<double>(std::max<std::int64_t>(total_steps, 1)),
        "t = " + formatShort(sim.time()) + " s");
  }
  progress.finish("t = " + formatShort(sim.time()) + " s, kinetic energy " +
                  formatShort(sim.kineticEnergy()) + " J");
  sim.releaseListScratch();
  result.particles = sim.state();
  result.contacts = sim.contacts();
  frames.addFinal(sim.time(), result.particles, result.contacts);
  result.frames = std::move(frames.frames);
  writeResultFile(out, result);
  if (trace) trace->commit();
  if (trace_contacts) trace_contacts->commit();
  if (auto dir = a.value("--csv")) {
    ensureDirectory(*dir);
    writeParticlesCsv((std::filesystem::path(*dir) / "particles.csv").string(), result.particles);
    writeContactsCsv((std::filesystem::path(*dir) / "contacts.csv").string(), result.contacts);
  }
  return 0;
}

}  // namespace soilfabric::cli
