#pragma once
/// \file
/// Streaming reader of LAMMPS text dumps (dump custom and dump local, one snapshot per
/// file): rows are handed over one at a time, so a dump of millions of atoms never sits
/// in memory as text or as a table.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace soilfabric {

/// The header of a dump snapshot and which requested columns it has.
struct LammpsDumpHeader {
  std::int64_t timestep = 0;
  std::size_t rows = 0;              ///< NUMBER OF ATOMS or NUMBER OF ENTRIES.
  std::vector<std::string> columns;  ///< Column names as the dump lists them.
  /// For each requested column, its index in `columns`, or -1 if the dump lacks it.
  std::vector<int> index_of_requested;
};

/// Reads `path`, a single-snapshot dump whose rows are "ITEM: ATOMS ..." (dump custom) or
/// "ITEM: ENTRIES ..." (dump local). For every row, calls `row` with the values of the
/// `requested` columns in that order (NaN for a requested column the dump lacks; the
/// header tells which). Throws InputError naming the file and line for a missing file, a
/// header that is not a dump's, a required column (`required`, by name) that is absent, a
/// value that is not a number, or fewer or more rows than the header announces.
LammpsDumpHeader readLammpsDump(const std::string& path, const std::vector<std::string>& requested,
                                const std::vector<std::string>& required,
                                const std::function<void(const double* values)>& row);

}  // namespace soilfabric
