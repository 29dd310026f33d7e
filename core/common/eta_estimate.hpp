#pragma once
/// \file
/// Time left of a task that reports the fraction it has done, for progress bars.

#include <optional>
#include <string>

namespace soilfabric {

/// Extrapolates the time left from the fraction done at the rate so far. It gives no
/// estimate when that would be noise (under 1 % done) or has been disproved: the fraction
/// has not risen for longer than the estimate made when it last rose (a compaction's
/// settling, shown at 99 % until its end, had said "ETA 0.8 s" for minutes). A fraction
/// that falls begins a new phase, estimated from its own start.
class EtaEstimate {
 public:
  /// `fraction` done (0..1) after `elapsed` seconds; returns the seconds left, if known.
  std::optional<double> update(double fraction, double elapsed);

 private:
  double last_fraction_ = -1.0;
  double phase_start_ = 0.0;        // s
  double last_rise_at_ = 0.0;       // s
  double left_at_last_rise_ = 0.0;  // s
};

/// A duration (s) as a person reads a time left: "45 s", "12 min", "2.5 h".
std::string formatDuration(double seconds);

}  // namespace soilfabric
