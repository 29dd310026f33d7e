#include "io/lammps_import.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "dem/container_walls.hpp"
#include "io/lammps_deck.hpp"
#include "io/lammps_dump.hpp"

namespace soilfabric {

namespace {

constexpr std::size_t kWalls = 6;
constexpr std::size_t kPiston = 5;

struct Manifest {
  std::size_t particles = 0;
  std::size_t marker_id = 0;
  Vec3 lo, hi;
  std::string scene_json;
};

Vec3 vec3(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

Manifest readManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError::field("--lammps", path,
                            "must be a directory written by soilfabric-cli export (no manifest)");
  }
  Manifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != kLammpsManifestFormat) {
      throw InputError::field(path + ": format", j.at("format").dump(), kLammpsManifestFormat);
    }
    m.particles = j.at("particles").get<std::size_t>();
    m.marker_id = j.at("marker_id").get<std::size_t>();
    m.lo = vec3(j.at("cell_lo"));
    m.hi = vec3(j.at("cell_hi"));
    m.scene_json = j.at("scene").dump(2);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not a valid export manifest (" + e.what() + ")");
  }
  return m;
}

// "key value" lines of the end file the deck prints.
std::map<std::string, std::string> readEndFile(const std::string& path) {
  std::map<std::string, std::string> out;
  std::ifstream in(path);
  std::string key, value;
  while (in >> key >> value) out[key] = value;
  return out;
}

double finite(double v, const std::string& file, const char* what, std::size_t id) {
  if (!std::isfinite(v)) {
    throw InputError(file + ": " + what + " of atom " + std::to_string(id) + " is " +
                     formatShort(v) + " (must be finite)");
  }
  return v;
}

// The series the deck prints: stage, time, kinetic energy, piston, base and lateral
// stress, height, porosity, coordination, unbalanced ratio, the six wall loads.
TimeSeries readSeries(const std::string& path, double initial_height) {
  TimeSeries s;
  std::ifstream in(path);
  if (!in) return s;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double v[16];
    for (double& x : v) {
      if (!(fields >> x) || !std::isfinite(x)) {
        throw InputError(path + ", line " + std::to_string(number) +
                         ": expected 16 finite numbers (stage time kinetic_energy ...)");
      }
    }
    if (!s.time.empty() && v[1] <= s.time.back()) continue;  // the final row, printed twice
    s.stage.push_back(v[0]);
    s.time.push_back(v[1]);
    s.kinetic_energy.push_back(v[2]);
    s.piston_stress.push_back(v[3]);
    s.base_stress.push_back(v[4]);
    s.lateral_stress.push_back(v[5]);
    const double vertical = 0.5 * (v[3] + v[4]);
    s.k0.push_back(vertical > 0.0 ? v[5] / vertical : 0.0);
    s.vertical_strain.push_back((initial_height - v[6]) / initial_height);
    s.porosity.push_back(v[7]);
    s.coordination_number.push_back(v[8]);
    s.unbalanced_force.push_back(v[9]);
    for (std::size_t w = 0; w < kWalls; ++w) s.wall_load.push_back(v[10 + w]);
  }
  s.wall_count = s.time.empty() ? 0 : kWalls;
  return s;
}

}  // namespace

ResultFile importLammps(const std::string& dir, const LammpsDumpPaths& dumps) {
  const std::filesystem::path base(dir);
  const Manifest m = readManifest((base / kLammpsManifestFile).string());
  ResultFile state = readResultFile((base / kLammpsSpecimenFile).string());
  if (state.particles.size() != m.particles) {
    throw InputError((base / kLammpsSpecimenFile).string() + ": holds " +
                     std::to_string(state.particles.size()) + " particles, the manifest " +
                     std::to_string(m.particles));
  }
  state.stage = "compaction";
  state.scene_json = m.scene_json;
  state.analysis_report_json.clear();
  ParticleSet& p = state.particles;
  const std::size_t n = p.size();

  // Atoms: the grains' state and their wall contacts, the marker's height.
  const std::string atoms_path = dumps.atoms.value_or((base / kLammpsFinalAtomsFile).string());
  std::vector<std::string> columns = {"id", "radius", "x",      "y",      "z",     "vx",
                                      "vy", "vz",     "omegax", "omegay", "omegaz"};
  for (std::size_t w = 0; w < kWalls; ++w) {
    for (int c = 1; c <= 4; ++c) {
      columns.push_back("f_w" + std::to_string(w) + "[" + std::to_string(c) + "]");
    }
  }
  std::vector<char> seen(n, 0);
  std::optional<double> piston_z;
  struct WallTouch {
    std::size_t particle, wall;
    Vec3 force;  // on the grain (N)
  };
  std::vector<WallTouch> touches;
  const LammpsDumpHeader atoms =
      readLammpsDump(atoms_path, columns, {"id", "radius", "x", "y", "z"}, [&](const double* v) {
        const double id_value = v[0];
        if (!(id_value >= 1.0) || id_value != std::floor(id_value) ||
            id_value > static_cast<double>(m.marker_id)) {
          throw InputError(atoms_path + ": atom id " + formatShort(id_value) +
                           " is not one of 1.." + std::to_string(m.marker_id) +
                           " (a dump of another specimen?)");
        }
        const auto id = static_cast<std::size_t>(id_value);
        if (id == m.marker_id) {
          piston_z = finite(v[4], atoms_path, "z", id);
          return;
        }
        const std::size_t i = id - 1;
        if (seen[i] != 0) throw InputError(atoms_path + ": atom " + std::to_string(id) + " twice");
        seen[i] = 1;
        if (std::abs(v[1] - p.radius[i]) > 1e-9 * p.radius[i]) {
          throw InputError(atoms_path + ": atom " + std::to_string(id) + " has radius " +
                           formatShort(v[1]) + " m, the specimen " + formatShort(p.radius[i]) +
                           " m (a dump of another specimen?)");
        }
        p.position[i] = {finite(v[2], atoms_path, "x", id), finite(v[3], atoms_path, "y", id),
                         finite(v[4], atoms_path, "z", id)};
        const auto orZero = [](double x) { return std::isnan(x) ? 0.0 : x; };
        p.velocity[i] = {orZero(v[5]), orZero(v[6]), orZero(v[7])};
        p.angular_velocity[i] = {orZero(v[8]), orZero(v[9]), orZero(v[10])};
        for (std::size_t w = 0; w < kWalls; ++w) {
          const double* c = v + 11 + 4 * w;
          if (c[0] > 0.5) touches.push_back({i, w, {c[1], c[2], c[3]}});
        }
      });
  const std::size_t missing = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 0));
  if (missing > 0) {
    throw InputError(atoms_path + ": " + std::to_string(missing) + " of the " + std::to_string(n) +
                     " grains are missing (lost atoms, or a dump of a group)");
  }
  const std::map<std::string, std::string> end = readEndFile((base / kLammpsEndFile).string());
  if (!piston_z && end.count("piston_z") != 0) piston_z = std::stod(end.at("piston_z"));
  if (!piston_z) {
    throw InputError(atoms_path + ": has no piston marker (atom " + std::to_string(m.marker_id) +
                     ") and " + (base / kLammpsEndFile).string() + " gives no piston_z");
  }

  // Walls where the run left them, the piston at the marker's height.
  Vec3 hi = m.hi;
  hi.z() = *piston_z;
  const std::vector<dem::Wall> planes = dem::boxWalls(m.lo, hi);
  state.contacts.clear();
  std::vector<double> load(kWalls, 0.0);
  for (const WallTouch& t : touches) {
    const dem::Wall& wall = planes[t.wall];
    const double fn = t.force.dot(wall.normal);
    const double ft = (t.force - fn * wall.normal).norm();
    const double gap = (p.position[t.particle] - wall.point).dot(wall.normal);
    state.contacts.push_back({static_cast<std::int32_t>(t.particle),
                              -static_cast<std::int32_t>(t.wall) - 1, fn, ft,
                              p.radius[t.particle] - gap});
    load[t.wall] += fn;
  }

  // Grain pairs: patom1 patom2 dist Fn (p1 p2 p3) |Ft|; pair/local's force is signed,
  // > 0 pushing apart.
  const std::string contacts_path =
      dumps.contacts.value_or((base / kLammpsFinalContactsFile).string());
  const std::vector<std::string> pair_columns = {"c_pair_atoms[1]", "c_pair_atoms[2]",
                                                 "c_pair_forces[1]", "c_pair_forces[2]",
                                                 "c_pair_forces[6]"};
  readLammpsDump(contacts_path, pair_columns, pair_columns, [&](const double* v) {
    const double a = v[0] - 1.0, b = v[1] - 1.0;
    if (!(a >= 0.0 && b >= 0.0 && a < static_cast<double>(n) && b < static_cast<double>(n))) {
      throw InputError(contacts_path + ": contact " + formatShort(v[0]) + "-" + formatShort(v[1]) +
                       " is not between two grains of the specimen");
    }
    const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
    const double r = v[2];
    if (!std::isfinite(r) || !std::isfinite(v[3]) || !std::isfinite(v[4])) {
      throw InputError(contacts_path + ": contact " + formatShort(v[0]) + "-" + formatShort(v[1]) +
                       " has a value that is not finite");
    }
    const double overlap = p.radius[i] + p.radius[j] - r;
    if (overlap <= 0.0) return;
    state.contacts.push_back({static_cast<std::int32_t>(std::min(i, j)),
                              static_cast<std::int32_t>(std::max(i, j)), v[3], v[4], overlap});
  });

  state.walls.clear();
  for (std::size_t w = 0; w < kWalls; ++w) {
    const double side = w < 2 ? hi.y() - m.lo.y() : hi.x() - m.lo.x();
    const double area =
        w >= 4 ? (hi.x() - m.lo.x()) * (hi.y() - m.lo.y()) : side * (hi.z() - m.lo.z());
    Vec3 velocity = Vec3::Zero();
    if (w == kPiston && end.count("piston_vz") != 0) velocity.z() = std::stod(end.at("piston_vz"));
    state.walls.push_back({planes[w].point, planes[w].normal, velocity, load[w], area});
  }
  state.time_series = readSeries((base / kLammpsSeriesFile).string(), m.hi.z() - m.lo.z());

  const bool final_state = end.count("step") != 0 && std::stoll(end.at("step")) == atoms.timestep;
  if (final_state) {
    const bool settled = end.count("settled") != 0 && end.at("settled") == "1";
    state.compaction_end = settled ? "settled" : "time-limit";
    state.compaction_end_reason = std::string("LAMMPS run ") +
                                  (settled ? "settled (the deck's settling check held) at step "
                                           : "reached its step cap before settling, at step ") +
                                  end.at("step") + ", t = " + end.at("time") + " s";
  } else {
    state.compaction_end = "frame";
    state.compaction_end_reason =
        "a frame of a LAMMPS run at step " + std::to_string(atoms.timestep) + ", not its end";
  }
  return state;
}

}  // namespace soilfabric
