#pragma once
/// \file
/// The XDMF companion of a result file (PATH.h5 -> PATH.xdmf), so that ParaView and other
/// XDMF readers open it directly: the particles as points with all their arrays, and the
/// particle-particle contacts as lines with their forces. The XML only points into the
/// HDF5 file (by its name, so the two can be moved together).

#include <string>

#include "io/result_file.hpp"

namespace soilfabric {

/// The XDMF 3 document for `result` stored in the HDF5 file named `h5_name`.
std::string xdmfDocument(const ResultFile& result, const std::string& h5_name);

/// PATH with its extension replaced by .xdmf.
std::string xdmfPathFor(const std::string& h5_path);

}  // namespace soilfabric
