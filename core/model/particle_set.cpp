#include "model/particle_set.hpp"

#include <numbers>

namespace soilfabric {

const char* fabricClassName(FabricClass c) {
  switch (c) {
    case FabricClass::PrimaryFabric:
      return "PF";
    case FabricClass::LooseParticle:
      return "LP";
    default:
      return "";
  }
}

void ParticleSet::resize(std::size_t n) {
  position.resize(n, Vec3::Zero());
  velocity.resize(n, Vec3::Zero());
  angular_velocity.resize(n, Vec3::Zero());
  radius.resize(n, 0.0);
  density.resize(n, 0.0);
  interval.resize(n, -1);
  fabric.resize(n, FabricClass::Unknown);
  fixed.resize(n, 0);
}

void ParticleSet::reserve(std::size_t n) {
  position.reserve(n);
  velocity.reserve(n);
  angular_velocity.reserve(n);
  radius.reserve(n);
  density.reserve(n);
  interval.reserve(n);
  fabric.reserve(n);
  fixed.reserve(n);
}

void ParticleSet::add(const Vec3& x, double r, double rho, std::int32_t interval_index) {
  position.push_back(x);
  velocity.push_back(Vec3::Zero());
  angular_velocity.push_back(Vec3::Zero());
  radius.push_back(r);
  density.push_back(rho);
  interval.push_back(interval_index);
  fabric.push_back(FabricClass::Unknown);
  fixed.push_back(0);
}

double ParticleSet::mass(std::size_t i) const {
  const double r = radius[i];
  return density[i] * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

bool ParticleSet::consistent() const {
  const std::size_t n = radius.size();
  return position.size() == n && velocity.size() == n && angular_velocity.size() == n &&
         density.size() == n && interval.size() == n && fabric.size() == n && fixed.size() == n;
}

}  // namespace soilfabric
