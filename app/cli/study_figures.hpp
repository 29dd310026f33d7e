#pragma once
/// \file
/// The study's figures (PNG, drawn off-screen): PF by number and by mass against Cu, the
/// overlapping zone against Cu, and per preset the contribution of each interval to the PF
/// and the LP mass.

#include <string>
#include <vector>

#include "study/study.hpp"

namespace soilfabric::cli {

/// Writes the figures of `cases` into `dir` and returns their file names.
std::vector<std::string> writeStudyFigures(const std::vector<study::CaseSummary>& cases,
                                           const std::string& dir);

}  // namespace soilfabric::cli
