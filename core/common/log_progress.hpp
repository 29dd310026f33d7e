#pragma once
/// \file
/// Progress towards a convergence target that falls by decades (an unbalanced force
/// ratio, a kinetic energy): measured on a log scale, so each decade counts the same.

#include <cmath>

namespace soilfabric {

/// The share (0 to 1) of the way from `from` down to `to` (0 < to < from) that `value`
/// has come, on a log scale: 1 at or below `to`, 0 at or above `from`.
inline double logProgress(double value, double from, double to) {
  if (value <= to) return 1.0;
  if (!(from > to) || value >= from) return 0.0;
  return std::log(from / value) / std::log(from / to);
}

}  // namespace soilfabric
