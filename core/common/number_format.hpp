#pragma once
/// \file
/// Number formatting shared by messages and text outputs.

#include <string>

namespace soilfabric {

/// Shortest text that reads back to exactly the same double (round-trip precision).
std::string formatRoundTrip(double value);

/// A compact human-readable rendering (up to 6 significant digits) for messages.
std::string formatShort(double value);

}  // namespace soilfabric
