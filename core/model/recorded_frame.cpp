#include "model/recorded_frame.hpp"

#include <algorithm>
#include <cmath>

namespace soilfabric {

RecordedFrame recordFrame(double time, const ParticleSet& particles,
                          const std::vector<ContactRow>& contacts) {
  RecordedFrame f;
  f.time = time;
  f.position = particles.position;
  f.velocity = particles.velocity;
  f.angular_velocity = particles.angular_velocity;
  for (const ContactRow& c : contacts) {
    if (c.b < 0) continue;
    f.pair_nodes.push_back(c.a);
    f.pair_nodes.push_back(c.b);
    f.pair_fn.push_back(c.fn);
    f.pair_ft.push_back(c.ft);
  }
  return f;
}

std::int64_t outputsPerFrame(double frame_every, double output_every) {
  if (frame_every <= 0.0) return 0;
  return std::max<std::int64_t>(1, std::llround(frame_every / output_every));
}

}  // namespace soilfabric
