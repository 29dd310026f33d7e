#include "scene/scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "scene/json_fields.hpp"

namespace soilfabric {

namespace {

using nlohmann::json;

// Line and column of a byte offset, for syntax errors people can find in an editor.
std::string lineAndColumn(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

GsdSection readGsd(const json& node) {
  JsonFields f(node, "gsd");
  GsdSection g;
  g.points.clear();
  const json* points = f.member("points_mm_percent");
  const std::string field = f.path("points_mm_percent");
  if (points == nullptr) {
    g.points = defaultGsd().points;
  } else {
    if (!points->is_array()) {
      throw InputError::field(field, describeJson(*points),
                              "must be an array of [diameter mm, percent passing] pairs");
    }
    for (std::size_t i = 0; i < points->size(); ++i) {
      const json& p = (*points)[i];
      const bool pair = p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number();
      if (!pair) {
        throw InputError::field(field + "[" + std::to_string(i) + "]", describeJson(p),
                                "must be a pair [diameter mm, percent passing]");
      }
      g.points.push_back({p[0].get<double>() * 1e-3, p[1].get<double>()});
    }
  }
  g.intervals = static_cast<int>(f.integer("intervals", 20, 1, 1000));
  f.rejectUnknownKeys();
  GradingCurve validated(g.points, field);  // throws naming the point
  (void)validated;
  return g;
}

Container readContainer(const json& node) {
  JsonFields f(node, "specimen.container");
  const json* box = f.member("box");
  const json* cylinder = f.member("cylinder");
  f.rejectUnknownKeys();
  if ((box == nullptr) == (cylinder == nullptr)) {
    throw InputError::field("specimen.container", describeJson(node),
                            "must hold exactly one of \"box\": [x, y, z] or "
                            "\"cylinder\": {\"diameter\": d, \"height\": h} (m)");
  }
  if (box != nullptr) {
    const Triple size = readTriple(*box, "specimen.container.box", "m");
    return Container::box(Vec3(size[0], size[1], size[2]));
  }
  JsonFields c(*cylinder, "specimen.container.cylinder");
  const double diameter = c.number("diameter", 0.02, NumberRange::positive(), "m");
  const double height = c.number("height", 0.02, NumberRange::positive(), "m");
  c.rejectUnknownKeys();
  return Container::cylinder(diameter, height);
}

SpecimenSection readSpecimen(const json& node) {
  JsonFields f(node, "specimen");
  SpecimenSection s;
  if (const json* c = f.member("container")) s.container = readContainer(*c);
  s.porosity = f.number("porosity", s.porosity, NumberRange::open(0.0, 1.0), "");
  s.density = f.number("density", s.density, NumberRange::positive(), "kg/m^3");
  s.arrangement = f.choice("arrangement", "layer-wise", {"layer-wise", "discrete"}) == "discrete"
                      ? Arrangement::Discrete
                      : Arrangement::LayerWise;
  s.fill = f.choice("fill", "complete", {"complete", "original"}) == "original"
               ? PackingFill::Original
               : PackingFill::Complete;
  s.seed = static_cast<std::uint64_t>(f.integer("seed", 1, 0, 9007199254740991LL));
  s.densify = f.boolean("densify", s.densify);
  f.rejectUnknownKeys();
  return s;
}

std::vector<ParticleSpec> readParticles(const json& node) {
  if (!node.is_array()) {
    throw InputError::field("particles", describeJson(node), "must be an array of particles");
  }
  std::vector<ParticleSpec> out;
  out.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    JsonFields f(node[i], "particles[" + std::to_string(i) + "]");
    ParticleSpec p;
    p.x = f.vector3("x", p.x, "m");
    p.radius = f.number("radius", p.radius, NumberRange::positive(), "m");
    p.density = f.number("density", p.density, NumberRange::positive(), "kg/m^3");
    p.v = f.vector3("v", p.v, "m/s");
    p.w = f.vector3("w", p.w, "rad/s");
    p.fixed = f.boolean("fixed", p.fixed);
    f.rejectUnknownKeys();
    out.push_back(p);
  }
  return out;
}

std::vector<WallSpec> readWalls(const json& node) {
  if (!node.is_array()) {
    throw InputError::field("walls", describeJson(node), "must be an array of walls");
  }
  std::vector<WallSpec> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string where = "walls[" + std::to_string(i) + "]";
    JsonFields f(node[i], where);
    WallSpec w;
    w.point = f.vector3("point", w.point, "m");
    w.normal = f.vector3("normal", w.normal, "");
    w.v = f.vector3("v", w.v, "m/s");
    f.rejectUnknownKeys();
    const double length = std::sqrt(w.normal[0] * w.normal[0] + w.normal[1] * w.normal[1] +
                                    w.normal[2] * w.normal[2]);
    if (!(length > 1e-12)) {
      throw InputError::field(where + ".normal", describeJson(node[i]["normal"]),
                              "must be a non-zero vector");
    }
    for (double& c : w.normal) c /= length;
    out.push_back(w);
  }
  return out;
}

WallContactSection readWallContact(const json& node) {
  JsonFields f(node, "contact.wall");
  WallContactSection w;
  w.kn = f.optionalNumber("kn", NumberRange::positive(), "N/m");
  w.kt = f.optionalNumber("kt", NumberRange::nonNegative(), "N/m");
  w.gn = f.optionalNumber("gn", NumberRange::nonNegative(), "1/s");
  w.gt = f.optionalNumber("gt", NumberRange::nonNegative(), "1/s");
  w.mu = f.optionalNumber("mu", NumberRange::nonNegative(), "");
  w.restitution = f.optionalNumber("restitution", {0.0, 1.0, true, false}, "");
  f.rejectUnknownKeys();
  return w;
}

ContactSection readContact(const json& node) {
  JsonFields f(node, "contact");
  ContactSection c;
  c.kn = f.number("kn", c.kn, NumberRange::positive(), "N/m");
  c.kt = f.number("kt", c.kt, NumberRange::nonNegative(), "N/m");
  c.gn = f.number("gn", c.gn, NumberRange::nonNegative(), "1/s");
  c.gt = f.number("gt", c.gt, NumberRange::nonNegative(), "1/s");
  c.restitution = f.optionalNumber("restitution", {0.0, 1.0, true, false}, "");
  c.tension = f.boolean("tension", c.tension);
  c.mu = f.number("mu", c.mu, NumberRange::nonNegative(), "");
  c.beta = f.number("beta", c.beta, NumberRange::nonNegative(), "");
  c.eta = f.number("eta", c.eta, NumberRange::nonNegative(), "");
  if (const json* w = f.member("wall")) c.wall = readWallContact(*w);
  f.rejectUnknownKeys();
  return c;
}

TimeSection readTime(const json& node) {
  JsonFields f(node, "time");
  TimeSection t;
  if (const json* dt = f.member("dt")) {
    if (dt->is_string() && dt->get<std::string>() == "auto") {
      t.dt.reset();
    } else if (dt->is_number() && std::isfinite(dt->get<double>()) && dt->get<double>() > 0.0) {
      t.dt = dt->get<double>();
    } else {
      throw InputError::field("time.dt", describeJson(*dt), "must be \"auto\" or a number > 0 s");
    }
  }
  t.dt_safety = f.number("dt_safety", t.dt_safety, {0.0, 1.0, true, false}, "");
  const std::optional<double> t_end = f.optionalNumber("t_end", NumberRange::positive(), "s");
  if (t_end) t.t_end = *t_end;
  if (const json* steps = f.member("steps"); steps != nullptr && !steps->is_null()) {
    t.steps = f.integer("steps", 1, 1, 1'000'000'000'000LL);
  }
  if (t_end && t.steps) {
    throw InputError::field("time.steps", std::to_string(*t.steps),
                            "give either time.t_end or time.steps, not both");
  }
  t.output_every = f.number("output_every", t.output_every, NumberRange::positive(), "s");
  t.frame_every = f.number("frame_every", t.frame_every, NumberRange::nonNegative(), "s");
  t.dt_check_warn = f.choice("dt_check", "error", {"error", "warn"}) == "warn";
  f.rejectUnknownKeys();
  return t;
}

OedometerSection readOedometer(const json& node) {
  JsonFields f(node, "oedometer");
  OedometerSection o;
  o.mode = f.choice("mode", "stress", {"stress", "velocity"}) == "velocity" ? PistonMode::Velocity
                                                                            : PistonMode::Stress;
  o.stress = f.number("stress", o.stress, NumberRange::positive(), "Pa");
  o.velocity = f.optionalNumber("velocity", NumberRange::any(), "m/s");
  if (const json* stages = f.member("stages"); stages != nullptr && !stages->is_null()) {
    if (!stages->is_array() || stages->empty()) {
      throw InputError::field("oedometer.stages", stages->dump(),
                              "must be a non-empty array of stresses > 0 Pa");
    }
    for (std::size_t k = 0; k < stages->size(); ++k) {
      const json& level = (*stages)[k];
      if (!level.is_number() || !(level.get<double>() > 0.0) ||
          !std::isfinite(level.get<double>())) {
        throw InputError::field("oedometer.stages[" + std::to_string(k) + "]", level.dump(),
                                "must be a stress > 0 Pa");
      }
      o.stages.push_back(level.get<double>());
    }
  }
  o.tolerance = f.number("tolerance", o.tolerance, NumberRange::open(0.0, 1.0), "");
  o.servo_gain = f.number("servo_gain", o.servo_gain, NumberRange{0.0, 1.0, true, false}, "");
  o.max_velocity = f.number("max_velocity", o.max_velocity, NumberRange::positive(), "m/s");
  o.loading = f.choice("loading", "dynamic", {"dynamic", "quasi-static"}) == "quasi-static"
                  ? Loading::QuasiStatic
                  : Loading::Dynamic;
  f.rejectUnknownKeys();
  checkLoading(o);
  if (o.mode == PistonMode::Velocity && (!o.velocity || *o.velocity == 0.0)) {
    throw InputError::field("oedometer.velocity", o.velocity ? formatShort(*o.velocity) : "null",
                            "must be a non-zero number (m/s, > 0 compresses) when "
                            "oedometer.mode is \"velocity\"");
  }
  return o;
}

StopSection readStop(const json& node) {
  JsonFields f(node, "stop");
  StopSection s;
  s.kinetic_energy = f.number("kinetic_energy", s.kinetic_energy, NumberRange::nonNegative(), "J");
  if (f.has("unbalanced_force"))
    s.unbalanced_force = f.optionalNumber("unbalanced_force", NumberRange::open(0.0, 1.0), "");
  f.rejectUnknownKeys();
  return s;
}

FabricSection readFabric(const json& node) {
  JsonFields f(node, "fabric");
  FabricSection s;
  s.min_contacts = static_cast<int>(f.integer("min_contacts", s.min_contacts, 1, 100));
  s.force_threshold =
      f.number("force_threshold", s.force_threshold, NumberRange::nonNegative(), "N");
  s.relative_threshold = f.optionalNumber("relative_threshold", NumberRange::positive(), "");
  f.rejectUnknownKeys();
  return s;
}

}  // namespace

Scene parseScene(std::string_view text, std::string_view source) {
  json root;
  // Remember the keys being parsed, so errors without a position (a number too large for
  // a double) can still name the field.
  std::vector<std::string> key_path;
  const json::parser_callback_t track_keys = [&key_path](int depth, json::parse_event_t event,
                                                         json& parsed) {
    if (event == json::parse_event_t::key) {
      key_path.resize(static_cast<std::size_t>(std::max(depth - 1, 0)));
      key_path.push_back(parsed.get<std::string>());
    }
    return true;
  };
  try {
    root = json::parse(text.begin(), text.end(), track_keys);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: "
    if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(std::string(source) + ": not valid JSON at " +
                     lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1) + ": " + what);
  } catch (const json::exception& e) {
    // e.g. a number too large for a double ("1e999").
    std::string what = e.what();
    if (auto bracket = what.find("] "); bracket != std::string::npos)
      what = what.substr(bracket + 2);
    std::string field;
    for (const std::string& k : key_path) field += (field.empty() ? "" : ".") + k;
    throw InputError(std::string(source) + ": not valid JSON at " +
                     (field.empty() ? std::string("top level") : field) + ": " + what +
                     " (numbers must fit a double)");
  }
  JsonFields f(root, "");
  Scene scene;
  const std::string format = f.choice("format", kSceneFormat, {kSceneFormat});
  (void)format;
  if (const json* n = f.member("gsd")) scene.gsd = readGsd(*n);
  if (const json* n = f.member("specimen")) scene.specimen = readSpecimen(*n);
  if (const json* n = f.member("particles")) scene.particles = readParticles(*n);
  if (const json* n = f.member("walls"); n != nullptr && !n->is_null()) scene.walls = readWalls(*n);
  if (const json* n = f.member("contact")) scene.contact = readContact(*n);
  scene.gravity = f.vector3("gravity", scene.gravity, "m/s^2");
  if (const json* n = f.member("time")) scene.time = readTime(*n);
  if (const json* n = f.member("oedometer"); n != nullptr && !n->is_null()) {
    scene.oedometer = readOedometer(*n);
  }
  if (const json* n = f.member("stop")) scene.stop = readStop(*n);
  if (const json* n = f.member("fabric")) scene.fabric = readFabric(*n);
  f.rejectUnknownKeys();
  return scene;
}

Scene loadScene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::field("scene file", path, "cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError::field("scene file", path, "could not be read");
  return parseScene(text.str(), path);
}

}  // namespace soilfabric
