#include "scene/scene_writer.hpp"

#include "common/json_optional.hpp"

namespace soilfabric {

namespace {

using nlohmann::json;

json containerToJson(const Container& c) {
  if (c.shape() == Container::Shape::Box) {
    return {{"box", {c.extent().x(), c.extent().y(), c.extent().z()}}};
  }
  return {{"cylinder", {{"diameter", c.extent().x()}, {"height", c.extent().z()}}}};
}

json gsdToJson(const GsdSection& g) {
  json points = json::array();
  for (const GradingPoint& p : g.points) points.push_back({p.diameter * 1e3, p.percent_passing});
  return {{"points_mm_percent", points}, {"intervals", g.intervals}};
}

json contactToJson(const ContactSection& c) {
  const WallContactSection& w = c.wall;
  return {{"kn", c.kn},
          {"kt", c.kt},
          {"gn", c.gn},
          {"gt", c.gt},
          {"restitution", optionalToJson(c.restitution)},
          {"tension", c.tension},
          {"mu", c.mu},
          {"beta", c.beta},
          {"eta", c.eta},
          {"wall",
           {{"kn", optionalToJson(w.kn)},
            {"kt", optionalToJson(w.kt)},
            {"gn", optionalToJson(w.gn)},
            {"gt", optionalToJson(w.gt)},
            {"mu", optionalToJson(w.mu)},
            {"restitution", optionalToJson(w.restitution)}}}};
}

json timeToJson(const TimeSection& t) {
  json out = {{"dt", t.dt ? json(*t.dt) : json("auto")},
              {"dt_safety", t.dt_safety},
              {"output_every", t.output_every},
              {"frame_every", t.frame_every},
              {"dt_check", t.dt_check_warn ? "warn" : "error"}};
  if (t.steps) {
    out["steps"] = *t.steps;
  } else {
    out["t_end"] = t.t_end;
  }
  return out;
}

}  // namespace

json sceneToJson(const Scene& scene) {
  json particles = json::array();
  for (const ParticleSpec& p : scene.particles) {
    particles.push_back({{"x", p.x},
                         {"radius", p.radius},
                         {"density", p.density},
                         {"v", p.v},
                         {"w", p.w},
                         {"fixed", p.fixed}});
  }
  json walls = nullptr;
  if (scene.walls) {
    walls = json::array();
    for (const WallSpec& w : *scene.walls) {
      walls.push_back({{"point", w.point}, {"normal", w.normal}, {"v", w.v}});
    }
  }
  json oedometer = nullptr;
  if (scene.oedometer) {
    oedometer = {
        {"mode", pistonModeName(scene.oedometer->mode)},
        {"stress", scene.oedometer->stress},
        {"stages", scene.oedometer->stages.empty() ? json(nullptr) : json(scene.oedometer->stages)},
        {"velocity", optionalToJson(scene.oedometer->velocity)},
        {"tolerance", scene.oedometer->tolerance},
        {"servo_gain", scene.oedometer->servo_gain},
        {"max_velocity", scene.oedometer->max_velocity},
        {"loading", loadingName(scene.oedometer->loading)}};
  }
  const SpecimenSection& s = scene.specimen;
  return {{"format", kSceneFormat},
          {"gsd", gsdToJson(scene.gsd)},
          {"specimen",
           {{"container", containerToJson(s.container)},
            {"porosity", s.porosity},
            {"density", s.density},
            {"arrangement", arrangementName(s.arrangement)},
            {"fill", fillName(s.fill)},
            {"densify", s.densify},
            {"seed", s.seed}}},
          {"particles", particles},
          {"walls", walls},
          {"contact", contactToJson(scene.contact)},
          {"gravity", scene.gravity},
          {"time", timeToJson(scene.time)},
          {"oedometer", oedometer},
          {"stop",
           {{"kinetic_energy", scene.stop.kinetic_energy},
            {"unbalanced_force", optionalToJson(scene.stop.unbalanced_force)}}},
          {"fabric",
           {{"min_contacts", scene.fabric.min_contacts},
            {"force_threshold", scene.fabric.force_threshold},
            {"relative_threshold", optionalToJson(scene.fabric.relative_threshold)}}}};
}

std::string dumpScene(const Scene& scene) { return sceneToJson(scene).dump(2) + "\n"; }

}  // namespace soilfabric
