#include "scene/scene.hpp"

#include "common/error.hpp"

namespace soilfabric {

GsdSection defaultGsd() {
  GsdSection g;
  g.points = {{0.6e-3, 0.0}, {1.0e-3, 30.0}, {2.0e-3, 80.0}, {3.0e-3, 100.0}};
  return g;
}

const char* arrangementName(Arrangement a) {
  return a == Arrangement::LayerWise ? "layer-wise" : "discrete";
}

const char* fillName(PackingFill f) { return f == PackingFill::Complete ? "complete" : "original"; }

const char* pistonModeName(PistonMode m) { return m == PistonMode::Stress ? "stress" : "velocity"; }
const char* loadingName(Loading l) { return l == Loading::Dynamic ? "dynamic" : "quasi-static"; }

void checkLoading(const OedometerSection& o) {
  if (o.mode == PistonMode::Velocity && o.loading == Loading::QuasiStatic) {
    throw InputError::field("oedometer.loading", "\"quasi-static\"",
                            "must be \"dynamic\" when oedometer.mode is \"velocity\" (a "
                            "quasi-static stage is brought to a stress, not a speed)");
  }
}

}  // namespace soilfabric
