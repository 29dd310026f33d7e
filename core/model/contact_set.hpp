#pragma once
/// \file
/// Contacts and energy history as stored in result files (io/) and drawn (render/).

#include <cstdint>
#include <vector>

namespace soilfabric {

/// One contact: particle `a` with particle `b` (b >= 0) or wall -b-1 (b < 0).
struct ContactRow {
  std::int32_t a = 0;
  std::int32_t b = 0;
  double fn = 0.0;       ///< Normal force, > 0 pushes apart (N).
  double ft = 0.0;       ///< Tangential force magnitude (N).
  double overlap = 0.0;  ///< Overlap (m).
  bool operator==(const ContactRow&) const = default;
};

/// Values sampled at the output times of a run.
struct TimeSeries {
  std::vector<double> time;            ///< s
  std::vector<double> kinetic_energy;  ///< J
  std::vector<double> elastic_energy;  ///< J
  bool operator==(const TimeSeries&) const = default;
};

}  // namespace soilfabric
