#include "common/eta_estimate.hpp"

#include <algorithm>
#include <cstdio>

namespace soilfabric {

namespace {
// Extrapolating from under 1 % is noise (a densification's first 50 steps gave 27,611 s).
constexpr double kLeastFraction = 0.01;
}  // namespace

std::optional<double> EtaEstimate::update(double fraction, double elapsed) {
  if (fraction < last_fraction_) {  // a new phase: the packing's densification after placing
    *this = EtaEstimate();
    phase_start_ = elapsed;
  }
  if (fraction >= 1.0) {
    last_fraction_ = 1.0;
    return 0.0;
  }
  if (fraction > last_fraction_) {
    last_fraction_ = fraction;
    last_rise_at_ = elapsed;
    left_at_last_rise_ =
        fraction > 0.0 ? (elapsed - phase_start_) * (1.0 - fraction) / fraction : 0.0;
  }
  if (last_fraction_ < kLeastFraction) return std::nullopt;
  const double since = elapsed - last_rise_at_;
  if (since > left_at_last_rise_) return std::nullopt;
  return std::max(0.0, left_at_last_rise_ - since);
}

std::string formatDuration(double seconds) {
  char text[32];
  if (!(seconds < 99.5)) {
    const double minutes = seconds / 60.0;
    if (minutes < 99.5)
      std::snprintf(text, sizeof text, "%.0f min", minutes);
    else
      std::snprintf(text, sizeof text, "%.1f h", minutes / 60.0);
  } else {
    std::snprintf(text, sizeof text, "%.0f s", std::max(seconds, 0.0));
  }
  return text;
}

}  // namespace soilfabric
