#include <cstdio>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/stages.hpp"
#include "common/error.hpp"
#include "io/lammps_import.hpp"

namespace soilfabric::cli {

int runImportCommand(const Args& args) {
  const Arguments a(args,
                    {"import", {"--lammps", "--out", "--csv", "--atoms", "--contacts"}, {}, 0});
  const std::string dir = a.required("--lammps");
  const std::string out = a.required("--out");
  const LammpsDumpPaths dumps{a.value("--atoms"), a.value("--contacts")};
  if (dumps.atoms.has_value() != dumps.contacts.has_value()) {
    throw InputError::field(dumps.atoms ? "--contacts" : "--atoms", "missing",
                            "--atoms and --contacts go together (two dumps of the same step)");
  }
  const ResultFile state = importLammps(dir, dumps);
  writeState(state, out, a.value("--csv"));
  std::printf("Imported %zu grains and %zu contacts (grain and wall) from %s into %s\n",
              state.particles.size(), state.contacts.size(), dir.c_str(), out.c_str());
  printCompactionSummary(state, stdout);
  return 0;
}

}  // namespace soilfabric::cli
