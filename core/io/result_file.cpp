#include "io/result_file.hpp"

#include <cmath>
#include <filesystem>
#include <initializer_list>

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/version.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_groups.hpp"
#include "io/xdmf_file.hpp"

namespace soilfabric {

namespace {

using result_groups::flatten;
using result_groups::readParticles;
using result_groups::readTimeSeries;
using result_groups::unflatten;
using result_groups::writeParticles;
using result_groups::writeTimeSeries;

constexpr const char* kUnits = "SI: m, kg, s, N, Pa, rad; percent passing in %";

void writeGsd(hid_t file, const GsdReport& gsd) {
  hdf5::Handle group = hdf5::createGroup(file, "gsd");
  std::vector<double> d, p;
  for (const GradingPoint& point : gsd.curve.points()) {
    d.push_back(point.diameter);
    p.push_back(point.percent_passing);
  }
  hdf5::writeDoubles(group.get(), "curve_diameter", d.data(), d.size(), 1, "m");
  hdf5::writeDoubles(group.get(), "curve_percent_passing", p.data(), p.size(), 1, "%");
  hdf5::writeDoubleAttribute(group.get(), "d10", gsd.d10);
  hdf5::writeDoubleAttribute(group.get(), "d30", gsd.d30);
  hdf5::writeDoubleAttribute(group.get(), "d60", gsd.d60);
  hdf5::writeDoubleAttribute(group.get(), "cu", gsd.cu);
  hdf5::writeDoubleAttribute(group.get(), "cc", gsd.cc);
  hdf5::writeStringAttribute(group.get(), "class", gradingClassName(gsd.grading_class));
  hdf5::writeDoubleAttribute(group.get(), "solid_mass", gsd.list.solid_mass);
  hdf5::writeDoubleAttribute(group.get(), "unrealised_mass", gsd.list.unrealised_mass);

  const std::size_t n = gsd.list.intervals.size();
  std::vector<double> d_begin(n), d_end(n), d_rep(n), fraction(n), particle_mass(n), asked(n),
      realised(n);
  std::vector<std::int64_t> count(n);
  for (std::size_t i = 0; i < n; ++i) {
    const IntervalCount& c = gsd.list.intervals[i];
    d_begin[i] = c.interval.d_begin;
    d_end[i] = c.interval.d_end;
    d_rep[i] = c.interval.d;
    fraction[i] = c.interval.mass_fraction;
    particle_mass[i] = c.particle_mass;
    asked[i] = c.mass_asked;
    realised[i] = c.mass_realised;
    count[i] = c.count;
  }
  hdf5::Handle table = hdf5::createGroup(group.get(), "intervals");
  hdf5::writeDoubles(table.get(), "d_begin", d_begin.data(), n, 1, "m");
  hdf5::writeDoubles(table.get(), "d_end", d_end.data(), n, 1, "m");
  hdf5::writeDoubles(table.get(), "d", d_rep.data(), n, 1, "m");
  hdf5::writeDoubles(table.get(), "mass_fraction", fraction.data(), n, 1, "1");
  hdf5::writeDoubles(table.get(), "particle_mass", particle_mass.data(), n, 1, "kg");
  hdf5::writeDoubles(table.get(), "mass_asked", asked.data(), n, 1, "kg");
  hdf5::writeDoubles(table.get(), "mass_realised", realised.data(), n, 1, "kg");
  hdf5::writeInt64s(table.get(), "count", count.data(), n, "1");
}

GsdReport readGsd(hid_t file, const std::string& context) {
  hdf5::Handle group = hdf5::openGroup(file, "gsd", context);
  const std::string where = context + " /gsd";
  const std::vector<double> d =
      hdf5::readDoubles(group.get(), "curve_diameter", hdf5::kAnyRows, 1, where);
  const std::vector<double> p =
      hdf5::readDoubles(group.get(), "curve_percent_passing", d.size(), 1, where);
  std::vector<GradingPoint> points;
  for (std::size_t i = 0; i < d.size(); ++i) points.push_back({d[i], p[i]});
  GradingCurve curve = [&] {
    try {
      return GradingCurve(points, "/gsd/curve");
    } catch (const InputError& e) {
      throw InputError(context + ": stored grading curve is invalid: " + e.what());
    }
  }();

  hdf5::Handle table = hdf5::openGroup(group.get(), "intervals", where);
  const std::string twhere = where + "/intervals";
  const std::vector<std::int64_t> count =
      hdf5::readInt64s(table.get(), "count", hdf5::kAnyRows, twhere);
  const std::size_t n = count.size();
  const auto column = [&](const char* name) {
    return hdf5::readDoubles(table.get(), name, n, 1, twhere);
  };
  const std::vector<double> d_begin = column("d_begin"), d_end = column("d_end"),
                            d_rep = column("d"), fraction = column("mass_fraction"),
                            particle_mass = column("particle_mass"), asked = column("mass_asked"),
                            realised = column("mass_realised");
  ParticleList list;
  list.solid_mass = hdf5::readDoubleAttribute(group.get(), "solid_mass", where);
  list.unrealised_mass = hdf5::readDoubleAttribute(group.get(), "unrealised_mass", where);
  // A count beyond any specimen (2^40, about 1e12 particles) is corruption, and summing
  // such counts would overflow (found by fuzz/fuzz_result_file).
  constexpr std::int64_t kMaxCount = std::int64_t{1} << 40;
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(d_begin[i]) && std::isfinite(d_end[i]) &&
                        std::isfinite(fraction[i]) && std::isfinite(particle_mass[i]) &&
                        std::isfinite(asked[i]) && std::isfinite(realised[i]);
    if (count[i] < 0 || count[i] > kMaxCount || !(d_rep[i] > 0.0) || !finite) {
      throw InputError(twhere + ": row " + std::to_string(i) +
                       " is impossible (count outside 0..2^40, size not > 0, or a value not "
                       "finite)");
    }
    IntervalCount c;
    c.interval = {static_cast<int>(i), d_begin[i], d_end[i], d_rep[i], fraction[i]};
    c.particle_mass = particle_mass[i];
    c.count = count[i];
    c.mass_asked = asked[i];
    c.mass_realised = realised[i];
    list.total_count += c.count;
    list.realised_mass += c.mass_realised;
    list.intervals.push_back(c);
  }
  return makeGsdReport(std::move(curve), std::move(list));
}

// A report stored as a group: the whole JSON document in `report_json` and, for tools
// without a JSON parser (h5dump, ParaView), the figures people look up first as plain
// attributes.
void writeReportGroup(hid_t file, const char* name, const std::string& report_json,
                      std::initializer_list<const char*> figures) {
  hdf5::Handle group = hdf5::createGroup(file, name);
  hdf5::writeStringAttribute(group.get(), "report_json", report_json);
  const nlohmann::json report = nlohmann::json::parse(report_json);
  for (const char* key : figures) {
    if (report.contains(key) && report[key].is_number()) {
      hdf5::writeDoubleAttribute(group.get(), key, report[key].get<double>());
    }
  }
}

std::string readReportGroup(hid_t file, const char* name, const std::string& context) {
  hdf5::Handle group = hdf5::openGroup(file, name, context);
  const std::string where = context + " /" + name;
  std::string text = hdf5::readStringAttribute(group.get(), "report_json", where);
  if (!nlohmann::json::accept(text)) {
    throw InputError(where + ": report_json is not valid JSON (file corrupt)");
  }
  return text;
}

void writeContacts(hid_t file, const std::vector<ContactRow>& contacts) {
  hdf5::Handle group = hdf5::createGroup(file, "contacts");
  const std::size_t n = contacts.size();
  std::vector<std::int32_t> a(n), b(n);
  std::vector<double> fn(n), ft(n), overlap(n);
  for (std::size_t k = 0; k < n; ++k) {
    a[k] = contacts[k].a;
    b[k] = contacts[k].b;
    fn[k] = contacts[k].fn;
    ft[k] = contacts[k].ft;
    overlap[k] = contacts[k].overlap;
  }
  hdf5::writeInt32s(group.get(), "a", a.data(), n, "particle id");
  hdf5::writeInt32s(group.get(), "b", b.data(), n, "particle id, or wall -b-1 when < 0");
  hdf5::writeDoubles(group.get(), "fn", fn.data(), n, 1, "N");
  hdf5::writeDoubles(group.get(), "ft", ft.data(), n, 1, "N");
  hdf5::writeDoubles(group.get(), "overlap", overlap.data(), n, 1, "m");
  // The particle-particle contacts again as line cells for viewers (the XDMF companion):
  // node pairs and their forces, wall contacts left out.
  std::vector<std::int32_t> nodes;
  std::vector<double> pair_fn, pair_ft;
  for (const ContactRow& c : contacts) {
    if (c.b < 0) continue;
    nodes.push_back(c.a);
    nodes.push_back(c.b);
    pair_fn.push_back(c.fn);
    pair_ft.push_back(c.ft);
  }
  hdf5::writeInt32Table(group.get(), "pair_nodes", nodes.data(), pair_fn.size(), 2, "particle ids");
  hdf5::writeDoubles(group.get(), "pair_fn", pair_fn.data(), pair_fn.size(), 1, "N");
  hdf5::writeDoubles(group.get(), "pair_ft", pair_ft.data(), pair_ft.size(), 1, "N");
}

std::vector<ContactRow> readContacts(hid_t file, const std::string& context,
                                     std::size_t particles) {
  hdf5::Handle group = hdf5::openGroup(file, "contacts", context);
  const std::string where = context + " /contacts";
  const std::vector<std::int32_t> a = hdf5::readInt32s(group.get(), "a", hdf5::kAnyRows, where);
  const std::size_t n = a.size();
  const std::vector<std::int32_t> b = hdf5::readInt32s(group.get(), "b", n, where);
  const std::vector<double> fn = hdf5::readDoubles(group.get(), "fn", n, 1, where);
  const std::vector<double> ft = hdf5::readDoubles(group.get(), "ft", n, 1, where);
  const std::vector<double> overlap = hdf5::readDoubles(group.get(), "overlap", n, 1, where);
  std::vector<ContactRow> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (a[k] < 0 || static_cast<std::size_t>(a[k]) >= particles ||
        static_cast<std::int64_t>(b[k]) >= static_cast<std::int64_t>(particles) ||
        !std::isfinite(fn[k]) || !std::isfinite(ft[k]) || !std::isfinite(overlap[k])) {
      throw InputError(where + ": contact " + std::to_string(k) +
                       " names a particle that does not exist or holds non-finite values");
    }
    out[k] = {a[k], b[k], fn[k], ft[k], overlap[k]};
  }
  return out;
}

void writeWalls(hid_t file, const std::vector<WallState>& walls) {
  hdf5::Handle group = hdf5::createGroup(file, "walls");
  std::vector<Vec3> point, normal, velocity;
  std::vector<double> load, area, radius;
  for (const WallState& w : walls) {
    point.push_back(w.point);
    normal.push_back(w.normal);
    velocity.push_back(w.velocity);
    load.push_back(w.load);
    area.push_back(w.area);
    radius.push_back(w.radius);
  }
  const std::size_t n = walls.size();
  hdf5::writeDoubles(group.get(), "point", flatten(point).data(), n, 3, "m");
  hdf5::writeDoubles(group.get(), "normal", flatten(normal).data(), n, 3, "-");
  hdf5::writeDoubles(group.get(), "velocity", flatten(velocity).data(), n, 3, "m/s");
  hdf5::writeDoubles(group.get(), "load", load.data(), n, 1, "N");
  hdf5::writeDoubles(group.get(), "area", area.data(), n, 1, "m^2");
  hdf5::writeDoubles(group.get(), "radius", radius.data(), n, 1, "m (0: a plane)");
}

std::vector<WallState> readWalls(hid_t file, const std::string& context) {
  hdf5::Handle group = hdf5::openGroup(file, "walls", context);
  const std::string where = context + " /walls";
  const std::vector<Vec3> point =
      unflatten(hdf5::readDoubles(group.get(), "point", hdf5::kAnyRows, 3, where));
  const std::size_t n = point.size();
  const std::vector<Vec3> normal = unflatten(hdf5::readDoubles(group.get(), "normal", n, 3, where));
  const std::vector<Vec3> velocity =
      unflatten(hdf5::readDoubles(group.get(), "velocity", n, 3, where));
  const std::vector<double> load = hdf5::readDoubles(group.get(), "load", n, 1, where);
  const std::vector<double> area = hdf5::readDoubles(group.get(), "area", n, 1, where);
  // Files written before cylinder walls existed have planes only.
  const std::vector<double> radius = hdf5::exists(group.get(), "radius")
                                         ? hdf5::readDoubles(group.get(), "radius", n, 1, where)
                                         : std::vector<double>(n, 0.0);
  std::vector<WallState> walls(n);
  for (std::size_t w = 0; w < n; ++w) {
    if (!point[w].allFinite() || !(std::abs(normal[w].norm() - 1.0) < 1e-6)) {
      throw InputError(where + ": wall " + std::to_string(w) +
                       " has a non-finite point or a normal that is not a unit vector");
    }
    if (!(radius[w] >= 0.0) || !std::isfinite(radius[w])) {
      throw InputError(where + ": wall " + std::to_string(w) + " has radius " +
                       formatShort(radius[w]) +
                       " m; allowed: 0 (a plane) or a cylinder radius > 0");
    }
    walls[w] = {point[w], normal[w], velocity[w], load[w], area[w], radius[w]};
  }
  return walls;
}

}  // namespace

void writeResultFile(const std::string& path, const ResultFile& result) {
  if (!result.particles.consistent()) {
    throw InputError("particles: arrays of different lengths cannot be written to " + path);
  }
  for (const RecordedFrame& f : result.frames) {
    if (f.position.size() != result.particles.size()) {
      throw InputError("frames: a frame of " + std::to_string(f.position.size()) +
                       " particles cannot be written beside " +
                       std::to_string(result.particles.size()) + " particles to " + path);
    }
  }
  hdf5::QuietErrors quiet;
  AtomicFileWrite atomic(path);
  {
    hdf5::Handle file = hdf5::createFile(atomic.tempPath());
    hdf5::writeStringAttribute(file.get(), "format", kResultFormat);
    hdf5::writeStringAttribute(file.get(), "program_version", kVersion);
    hdf5::writeStringAttribute(file.get(), "units", kUnits);
    hdf5::writeStringAttribute(file.get(), "stage", result.stage);
    hdf5::writeStringAttribute(file.get(), "scene_json", result.scene_json);
    if (result.gsd) writeGsd(file.get(), *result.gsd);
    writeParticles(file.get(), result.particles);
    if (!result.contacts.empty()) writeContacts(file.get(), result.contacts);
    if (!result.time_series.time.empty()) writeTimeSeries(file.get(), result.time_series);
    if (!result.frames.empty()) result_groups::writeFrames(file.get(), result.frames);
    if (!result.packing_report_json.empty())
      writeReportGroup(file.get(), "packing", result.packing_report_json,
                       {"porosity", "core_porosity", "shell_porosity", "wall_layer_porosity",
                        "placed_fraction_number", "placed_fraction_mass", "worst_overlap",
                        "mean_abs_log_size_ratio", "size_distance_correlation"});
    if (!result.walls.empty()) writeWalls(file.get(), result.walls);
    if (!result.compaction_end.empty()) {
      hdf5::writeStringAttribute(file.get(), "compaction_end", result.compaction_end);
      hdf5::writeStringAttribute(file.get(), "compaction_end_reason", result.compaction_end_reason);
    }
    if (!result.analysis_report_json.empty())
      writeReportGroup(file.get(), "analysis", result.analysis_report_json,
                       {"pf_fraction_number", "pf_fraction_mass", "coordination_number"});
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0)
      throw Error("HDF5: flushing " + path + " failed");
  }
  atomic.commit();
  // The XDMF companion for ParaView, pointing into the file just written.
  writeTextFileAtomically(xdmfPathFor(path),
                          xdmfDocument(result, std::filesystem::path(path).filename().string()));
}

ResultFile readResultFile(const std::string& path) {
  hdf5::QuietErrors quiet;
  hdf5::Handle file = hdf5::openFile(path);
  const std::string format = hdf5::readStringAttribute(file.get(), "format", path);
  if (format != kResultFormat) {
    throw InputError::field(path + " format", "\"" + format + "\"",
                            std::string("this version reads \"") + kResultFormat + "\"");
  }
  ResultFile result;
  result.program_version = hdf5::readStringAttribute(file.get(), "program_version", path);
  result.stage = hdf5::readStringAttribute(file.get(), "stage", path);
  result.scene_json = hdf5::readStringAttribute(file.get(), "scene_json", path);
  if (hdf5::exists(file.get(), "gsd")) result.gsd = readGsd(file.get(), path);
  result.particles = readParticles(file.get(), path);
  if (hdf5::exists(file.get(), "contacts"))
    result.contacts = readContacts(file.get(), path, result.particles.size());
  if (hdf5::exists(file.get(), "time_series"))
    result.time_series = readTimeSeries(file.get(), path);
  if (hdf5::exists(file.get(), "frames"))
    result.frames = result_groups::readFrames(file.get(), result.particles.size(), path);
  if (hdf5::exists(file.get(), "packing"))
    result.packing_report_json = readReportGroup(file.get(), "packing", path);
  if (hdf5::exists(file.get(), "walls")) result.walls = readWalls(file.get(), path);
  if (H5Aexists(file.get(), "compaction_end") > 0) {
    result.compaction_end = hdf5::readStringAttribute(file.get(), "compaction_end", path);
    result.compaction_end_reason =
        hdf5::readStringAttribute(file.get(), "compaction_end_reason", path);
  }
  if (hdf5::exists(file.get(), "analysis"))
    result.analysis_report_json = readReportGroup(file.get(), "analysis", path);
  return result;
}

}  // namespace soilfabric
