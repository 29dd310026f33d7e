#include "dem/simulation_frame.hpp"

namespace soilfabric::dem {

Frame simulationFrame(const Simulation& sim, std::string stage) {
  Frame frame;
  frame.stage = std::move(stage);
  frame.time = sim.time();
  frame.particles = sim.state();
  frame.contacts = sim.contacts();
  const std::vector<Wall>& walls = sim.walls();
  for (std::size_t w = 0; w < walls.size(); ++w) {
    WallState s;
    s.point = walls[w].point;
    s.normal = walls[w].normal;
    s.velocity = walls[w].velocity;
    s.load = sim.wallLoad(w);
    s.radius = walls[w].radius;
    frame.walls.push_back(s);
  }
  return frame;
}

}  // namespace soilfabric::dem
