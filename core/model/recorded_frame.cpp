#include "model/recorded_frame.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace soilfabric {

std::size_t RecordedFrame::bytes() const {
  return sizeof(Vec3) * (position.size() + velocity.size() + angular_velocity.size()) +
         sizeof(std::int32_t) * pair_nodes.size() +
         sizeof(double) * (pair_fn.size() + pair_ft.size());
}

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

FrameRecorder::FrameRecorder(double frame_every, double output_every, std::size_t budget_bytes)
    : outputs_per_frame(frame_every <= 0.0
                            ? 0
                            : std::max<std::int64_t>(1, std::llround(frame_every / output_every))),
      budget(budget_bytes) {}

FrameRecorder::FrameRecorder(std::vector<RecordedFrame> kept, std::int64_t every,
                             std::size_t budget_bytes)
    : frames(std::move(kept)), outputs_per_frame(every), budget(budget_bytes) {}

bool FrameRecorder::dueAt(std::int64_t sample) const {
  return outputs_per_frame > 0 && sample % outputs_per_frame == 0;
}

void FrameRecorder::add(RecordedFrame frame) {
  frames.push_back(std::move(frame));
  std::size_t held = 0;
  for (const RecordedFrame& f : frames) held += f.bytes();
  if (held <= budget || frames.size() < 2) return;
  // Keep the frames at multiples of the doubled interval: indices 0, 2, 4, ...
  std::vector<RecordedFrame> kept;
  for (std::size_t k = 0; k < frames.size(); k += 2) kept.push_back(std::move(frames[k]));
  frames = std::move(kept);
  outputs_per_frame *= 2;
}

void FrameRecorder::addFinal(double time, const ParticleSet& particles,
                             const std::vector<ContactRow>& contacts) {
  if (outputs_per_frame == 0 || (!frames.empty() && frames.back().time == time)) return;
  frames.push_back(recordFrame(time, particles, contacts));
}

}  // namespace soilfabric
