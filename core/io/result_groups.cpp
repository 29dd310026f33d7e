#include "io/result_groups.hpp"

#include <cmath>
#include <cstdio>

#include "common/error.hpp"

namespace soilfabric::result_groups {

// Vec3 arrays are stored as N x 3 row-major doubles.
std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int k = 0; k < 3; ++k) out[3 * i + static_cast<std::size_t>(k)] = v[i][k];
  }
  return out;
}

std::vector<Vec3> unflatten(const std::vector<double>& flat) {
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return out;
}

void writeParticles(hid_t file, const ParticleSet& ps) {
  hdf5::Handle group = hdf5::createGroup(file, "particles");
  const std::size_t n = ps.size();
  std::vector<std::int8_t> fabric(n), fixed(n);
  for (std::size_t i = 0; i < n; ++i) {
    fabric[i] = static_cast<std::int8_t>(ps.fabric[i]);
    fixed[i] = static_cast<std::int8_t>(ps.fixed[i] != 0);
  }
  hdf5::writeDoubles(group.get(), "position", flatten(ps.position).data(), n, 3, "m");
  hdf5::writeDoubles(group.get(), "velocity", flatten(ps.velocity).data(), n, 3, "m/s");
  hdf5::writeDoubles(group.get(), "angular_velocity", flatten(ps.angular_velocity).data(), n, 3,
                     "rad/s");
  hdf5::writeDoubles(group.get(), "radius", ps.radius.data(), n, 1, "m");
  hdf5::writeDoubles(group.get(), "density", ps.density.data(), n, 1, "kg/m^3");
  hdf5::writeInt32s(group.get(), "interval", ps.interval.data(), n, "index, 0 coarsest, -1 none");
  hdf5::writeInt8s(group.get(), "fabric", fabric.data(), n, "1 PF, 0 LP, -1 not analysed");
  hdf5::writeInt8s(group.get(), "fixed", fixed.data(), n, "1 fixed, 0 free");
}

ParticleSet readParticles(hid_t file, const std::string& context) {
  hdf5::Handle group = hdf5::openGroup(file, "particles", context);
  const std::string where = context + " /particles";
  ParticleSet ps;
  ps.radius = hdf5::readDoubles(group.get(), "radius", hdf5::kAnyRows, 1, where);
  const std::size_t n = ps.radius.size();
  ps.position = unflatten(hdf5::readDoubles(group.get(), "position", n, 3, where));
  ps.velocity = unflatten(hdf5::readDoubles(group.get(), "velocity", n, 3, where));
  ps.angular_velocity = unflatten(hdf5::readDoubles(group.get(), "angular_velocity", n, 3, where));
  ps.density = hdf5::readDoubles(group.get(), "density", n, 1, where);
  ps.interval = hdf5::readInt32s(group.get(), "interval", n, where);
  const std::vector<std::int8_t> fabric = hdf5::readInt8s(group.get(), "fabric", n, where);
  const std::vector<std::int8_t> fixed = hdf5::readInt8s(group.get(), "fixed", n, where);
  ps.fabric.resize(n);
  ps.fixed.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = ps.position[i].allFinite() && ps.velocity[i].allFinite() &&
                        ps.angular_velocity[i].allFinite();
    if (!finite || !(ps.radius[i] > 0.0) || !(ps.density[i] > 0.0) ||
        !std::isfinite(ps.radius[i]) || !std::isfinite(ps.density[i]) || fabric[i] < -1 ||
        fabric[i] > 1 || ps.interval[i] < -1 || fixed[i] < 0 || fixed[i] > 1) {
      throw InputError(where + ": particle " + std::to_string(i) +
                       " has impossible values (non-finite state, radius or density <= 0, or "
                       "unknown class)");
    }
    ps.fabric[i] = static_cast<FabricClass>(fabric[i]);
    ps.fixed[i] = static_cast<std::uint8_t>(fixed[i]);
  }
  return ps;
}

void writeTimeSeries(hid_t file, const TimeSeries& series) {
  hdf5::Handle group = hdf5::createGroup(file, "time_series");
  const std::size_t n = series.time.size();
  hdf5::writeDoubles(group.get(), "time", series.time.data(), n, 1, "s");
  for (const TimeSeriesColumn& c : timeSeriesColumns()) {
    const std::vector<double>& values = series.*c.values;
    if (values.empty()) continue;
    if (values.size() != n) {
      throw InputError(std::string("time series: column ") + c.name + " has " +
                       std::to_string(values.size()) + " values for " + std::to_string(n) +
                       " times");
    }
    hdf5::writeDoubles(group.get(), c.name, values.data(), n, 1, c.unit);
  }
  if (series.wall_count > 0) {
    if (series.wall_load.size() != n * series.wall_count) {
      throw InputError("time series: wall_load does not hold one row of " +
                       std::to_string(series.wall_count) + " walls per time");
    }
    hdf5::writeDoubles(group.get(), "wall_load", series.wall_load.data(), n, series.wall_count,
                       "N");
  }
}

TimeSeries readTimeSeries(hid_t file, const std::string& context) {
  hdf5::Handle group = hdf5::openGroup(file, "time_series", context);
  const std::string where = context + " /time_series";
  TimeSeries s;
  s.time = hdf5::readDoubles(group.get(), "time", hdf5::kAnyRows, 1, where);
  for (const TimeSeriesColumn& c : timeSeriesColumns()) {
    if (hdf5::exists(group.get(), c.name))
      s.*c.values = hdf5::readDoubles(group.get(), c.name, s.time.size(), 1, where);
  }
  if (hdf5::exists(group.get(), "wall_load") && !s.time.empty()) {
    s.wall_count = hdf5::columnCount(group.get(), "wall_load", where);
    s.wall_load = hdf5::readDoubles(group.get(), "wall_load", s.time.size(), s.wall_count, where);
  }
  return s;
}

std::string frameGroupName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu", index);
  return name;
}

void writeFrames(hid_t file, const std::vector<RecordedFrame>& frames) {
  hdf5::Handle group = hdf5::createGroup(file, "frames");
  std::vector<double> times;
  for (const RecordedFrame& f : frames) times.push_back(f.time);
  hdf5::writeDoubles(group.get(), "time", times.data(), times.size(), 1, "s");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const RecordedFrame& f = frames[k];
    if (f.pair_nodes.size() != 2 * f.pair_fn.size() || f.pair_ft.size() != f.pair_fn.size() ||
        f.velocity.size() != f.position.size() || f.angular_velocity.size() != f.position.size()) {
      throw InputError("frame " + std::to_string(k) + ": arrays of different lengths");
    }
    hdf5::Handle g = hdf5::createGroup(group.get(), frameGroupName(k));
    const std::size_t n = f.position.size(), m = f.pair_fn.size();
    hdf5::writeDoubles(g.get(), "position", flatten(f.position).data(), n, 3, "m");
    hdf5::writeDoubles(g.get(), "velocity", flatten(f.velocity).data(), n, 3, "m/s");
    hdf5::writeDoubles(g.get(), "angular_velocity", flatten(f.angular_velocity).data(), n, 3,
                       "rad/s");
    hdf5::writeInt32Table(g.get(), "pair_nodes", f.pair_nodes.data(), m, 2, "particle id");
    hdf5::writeDoubles(g.get(), "pair_fn", f.pair_fn.data(), m, 1, "N");
    hdf5::writeDoubles(g.get(), "pair_ft", f.pair_ft.data(), m, 1, "N");
  }
}

std::vector<RecordedFrame> readFrames(hid_t file, std::size_t particles,
                                      const std::string& context) {
  hdf5::Handle group = hdf5::openGroup(file, "frames", context);
  const std::vector<double> times =
      hdf5::readDoubles(group.get(), "time", hdf5::kAnyRows, 1, context + " /frames");
  std::vector<RecordedFrame> frames(times.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string name = frameGroupName(k);
    const std::string where = context + " /frames/" + name;
    RecordedFrame& f = frames[k];
    if (!std::isfinite(times[k]) || (k > 0 && times[k] < times[k - 1])) {
      throw InputError(where + ": time " + std::to_string(times[k]) +
                       " is not finite or goes back");
    }
    f.time = times[k];
    hdf5::Handle g = hdf5::openGroup(group.get(), name, where);
    f.position = unflatten(hdf5::readDoubles(g.get(), "position", particles, 3, where));
    f.velocity = unflatten(hdf5::readDoubles(g.get(), "velocity", particles, 3, where));
    f.angular_velocity =
        unflatten(hdf5::readDoubles(g.get(), "angular_velocity", particles, 3, where));
    f.pair_fn = hdf5::readDoubles(g.get(), "pair_fn", hdf5::kAnyRows, 1, where);
    f.pair_ft = hdf5::readDoubles(g.get(), "pair_ft", f.pair_fn.size(), 1, where);
    f.pair_nodes = hdf5::readInt32Table(g.get(), "pair_nodes", f.pair_fn.size(), 2, where);
    for (std::size_t i = 0; i < particles; ++i) {
      if (!f.position[i].allFinite() || !f.velocity[i].allFinite() ||
          !f.angular_velocity[i].allFinite())
        throw InputError(where + ": particle " + std::to_string(i) + " has a non-finite state");
    }
    for (std::size_t c = 0; c < f.pair_fn.size(); ++c) {
      const std::int32_t a = f.pair_nodes[2 * c], b = f.pair_nodes[2 * c + 1];
      if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= particles ||
          static_cast<std::size_t>(b) >= particles || !std::isfinite(f.pair_fn[c]) ||
          !std::isfinite(f.pair_ft[c])) {
        throw InputError(where + ": contact " + std::to_string(c) +
                         " names no particle or has a non-finite force");
      }
    }
  }
  return frames;
}

}  // namespace soilfabric::result_groups
