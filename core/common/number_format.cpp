#include "common/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace soilfabric {

std::string formatRoundTrip(double value) {
  // std::to_chars without a precision gives the shortest exact round trip.
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string formatShort(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace soilfabric
