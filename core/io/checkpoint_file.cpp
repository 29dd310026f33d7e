#include "io/checkpoint_file.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/version.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_groups.hpp"

namespace soilfabric {

namespace {

using result_groups::flatten;
using result_groups::unflatten;

void writeVec3s(hid_t group, const char* name, const std::vector<Vec3>& v, const char* units) {
  hdf5::writeDoubles(group, name, flatten(v).data(), v.size(), 3, units);
}

std::vector<Vec3> readVec3s(hid_t group, const char* name, std::size_t rows,
                            const std::string& where) {
  std::vector<Vec3> v = unflatten(hdf5::readDoubles(group, name, rows, 3, where));
  for (const Vec3& x : v) {
    if (!x.allFinite()) throw InputError(where + " " + name + ": holds values that are not finite");
  }
  return v;
}

// Counters stored as double attributes: exact up to 2^53.
std::int64_t readCount(hid_t object, const char* name, const std::string& where) {
  const double v = hdf5::readDoubleAttribute(object, name, where);
  if (!(v >= 0.0 && v <= 9.0e15) || v != std::floor(v)) {
    throw InputError::field(where + " " + name, std::to_string(v), "must be a whole number >= 0");
  }
  return static_cast<std::int64_t>(v);
}

}  // namespace

void writeCheckpointFile(const std::string& path, const CheckpointFile& checkpoint) {
  const oedometer::CompactionCheckpoint& c = checkpoint.state;
  const dem::SimulationCheckpoint& s = c.simulation;
  hdf5::QuietErrors quiet;
  AtomicFileWrite atomic(path);
  {
    hdf5::Handle file = hdf5::createFile(atomic.tempPath());
    hdf5::writeStringAttribute(file.get(), "format", kCheckpointFormat);
    hdf5::writeStringAttribute(file.get(), "program_version", kVersion);
    hdf5::writeStringAttribute(file.get(), "scene_json", checkpoint.scene_json);
    hdf5::writeDoubleAttribute(file.get(), "stage", c.stage);
    hdf5::writeDoubleAttribute(file.get(), "holding", c.holding ? 1.0 : 0.0);
    hdf5::writeDoubleAttribute(file.get(), "settled_checks", c.settled_checks);
    hdf5::writeDoubleAttribute(file.get(), "next_output", static_cast<double>(c.next_output));
    hdf5::writeDoubleAttribute(file.get(), "next_check", static_cast<double>(c.next_check));
    hdf5::writeDoubleAttribute(file.get(), "minimised_at", static_cast<double>(c.minimised_at));
    hdf5::writeDoubleAttribute(file.get(), "quasi_static_steps",
                               static_cast<double>(c.quasi_static_steps));
    hdf5::writeDoubleAttribute(file.get(), "quasi_static_minimisations",
                               c.quasi_static_minimisations);
    if (!c.series.time.empty()) result_groups::writeTimeSeries(file.get(), c.series);
    if (!c.frames.empty()) result_groups::writeFrames(file.get(), c.frames);
    hdf5::writeDoubleAttribute(file.get(), "outputs_per_frame",
                               static_cast<double>(c.outputs_per_frame));

    hdf5::Handle sim = hdf5::createGroup(file.get(), "simulation");
    result_groups::writeParticles(sim.get(), s.particles);
    hdf5::writeInt32s(sim.get(), "id_of", s.id_of.data(), s.id_of.size(), "particle id");
    writeVec3s(sim.get(), "force", s.force, "N");
    writeVec3s(sim.get(), "torque", s.torque, "N m");
    std::vector<Vec3> point, normal, velocity;
    std::vector<double> servo;  // has servo, target force (N), gain (-), max speed (m/s)
    std::vector<double> radius;
    for (const dem::Wall& w : s.walls) {
      radius.push_back(w.radius);
      point.push_back(w.point);
      normal.push_back(w.normal);
      velocity.push_back(w.velocity);
      servo.insert(servo.end(),
                   {w.servo ? 1.0 : 0.0, w.servo ? w.servo->target_force : 0.0,
                    w.servo ? w.servo->gain : 0.0, w.servo ? w.servo->max_speed : 0.0});
    }
    writeVec3s(sim.get(), "wall_point", point, "m");
    writeVec3s(sim.get(), "wall_normal", normal, "-");
    writeVec3s(sim.get(), "wall_velocity", velocity, "m/s");
    hdf5::writeDoubles(sim.get(), "wall_servo", servo.data(), s.walls.size(), 4,
                       "has servo, target force N, gain -, max speed m/s");
    hdf5::writeDoubles(sim.get(), "wall_radius", radius.data(), s.walls.size(), 1,
                       "m (0: a plane)");
    writeVec3s(sim.get(), "wall_force", s.wall_force, "N");
    hdf5::writeInt32s(sim.get(), "pair_i", s.pair_i.data(), s.pair_i.size(), "internal index");
    hdf5::writeInt32s(sim.get(), "pair_j", s.pair_j.data(), s.pair_j.size(), "internal index");
    writeVec3s(sim.get(), "shear", s.shear, "m");
    writeVec3s(sim.get(), "rolling", s.rolling, "m");
    writeVec3s(sim.get(), "wall_shear", s.wall_shear, "m");
    writeVec3s(sim.get(), "wall_rolling", s.wall_rolling, "m");
    writeVec3s(sim.get(), "built_at", s.built_at, "m");
    hdf5::writeDoubleAttribute(sim.get(), "energy_start", s.energy_start);
    hdf5::writeDoubleAttribute(sim.get(), "wall_work", s.wall_work);
    hdf5::writeDoubleAttribute(sim.get(), "wall_work_gross", s.wall_work_gross);
    hdf5::writeDoubleAttribute(sim.get(), "time", s.time);
    hdf5::writeDoubleAttribute(sim.get(), "steps", static_cast<double>(s.steps));
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0)
      throw Error("HDF5: flushing " + path + " failed");
  }
  atomic.commit();
}

CheckpointFile readCheckpointFile(const std::string& path) {
  hdf5::QuietErrors quiet;
  hdf5::Handle file = hdf5::openFile(path);
  const std::string format = hdf5::readStringAttribute(file.get(), "format", path);
  if (format != kCheckpointFormat) {
    throw InputError::field(path + " format", "\"" + format + "\"",
                            std::string("a checkpoint is \"") + kCheckpointFormat + "\"");
  }
  CheckpointFile out;
  oedometer::CompactionCheckpoint& c = out.state;
  out.scene_json = hdf5::readStringAttribute(file.get(), "scene_json", path);
  c.stage = static_cast<int>(readCount(file.get(), "stage", path));
  c.holding = readCount(file.get(), "holding", path) != 0;
  c.settled_checks = static_cast<int>(readCount(file.get(), "settled_checks", path));
  c.next_output = readCount(file.get(), "next_output", path);
  c.next_check = readCount(file.get(), "next_check", path);
  // Checkpoints of builds before the confirmation window: it starts again on resuming.
  c.minimised_at = hdf5::attributeExists(file.get(), "minimised_at")
                       ? readCount(file.get(), "minimised_at", path)
                       : c.next_check - oedometer::kSettlingCheckEvery;
  // Checkpoints of builds before quasi-static loading have none: they loaded dynamically.
  if (hdf5::attributeExists(file.get(), "quasi_static_steps"))
    c.quasi_static_steps = readCount(file.get(), "quasi_static_steps", path);
  // Those of builds before the count of minimisations: one per stage begun.
  c.quasi_static_minimisations =
      hdf5::attributeExists(file.get(), "quasi_static_minimisations")
          ? static_cast<int>(readCount(file.get(), "quasi_static_minimisations", path))
          : (c.quasi_static_steps > 0 ? c.stage + 1 : 0);
  if (hdf5::exists(file.get(), "time_series"))
    c.series = result_groups::readTimeSeries(file.get(), path);

  const std::string where = path + " /simulation";
  hdf5::Handle sim = hdf5::openGroup(file.get(), "simulation", path);
  dem::SimulationCheckpoint& s = c.simulation;
  s.particles = result_groups::readParticles(sim.get(), where);
  const std::size_t n = s.particles.size();
  s.id_of = hdf5::readInt32s(sim.get(), "id_of", n, where);
  s.force = readVec3s(sim.get(), "force", n, where);
  s.torque = readVec3s(sim.get(), "torque", n, where);
  const std::vector<Vec3> point = readVec3s(sim.get(), "wall_point", hdf5::kAnyRows, where);
  const std::size_t walls = point.size();
  const std::vector<Vec3> normal = readVec3s(sim.get(), "wall_normal", walls, where);
  const std::vector<Vec3> velocity = readVec3s(sim.get(), "wall_velocity", walls, where);
  const std::vector<double> servo = hdf5::readDoubles(sim.get(), "wall_servo", walls, 4, where);
  const std::vector<double> radius =
      hdf5::exists(sim.get(), "wall_radius")
          ? hdf5::readDoubles(sim.get(), "wall_radius", walls, 1, where)
          : std::vector<double>(walls, 0.0);
  for (std::size_t w = 0; w < walls; ++w) {
    dem::Wall wall{point[w], normal[w], velocity[w], std::nullopt, radius[w]};
    if (servo[4 * w] != 0.0)
      wall.servo = dem::WallServo{servo[4 * w + 1], servo[4 * w + 2], servo[4 * w + 3]};
    s.walls.push_back(wall);
  }
  s.wall_force = readVec3s(sim.get(), "wall_force", walls, where);
  s.pair_i = hdf5::readInt32s(sim.get(), "pair_i", hdf5::kAnyRows, where);
  const std::size_t m = s.pair_i.size();
  s.pair_j = hdf5::readInt32s(sim.get(), "pair_j", m, where);
  s.shear = readVec3s(sim.get(), "shear", m, where);
  s.rolling = readVec3s(sim.get(), "rolling", m, where);
  s.wall_shear = readVec3s(sim.get(), "wall_shear", n * walls, where);
  s.wall_rolling = readVec3s(sim.get(), "wall_rolling", n * walls, where);
  s.built_at = readVec3s(sim.get(), "built_at", n, where);
  s.energy_start = hdf5::readDoubleAttribute(sim.get(), "energy_start", where);
  s.wall_work = hdf5::readDoubleAttribute(sim.get(), "wall_work", where);
  s.wall_work_gross = hdf5::readDoubleAttribute(sim.get(), "wall_work_gross", where);
  s.time = hdf5::readDoubleAttribute(sim.get(), "time", where);
  s.steps = readCount(sim.get(), "steps", where);
  if (hdf5::exists(file.get(), "frames")) c.frames = result_groups::readFrames(file.get(), n, path);
  c.outputs_per_frame = readCount(file.get(), "outputs_per_frame", path);
  return out;
}

}  // namespace soilfabric
