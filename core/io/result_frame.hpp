#pragma once
/// \file
/// The Frame a result file holds, for drawing it.

#include "io/result_file.hpp"
#include "model/frame.hpp"

namespace soilfabric {

/// The final state of `result` as a Frame. A file without walls (a packed specimen) gets
/// the six faces of its scene's box container, centred on the origin, so the picture
/// shows the cell; a cylinder container gives no walls. The time is the last time-series
/// entry (0 without one). Throws InputError if the stored scene cannot be read.
Frame frameFromResult(const ResultFile& result);

/// Representative diameter of each GSD interval of `result` (m), coarsest first; empty
/// without a grading.
std::vector<double> intervalDiameters(const ResultFile& result);

}  // namespace soilfabric
