#pragma once
/// \file
/// Uniform doubles in [0, 1) from a 64-bit engine, identical on every platform (the
/// standard distributions are not), for seeded, reproducible results.

#include <random>

namespace soilfabric {

/// The next draw of `rng` as a double in [0, 1), from its top 53 bits (-).
inline double unitDraw(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace soilfabric
