#include "io/lammps_deck.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/version.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/container_walls.hpp"
#include "dem/simulation.hpp"
#include "dem/time_step.hpp"
#include "io/atomic_file.hpp"
#include "oedometer/compaction.hpp"
#include "scene/scene_writer.hpp"

namespace soilfabric {

namespace {

std::string num(double v) { return formatRoundTrip(v); }

// The LAMMPS wall fixes, in SoilFabric's wall order (contacts name wall w as b = -w-1).
struct WallFix {
  const char* id;
  const char* name;
  int axis;    // 0 x, 1 y, 2 z
  bool upper;  // the +side wall, whose normal points to -axis
};
constexpr WallFix kWallFixes[] = {{"w0", "-x side", 0, false}, {"w1", "+x side", 0, true},
                                  {"w2", "-y side", 1, false}, {"w3", "+y side", 1, true},
                                  {"w4", "base", 2, false},    {"w5", "piston", 2, true}};

// Column of f_wK (the contact array of fix wall/gran: 1 flag, 2-4 force on the grain)
// that holds the force along the wall's axis.
std::string forceColumn(const WallFix& w) {
  return std::string("f_") + w.id + "[" + std::to_string(w.axis + 2) + "]";
}

// Typical effective mass of a pair (kg): two grains of the mean mass. Used to turn a
// restitution coefficient into the single damping rate gran/hooke/history takes.
double typicalPairMass(const ParticleSet& p) {
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) total += p.mass(i);
  return 0.5 * total / static_cast<double>(p.size());
}

struct DeckInputs {
  const ParticleSet& particles;
  const Scene& scene;
  dem::CellBounds cell;
  double dt = 0.0;
  std::int64_t steps = 0;
  std::int64_t output_every = 1;
  double gn_particle = 0.0, gn_wall = 0.0;
  int grain_types = 0;  // types 1..grain_types are grains, grain_types + 1 the piston marker
  std::size_t marker_id = 0;
};

std::string dataFile(const DeckInputs& in) {
  const ParticleSet& p = in.particles;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const Vec3 margin = Vec3::Constant(2.0 * r_max);
  // The marker sits where the piston plane starts; it touches nothing (neigh_modify
  // exclude) and only carries the piston's position from step to step.
  const Vec3 centre = 0.5 * (in.cell.lo + in.cell.hi);
  return lammpsDataFile(p, in.cell.lo - margin, in.cell.hi + margin, in.grain_types,
                        Vec3(centre.x(), centre.y(), in.cell.hi.z()));
}

// The stop check of one stage: settled when the conditions held at every one of the
// last kSettledChecks checks (the average of the 0/1 flag is 1), as SoilFabric does.
std::string settlingFixes() {
  const std::int64_t every = oedometer::kSettlingCheckEvery;
  const std::int64_t window = every * oedometer::kSettledChecks;
  return "fix settling all ave/time " + std::to_string(every) + " " +
         std::to_string(oedometer::kSettledChecks) + " " + std::to_string(window) +
         " v_settling_ok\nvariable settled equal f_settling\nfix stop all halt " +
         std::to_string(window) + " v_settled > 0.999 error continue\n";
}

std::string deckFile(const DeckInputs& in) {
  const Scene& scene = in.scene;
  const OedometerSection o = scene.oedometer.value_or(OedometerSection{});
  const dem::ContactParameters pc = dem::particleContact(scene.contact);
  const dem::ContactParameters wc = dem::wallContact(scene.contact);
  const ParticleSet& p = in.particles;
  const double r_min = *std::min_element(p.radius.begin(), p.radius.end());
  const Vec3 lo = in.cell.lo, hi = in.cell.hi;
  const double area = (hi.x() - lo.x()) * (hi.y() - lo.y());
  double solid = 0.0;
  for (double r : p.radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const std::string marker = std::to_string(in.marker_id);
  const std::string grains = "1:" + std::to_string(in.grain_types);

  std::string d;
  d += "# SoilFabric " + std::string(kVersion) +
       ": oedometric compaction of a packed specimen (docs/lammps.md).\n"
       "# Run:  lmp -in in.oedometer [-var steps N] [-var frames 0]\n"
       "#       mpirun -np N lmp -in in.oedometer\n"
       "# Then: soilfabric-cli import --lammps THIS_DIR --out STATE.h5\n"
       "# SI units. Walls in SoilFabric's order: w0 -x, w1 +x, w2 -y, w3 +y, w4 base, w5 "
       "piston.\n\n";
  d += "variable steps index " + std::to_string(in.steps) + "   # step cap (time.t_end / dt)\n";
  d += "variable frames index 1   # 0: no dumps at output times, only the final state\n\n";
  d += "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
       "comm_modify vel yes\n";
  d += "read_data " + std::string(kLammpsDataFile) + "\n";
  d += "group grains type " + grains + "\ngroup marker id " + marker + "\n";
  d += "neighbor " + num(0.2 * r_min) + " bin   # skin: 0.2 r_min, as SoilFabric\n";
  d += "neigh_modify delay 0 every 1 check yes exclude group marker all\n";
  d += "timestep " + num(in.dt) + "\n\n";

  d += "# Contact law (method.md section 3): Kn, Kt (N/m), Gn, Gt (1/s, times m_eff), mu.\n";
  d += lammpsPairStyle(pc, in.gn_particle);
  const std::string wall_law = lammpsHookeLaw(wc, in.gn_wall);
  for (const WallFix& w : kWallFixes) {
    if (w.axis == 2 && w.upper) continue;  // the piston is a moving region, below
    static const char* planes[] = {"xplane", "yplane", "zplane"};
    const std::string at = num(w.upper ? hi[w.axis] : lo[w.axis]);
    d += std::string("fix ") + w.id + " grains wall/gran " + wall_law + " " + planes[w.axis] + " " +
         (w.upper ? "NULL " + at : at + " NULL") + " contacts   # " + w.name + "\n";
  }
  d += "variable piston_shift equal z[" + marker + "]-" + num(hi.z()) + "\n";
  d += "region piston_plane plane 0 0 " + num(hi.z()) +
       " 0 0 -1 side in move NULL NULL v_piston_shift units box\n";
  d += "fix w5 grains wall/gran/region " + wall_law + " region piston_plane contacts   # piston\n";
  d += "fix integrate grains nve/sphere\n";
  const Vec3 g(scene.gravity[0], scene.gravity[1], scene.gravity[2]);
  if (g.norm() > 0.0) {
    const Vec3 u = g.normalized();
    d += "fix gravity grains gravity " + num(g.norm()) + " vector " + num(u.x()) + " " +
         num(u.y()) + " " + num(u.z()) + "\n";
  }
  d += "\n# Measures (N, Pa, J). fix wall/gran's contact arrays hold the force on the grain.\n";
  d += "variable piston_mass atom f_w5[1]*mass\n";
  d += "compute walls grains reduce sum f_w0[2] f_w1[2] f_w2[3] f_w3[3] f_w4[4] f_w5[4] "
       "f_w5[1] v_piston_mass\n";
  d += "variable load_w0 equal c_walls[1]\nvariable load_w1 equal -c_walls[2]\n"
       "variable load_w2 equal c_walls[3]\nvariable load_w3 equal -c_walls[4]\n"
       "variable load_w4 equal c_walls[5]\nvariable load_w5 equal -c_walls[6]\n";
  d += "variable height equal z[" + marker + "]-" + num(lo.z()) + "\n";
  d += "variable area equal " + num(area) + "\n";
  d += "variable piston_stress equal v_load_w5/v_area\nvariable base_stress equal "
       "v_load_w4/v_area\n";
  d += "variable lateral_stress equal 0.25*((v_load_w0+v_load_w1)/" + num(hi.y() - lo.y()) +
       "+(v_load_w2+v_load_w3)/" + num(hi.x() - lo.x()) + ")/v_height\n";
  d += "variable porosity equal 1-" + num(solid) + "/(v_area*v_height)\n";
  d += "compute translation grains ke\ncompute rotation grains erotate/sphere\n";
  d += "variable kinetic_energy equal c_translation+c_rotation\n";
  d += "compute contacts grains contact/atom\n";
  std::string wall_flags, wall_fn;
  for (const WallFix& w : kWallFixes) {
    wall_flags += std::string(wall_flags.empty() ? "" : "+") + "f_" + w.id + "[1]";
    wall_fn += std::string(wall_fn.empty() ? "" : "+") + "abs(" + forceColumn(w) + ")";
  }
  d += "variable wall_contacts atom " + wall_flags + "\n";
  d += "variable wall_fn atom " + wall_fn + "\n";
  d += "variable touching atom (c_contacts+v_wall_contacts)>0\n";
  d += "variable net_force atom v_touching*sqrt(fx*fx+fy*fy+fz*fz)\n";
  d += "compute radius grains property/atom radius\nvariable branch atom c_contacts*c_radius\n";
  d += "compute sums grains reduce sum v_net_force v_touching c_contacts v_wall_contacts "
       "v_wall_fn v_branch\n";
  d += "variable coordination equal (c_sums[3]+c_sums[4])/" + std::to_string(p.size()) + "\n";
  d += "# Unbalanced force ratio: mean net force on touching grains over the mean normal\n"
       "# force. LAMMPS gives no per-contact sum of grain-grain normal forces, so it is\n"
       "# estimated from the pair virial (sum of Fn d = 3 P V) over the mean branch\n"
       "# length d (sum of the radii), exact when force and length are uncorrelated.\n";
  d += "compute pair_pressure all pressure NULL pair\n";
  d += "variable pair_fn equal 3*c_pair_pressure*vol*0.5*c_sums[3]/(c_sums[6]+(c_sums[6]==0))\n";
  d += "variable contact_count equal 0.5*c_sums[3]+c_sums[4]\n";
  d += "variable mean_fn equal (v_pair_fn+c_sums[5])/(v_contact_count+(v_contact_count==0))\n";
  d += "variable mean_net equal c_sums[1]/(c_sums[2]+(c_sums[2]==0))\n";
  d += "variable unbalanced equal (v_mean_fn>0)*v_mean_net/(v_mean_fn+(v_mean_fn<=0))\n\n";

  d += "# Piston: the marker atom moves at the servo's speed, the plane follows it.\n"
       "# v = clamp(g (F* - F) / (K dt + C), -v_max, v_max) (docs/analysis.md); an untouched\n"
       "# piston approaches at v_max. clamp(x, -a, a) = (|x + a| - |x - a|) / 2.\n";
  d += "variable target equal " + num(o.stressLevels().front()) + "\n";
  const std::string vmax = num(o.max_velocity);
  d += "variable servo_response equal " + num(wc.kn) + "*c_walls[7]*dt+" + num(in.gn_wall) +
       "*c_walls[8]\n";
  d += "variable servo equal " + num(o.servo_gain) +
       "*(v_target*v_area-v_load_w5)/(v_servo_response+(c_walls[7]==0))\n";
  d += "variable servo_speed equal (c_walls[7]>0)*0.5*(abs(v_servo+" + vmax + ")-abs(v_servo-" +
       vmax + "))+(c_walls[7]==0)*" + vmax + "\n";
  d += std::string("variable piston_vz equal ") +
       (o.mode == PistonMode::Stress ? "-v_servo_speed" : "-" + num(*o.velocity)) + "\n";
  d += "fix drive marker move variable NULL NULL NULL NULL NULL v_piston_vz\n";
  d += "variable stage equal 0\n";
  d += "variable held equal abs(v_piston_stress-v_target)<=" + num(o.tolerance) + "*v_target\n";
  d += "variable settling_ok equal v_held*(v_kinetic_energy<" + num(scene.stop.kinetic_energy) +
       ")" +
       (scene.stop.unbalanced_force ? "*(v_unbalanced<" + num(*scene.stop.unbalanced_force) + ")"
                                    : std::string()) +
       "\n\n";

  std::string per_atom = "id type radius mass x y z vx vy vz omegax omegay omegaz fx fy fz";
  for (const WallFix& w : kWallFixes) {
    for (int c = 1; c <= 4; ++c)
      per_atom += " f_" + std::string(w.id) + "[" + std::to_string(c) + "]";
  }
  const std::string per_contact =
      "c_pair_atoms[1] c_pair_atoms[2] c_pair_forces[1] "
      "c_pair_forces[2] c_pair_forces[3] c_pair_forces[4] "
      "c_pair_forces[5] c_pair_forces[6]";
  d += "# Contacts: atom ids, distance (m), normal force (N, > 0 pushing apart), tangential\n"
       "# force x y z and its size (N).\n";
  d += "compute pair_atoms all property/local patom1 patom2 cutoff radius\n";
  d += "compute pair_forces all pair/local dist force p1 p2 p3 p4 cutoff radius\n";
  const std::string every = std::to_string(in.output_every);
  d += "if \"${frames} > 0\" then &\n"
       "  \"shell mkdir dumps\" &\n"
       "  \"dump frames grains custom " +
       every + " dumps/atoms.*.dump " + per_atom +
       "\" &\n"
       "  \"dump_modify frames format float %.17g sort id\" &\n"
       "  \"dump frame_contacts all local " +
       every + " dumps/contacts.*.dump " + per_contact +
       "\" &\n"
       "  \"dump_modify frame_contacts format float %.17g\"\n";
  const std::string series_row =
      "${stage} $(time:%.17g) $(v_kinetic_energy:%.17g) $(v_piston_stress:%.17g) "
      "$(v_base_stress:%.17g) $(v_lateral_stress:%.17g) $(v_height:%.17g) "
      "$(v_porosity:%.17g) $(v_coordination:%.17g) $(v_unbalanced:%.17g) $(v_load_w0:%.17g) "
      "$(v_load_w1:%.17g) $(v_load_w2:%.17g) $(v_load_w3:%.17g) $(v_load_w4:%.17g) "
      "$(v_load_w5:%.17g)";
  d += "fix series all print " + every + " \"" + series_row + "\" file " + kLammpsSeriesFile +
       " screen no title \"# stage time kinetic_energy piston_stress "
       "base_stress lateral_stress height porosity coordination unbalanced load_w0 load_w1 "
       "load_w2 load_w3 load_w4 load_w5\"\n";
  d += "thermo_style custom step time v_piston_stress v_base_stress v_kinetic_energy "
       "v_unbalanced v_porosity\nthermo " +
       every + "\nthermo_modify norm no\n\n";

  const std::vector<double> levels = o.stressLevels();
  for (std::size_t s = 0; s < levels.size(); ++s) {
    d += "# Stage " + std::to_string(s + 1) + " of " + std::to_string(levels.size()) + ": " +
         num(levels[s]) + " Pa\n";
    d += "variable stage equal " + std::to_string(s) + "\nvariable target equal " + num(levels[s]) +
         "\n";
    if (s > 0) d += "unfix settling\nunfix stop\n";
    if (o.mode == PistonMode::Velocity) {
      // Move at the set speed until the stress is reached, then hold the piston.
      d += "variable piston_vz equal -" + num(*o.velocity) + "\nvariable held equal 1\n";
      d += "fix stop all halt " + std::to_string(oedometer::kSettlingCheckEvery) +
           " v_piston_stress >= " + num(levels[s]) + " error continue\n";
      d += "run ${steps} upto\nunfix stop\nvariable piston_vz equal 0\n";
    }
    d += settlingFixes();
    d += "run ${steps} upto\n\n";
  }
  d += "# Final state, read back by soilfabric-cli import.\n";
  d += "variable end_settled equal f_settling>0.999\n";
  d += "dump final grains custom 1 " + std::string(kLammpsFinalAtomsFile) + " " + per_atom + "\n";
  d += "dump_modify final format float %.17g sort id first yes\n";
  d += "dump final_contacts all local 1 " + std::string(kLammpsFinalContactsFile) + " " +
       per_contact + "\n";
  d += "dump_modify final_contacts format float %.17g first yes\n";
  d += "run 0\n";
  d += "unfix series\nprint \"" + series_row + "\" append " + kLammpsSeriesFile + " screen no\n";
  d += "print \"\"\"settled $(v_end_settled)\nstage ${stage}\nstep $(step)\n"
       "time $(time:%.17g)\npiston_z $(z[" +
       marker +
       "]:%.17g)\npiston_vz $(v_piston_vz:%.17g)"
       "\n\"\"\" file " +
       kLammpsEndFile + "\n";
  return d;
}

}  // namespace

std::string lammpsHookeLaw(const dem::ContactParameters& c, double gn) {
  return "hooke/history " + num(c.kn) + " " + num(c.kt) + " " + num(gn) + " " + num(c.gt) + " " +
         num(c.mu) + " 1";
}

std::string lammpsPairStyle(const dem::ContactParameters& c, double gn) {
  return "pair_style gran/" + lammpsHookeLaw(c, gn) + (c.tension ? "" : " limit_damping") +
         "\npair_coeff * *\n";
}

std::string lammpsRunHead(const std::string& data_file, double skin,
                          const dem::ContactParameters& c, double dt) {
  return "units si\natom_style sphere\nboundary f f f\ncomm_modify vel yes\nread_data " +
         data_file + "\nneighbor " + num(skin) + " bin\nneigh_modify delay 0 every 1 check yes\n" +
         lammpsPairStyle(c, c.gn) + "timestep " + num(dt) + "\n";
}

std::string lammpsDataFile(const ParticleSet& p, const Vec3& lo, const Vec3& hi, int grain_types,
                           const std::optional<Vec3>& marker) {
  const std::size_t atoms = p.size() + (marker ? 1 : 0);
  const int types = grain_types + (marker ? 1 : 0);
  std::string s = "LAMMPS data file: SoilFabric specimen (SI units; type = GSD interval + 1" +
                  (marker ? ", " + std::to_string(types) + " = piston marker" : std::string()) +
                  ")\n\n" + std::to_string(atoms) + " atoms\n" + std::to_string(types) +
                  " atom types\n\n";
  static const char* names[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    s += num(lo[a]) + " " + num(hi[a]) + " " + names[a] + "lo " + names[a] + "hi\n";
  }
  s += "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int type = p.interval[i] >= 0 ? p.interval[i] + 1 : grain_types;
    s += std::to_string(i + 1) + " " + std::to_string(type) + " " + num(2.0 * p.radius[i]) + " " +
         num(p.density[i]) + " " + num(p.position[i].x()) + " " + num(p.position[i].y()) + " " +
         num(p.position[i].z()) + "\n";
  }
  if (marker) {
    const double r_min = *std::min_element(p.radius.begin(), p.radius.end());
    s += std::to_string(atoms) + " " + std::to_string(types) + " " + num(2.0 * r_min) + " " +
         num(p.density[0]) + " " + num(marker->x()) + " " + num(marker->y()) + " " +
         num(marker->z()) + "\n";
  }
  s += "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& v = p.velocity[i];
    const Vec3& w = p.angular_velocity[i];
    s += std::to_string(i + 1) + " " + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + " " +
         num(w.x()) + " " + num(w.y()) + " " + num(w.z()) + "\n";
  }
  if (marker) s += std::to_string(atoms) + " 0 0 0 0 0 0\n";
  return s;
}

LammpsExport exportLammps(const ResultFile& specimen, const Scene& scene, const std::string& dir) {
  const ParticleSet& p = specimen.particles;
  if (p.empty()) {
    throw InputError::field("--in", "0 particles", "must be a packed specimen to export");
  }
  if (std::any_of(p.fixed.begin(), p.fixed.end(), [](std::uint8_t f) { return f != 0; })) {
    throw InputError::field("particles.fixed", "true",
                            "cannot be exported: the deck integrates every grain");
  }
  const OedometerSection o = scene.oedometer.value_or(OedometerSection{});
  if (o.mode == PistonMode::Velocity && !o.velocity) {
    throw InputError::field("oedometer.velocity", "null", "is required in velocity mode");
  }
  if (o.loading == Loading::QuasiStatic) {
    throw InputError::field("oedometer.loading", "\"quasi-static\"",
                            "must be \"dynamic\" to export: the deck has the servo, not "
                            "SoilFabric's FIRE loading");
  }
  if (scene.specimen.container.shape() != Container::Shape::Box) {
    throw InputError::field("specimen.container", scene.specimen.container.describe(),
                            "must be a box to export: the deck's cell is six wall/gran planes "
                            "(cylinder cells run in SoilFabric itself)");
  }
  DeckInputs in{p, scene, dem::cellBounds(p, scene.specimen.container)};
  const dem::TimeStepChoice step = dem::chooseTimeStep(p, scene.time, dem::stiffest(scene.contact));
  const dem::RunLength length = dem::runLength(scene.time, step.dt);
  in.dt = step.dt;
  in.steps = length.steps;
  in.output_every = length.output_every;
  in.grain_types = 1 + *std::max_element(p.interval.begin(), p.interval.end());
  if (std::any_of(p.interval.begin(), p.interval.end(), [](std::int32_t k) { return k < 0; })) {
    ++in.grain_types;  // grains of no interval get the last grain type
  }
  in.marker_id = p.size() + 1;

  LammpsExport out;
  const dem::ContactParameters pc = dem::particleContact(scene.contact);
  const dem::ContactParameters wc = dem::wallContact(scene.contact);
  const double m_pair = typicalPairMass(p);
  in.gn_particle = dem::normalDamping(pc, m_pair);
  in.gn_wall = dem::normalDamping(wc, 2.0 * m_pair);  // a wall contact's m_eff is the grain's
  if (pc.restitution || wc.restitution) {
    out.differences.push_back(
        "restitution: gran/hooke/history takes one damping rate for all pairs, so the deck "
        "uses Gn = " +
        formatShort(in.gn_particle) + " 1/s (walls " + formatShort(in.gn_wall) +
        " 1/s), the rate that gives the set restitution to two grains of the mean mass; "
        "lighter pairs are damped less, heavier ones more");
  }
  if (pc.beta > 0.0) {
    out.differences.push_back(
        "contact.beta = " + formatShort(pc.beta) +
        ": gran/hooke/history has no rolling resistance, so the deck runs without it");
  }
  if (!pc.tension) {
    out.differences.push_back(
        "contact.tension = false: grain pairs use limit_damping, but fix wall/gran has no "
        "such option in LAMMPS 29 Sep 2021, so a damped wall contact may pull briefly as it "
        "opens");
  }

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create directory " + dir + ": " + ec.message());
  const std::filesystem::path base(dir);
  writeTextFileAtomically((base / kLammpsDataFile).string(), dataFile(in));
  writeTextFileAtomically((base / kLammpsDeckFile).string(), deckFile(in));
  writeResultFile((base / kLammpsSpecimenFile).string(), specimen);
  const nlohmann::json manifest = {{"format", kLammpsManifestFormat},
                                   {"program_version", kVersion},
                                   {"particles", p.size()},
                                   {"marker_id", in.marker_id},
                                   {"dt", in.dt},
                                   {"steps", in.steps},
                                   {"cell_lo", {in.cell.lo.x(), in.cell.lo.y(), in.cell.lo.z()}},
                                   {"cell_hi", {in.cell.hi.x(), in.cell.hi.y(), in.cell.hi.z()}},
                                   {"differences", out.differences},
                                   {"scene", nlohmann::json::parse(dumpScene(scene))}};
  writeTextFileAtomically((base / kLammpsManifestFile).string(), manifest.dump(2) + "\n");
  out.particles = p.size();
  out.dt = in.dt;
  out.steps = in.steps;
  return out;
}

}  // namespace soilfabric
